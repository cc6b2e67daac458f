"""The one list of segment solver names (motion.solver_names), the registry that makes them,
and the order "auto" tries them in: the supporting solvers, those that prefer it first."""

from __future__ import annotations

import json

import pytest

from a2ml_tamp.backends.registry import FACTORIES, automatic_order, get_solver
from a2ml_tamp.errors import A2mlError, UnknownNameError
from a2ml_tamp.language import parse
from a2ml_tamp.motion.solver_names import AUTOMATIC, BACKENDS, SOLVERS
from a2ml_tamp.outputs.result import SCHEMA_PATH

FREE = "Pw Ow theta_sw^g(Pw=[0.1, -0.3, -0.3], Ow=(f=[1, 0, 0], p=[0, 1, 0]), theta_sw=0.5, T=1.0)"
PATH = (
    "Pw^p(t, {'linear', [0, 0, 1]}, 0.1, 1.0) +Pa Ow^p(t, void, 0, 1.0)"
    " +Pa theta_sw^p(t, void, 0, 1.0)"
)


def test_every_name_has_a_solver_that_says_its_name() -> None:
    assert set(FACTORIES) == set(SOLVERS)
    assert set(AUTOMATIC) <= set(SOLVERS) and set(BACKENDS) == {"auto", *AUTOMATIC}
    for name in SOLVERS:
        assert get_solver(name).name == name


def test_an_unknown_solver_is_refused_with_the_known_ones() -> None:
    with pytest.raises(UnknownNameError, match="qp"):
        get_solver("chomp")


def test_the_plan_result_schema_lists_the_solvers() -> None:
    schema = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    text = json.dumps(schema)
    assert json.dumps({"enum": list(SOLVERS)}) in text


@pytest.mark.parametrize(("text", "order"), [(FREE, ["rrt", "qp"]), (PATH, ["qp", "rrt"])])
def test_auto_tries_the_preferring_solver_first(text: str, order: list[str]) -> None:
    segment = parse(text, start="segment")
    solvers = {name: get_solver(name) for name in AUTOMATIC}
    assert automatic_order(segment, solvers.__getitem__) == order


def test_auto_leaves_out_a_solver_that_does_not_support_the_segment() -> None:
    segment = parse(FREE.replace(", T=1.0", ""), start="segment")  # incomplete: no T
    solvers = {name: get_solver(name) for name in AUTOMATIC}
    assert automatic_order(segment, solvers.__getitem__) == ["rrt"]

    class Nothing:
        name = "none"

        def supports(self, segment: object) -> bool:
            return False

    with pytest.raises(A2mlError, match="supports"):
        automatic_order(segment, lambda name: Nothing())  # type: ignore[arg-type,return-value]
