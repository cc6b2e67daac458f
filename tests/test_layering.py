"""The layers of docs/ARCHITECTURE.md ("Layers"), enforced: a module imports only its own
package and the layers below, never a sibling package of its own layer.

Also: only the collision module imports coal, only the OMPL adapter imports ompl.
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "a2ml_tamp"
API = Path(__file__).resolve().parents[1] / "api"

LAYERS = {
    "errors": 0,
    "budget": 1,
    "config_file": 1,
    "resources": 1,
    "rotations": 1,
    "status": 1,
    "trajectory": 1,
    "arm": 2,
    "scene": 3,
    "language": 4,
    "motion": 5,
    "backends": 6,
    "decompose": 6,
    "pddl": 6,
    "execution": 7,
    "tamp": 8,
    "outputs": 9,
    "facade": 10,
    "__init__": 11,
    "transfer": 11,
    "api": 12,
    "cli": 13,
}
SIBLING_EXCEPTIONS: dict[tuple[str, str], str] = {}
"""(importer, imported) pairs of one layer that may import each other, each with its reason.
Empty: siblings share what they need through a lower layer."""
ONLY_IMPORTER = {
    "coal": "a2ml_tamp/scene/collision.py",
    "ompl": "a2ml_tamp/backends/rrt/ompl_adapter.py",
}


def _modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE).with_suffix("").parts
        yield path, "a2ml_tamp." + ".".join(parts), parts[0]
    for path in sorted(API.rglob("*.py")):
        yield path, "a2ml_tamp.api", "api"


def _imports(path: Path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module


def test_every_top_level_module_has_a_layer():
    for _, _, top in _modules():
        assert top in LAYERS, f"{top} has no layer in tests/test_layering.py"


def test_lower_layers_never_import_higher_ones():
    problems = []
    for path, _, top in _modules():
        own = LAYERS[top]
        for name in _imports(path):
            if not name.startswith("a2ml_tamp.") and name != "a2ml_tamp":
                continue
            parts = name.split(".")
            target = parts[1] if len(parts) > 1 else "__init__"
            if LAYERS.get(target, 99) > own:
                problems.append(f"{path.relative_to(PACKAGE.parent)} imports {name}")
    assert not problems, "\n".join(problems)


def test_siblings_never_import_each_other():
    """Two packages of one layer (decompose, backends and pddl above motion, say) are
    independent: what both need lives below them."""
    problems = []
    for path, _, top in _modules():
        for name in _imports(path):
            if not name.startswith("a2ml_tamp.") and name != "a2ml_tamp":
                continue
            parts = name.split(".")
            target = parts[1] if len(parts) > 1 else "__init__"
            sibling = target != top and LAYERS.get(target) == LAYERS[top]
            if sibling and (top, target) not in SIBLING_EXCEPTIONS:
                problems.append(f"{path.relative_to(PACKAGE.parent)} imports its sibling {name}")
    assert not problems, "\n".join(problems)


def test_coal_and_ompl_have_one_importer_each():
    for path, _, _ in _modules():
        relative = str(path.relative_to(PACKAGE.parent))
        for name in _imports(path):
            root = name.split(".")[0]
            if root in ONLY_IMPORTER:
                assert relative == ONLY_IMPORTER[root], f"{relative} imports {root}"


def test_a_segment_solver_is_private_to_its_subpackage():
    """Above the backends layer only `backends.base` and `backends.registry` are imported
    (docs/ARCHITECTURE.md): a solver is reached by name through the registry and by the
    protocols of `backends.base`, never by its own classes or modules."""
    problems = []
    for path, _, top in _modules():
        if top == "backends":
            continue
        for name in _imports(path):
            parts = name.split(".")
            inside = parts[:2] == ["a2ml_tamp", "backends"] and len(parts) > 2
            if inside and parts[2] not in ("base", "registry"):
                problems.append(f"{path.relative_to(PACKAGE.parent)} imports {name}")
    assert not problems, "\n".join(problems)
