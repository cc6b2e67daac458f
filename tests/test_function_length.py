"""The project's rule on function length: no function of the library (a2ml_tamp/) or the
service (api/) is over MAX_LINES lines (its `def` line to its last line, the docstring
included) unless its docstring says why with a sentence starting "Long because"
(a straight-line numeric kernel, a solver's step loop).
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = ("a2ml_tamp", "api")
MAX_LINES = 60
REASON = "Long because"

ALLOWED: dict[tuple[str, str], str] = {
    # Empty: every long function is split or gives its reason in its docstring. Only a
    # function of a2ml_tamp/backends/rrt/ may ever be listed here, for a rework under way.
}
"""(file, qualified name) → why it may stay long without a reason in its docstring."""


def long_functions(source: str, path: str = "<text>") -> list[tuple[str, int, int]]:
    """(qualified name, first line, length) of every function in `source` over MAX_LINES
    lines whose docstring has no "Long because" sentence."""
    found: list[tuple[str, int, int]] = []

    def visit(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.ClassDef):
                visit(child, f"{prefix}{child.name}.")
            elif isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef):
                name = f"{prefix}{child.name}"
                length = (child.end_lineno or child.lineno) - child.lineno + 1
                if length > MAX_LINES and REASON not in (ast.get_docstring(child) or ""):
                    found.append((name, child.lineno, length))
                visit(child, f"{name}.")
            else:
                visit(child, prefix)

    visit(ast.parse(source, filename=path), "")
    return found


def _project_long_functions() -> dict[tuple[str, str], tuple[int, int]]:
    result: dict[tuple[str, str], tuple[int, int]] = {}
    for folder in FOLDERS:
        for path in sorted((ROOT / folder).rglob("*.py")):
            relative = path.relative_to(ROOT).as_posix()
            for name, line, length in long_functions(path.read_text(encoding="utf-8"), relative):
                result[(relative, name)] = (line, length)
    return result


def test_no_function_is_long_without_a_reason() -> None:
    offenders = [
        f"{path}:{line} {name} ({length} lines)"
        for (path, name), (line, length) in _project_long_functions().items()
        if (path, name) not in ALLOWED
    ]
    assert not offenders, (
        f"functions over {MAX_LINES} lines: split them, or say why in the docstring with a "
        f'sentence starting "{REASON}":\n' + "\n".join(offenders)
    )


def test_the_allow_list_names_only_long_rrt_functions() -> None:
    long = _project_long_functions()
    for path, name in ALLOWED:
        assert path.startswith("a2ml_tamp/backends/rrt/"), path
        assert (path, name) in long, (
            f"{path} {name} is no longer long (or was renamed): remove it from ALLOWED"
        )


def _function(lines: int, docstring: str) -> str:
    body = "\n".join(f"    x{i} = {i}" for i in range(lines - 2))
    return f'def f():\n    """{docstring}"""\n{body}\n'


def test_the_check_finds_a_long_function_and_respects_a_reason() -> None:
    assert long_functions(_function(MAX_LINES, "Short enough.")) == []
    assert long_functions(_function(MAX_LINES + 1, "Does things.")) == [("f", 1, MAX_LINES + 1)]
    assert long_functions(_function(MAX_LINES + 1, "Kernel.\n\nLong because it is.")) == []
    nested = "class C:\n    def m(self):\n        pass\n" + _function(MAX_LINES + 5, "x")
    assert [name for name, _, _ in long_functions(nested)] == ["f"]
    method = "class C:\n" + "".join("    " + ln + "\n" for ln in _function(70, "x").splitlines())
    assert long_functions(method) == [("C.f", 2, 70)]
