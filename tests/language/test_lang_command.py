"""`a2ml-tamp parse TEXT|FILE`."""

import io

from a2ml_tamp.language.command import run_parse_command


def run(argument: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = run_parse_command(argument, out, err)
    return code, out.getvalue(), err.getvalue()


def test_a_text_prints_its_normal_form() -> None:
    code, out, err = run("PwOw^g(t2, G1, 2), '+Pa', PwOw^-p(t2, void, 0, 2)")
    assert (code, err) == (0, "")
    assert out == "Ow Pw^g(T=2) +Pa Ow Pw^-p(void, T=2)\n"


def test_a_file_is_parsed_and_its_errors_point_into_it(tmp_path) -> None:
    path = tmp_path / "motion.a2ml"
    path.write_text("MS1 = Os^g(T=1) +Pa Os^-p(void, T=1)\nMS1 +Tr MS1\n", encoding="utf-8")
    assert run(str(path))[0] == 0
    path.write_text("MS1 = Os^g(T=1)\nMS1 +Pa Pw^g(G=[1, 2])\n", encoding="utf-8")
    code, out, err = run(str(path))
    assert (code, out) == (2, "")
    assert err.startswith(f"error: {path}:2:16: the goal of Pw must be a vector of 3 numbers")
    assert err.endswith("  MS1 +Pa Pw^g(G=[1, 2])\n                 ^\n")
    assert "Traceback" not in err


def test_a_syntax_error_says_what_was_expected() -> None:
    code, out, err = run("Pw^g(G=[0, 0, 1]) +Pa")
    assert code == 2 and out == ""
    assert "<argument>:1:22: unexpected end of text; expected one of:" in err
    assert "a primitive such as Pw^g" in err


def test_a_long_text_is_not_mistaken_for_a_file() -> None:
    assert run("Ow Pw theta_sw^g" + " " * 5000)[0] == 0
