"""Per-call cost of the arm layer on every shipped arm: FK + both states, both Jacobians,
each IK, beside pinocchio's own forwardKinematics and computeJointJacobians.
Run: `python benchmarks/arm_kinematics.py [--calls N] [--repeats R]` (or through run.py).

Each figure is the median over R repeats of N calls at N random configurations inside the
limits (min and max shown); one Arm object is built per robot and reused. Ours and
pinocchio's reference run side by side in every repeat. The reference is what any caller of
pinocchio pays at least for the same joint data (the CPSA/HAT states and their 7×7 Jacobians
are computed from it): `forwardKinematics` for the states, `computeJointJacobians` (FK
included) for the Jacobians. IK has no pinocchio counterpart.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from typing import Any

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py
import numpy as np
import pinocchio as pin

from a2ml_tamp import load_arm, robot_names
from a2ml_tamp.arm import Arm

MAIN_ROBOT = "coman_right_arm"


def _states_and_jacobians(arm: Arm) -> Callable[[np.ndarray], Any]:
    def run(q: np.ndarray) -> Any:
        differential = arm.differential(q)
        return differential.cpsa, differential.hat, differential.J_cs, differential.J_tr

    return run


def _evaluators(arm: Arm) -> Callable[[np.ndarray], Any]:
    cpsa, hat = arm.evaluator("cpsa"), arm.evaluator("hat")

    def run(q: np.ndarray) -> Any:
        cpsa.update(q)
        hat.update(q)
        return cpsa.state, cpsa.jacobian, hat.state, hat.jacobian

    return run


def _pinocchio_reference(arm: Arm) -> dict[str, Callable[[np.ndarray], Any]]:
    model = arm.model
    data = model.createData()
    return {
        "forwardKinematics": lambda q: pin.forwardKinematics(model, data, q),
        "computeJointJacobians": lambda q: pin.computeJointJacobians(model, data, q),
    }


def operations(arm: Arm) -> list[tuple[str, Callable[..., Any], str, str | None]]:
    """(label, our function, argument kind, pinocchio reference or None) per operation."""
    return [
        ("FK + both states", arm.states, "q", "forwardKinematics"),
        ("both Jacobians (+ pose)", arm.differential, "q", "computeJointJacobians"),
        ("states + Jacobians, one pass", _states_and_jacobians(arm), "q", "computeJointJacobians"),
        ("evaluators: both spaces", _evaluators(arm), "q", "computeJointJacobians"),
        (
            "evaluator: CPSA state + J_cs",
            arm.evaluator("cpsa").update,
            "q",
            "computeJointJacobians",
        ),
        ("evaluator: HAT state + J_tr", arm.evaluator("hat").update, "q", "computeJointJacobians"),
        ("IK from CPSA", arm.ik_cpsa, "cpsa", None),
        ("IK from HAT", arm.ik_hat, "hat", None),
        ("IK from CPSA, all branches", arm.ik_cpsa_all, "cpsa", None),
    ]


def measure(
    robot: str, calls: int, repeats: int, rng: np.random.Generator
) -> list[tuple[str, harness.Timing, str | None, harness.Timing | None]]:
    """(operation, ours, reference name, reference) per operation of one robot."""
    arm = load_arm(robot)
    qs = rng.uniform(arm.lower + 0.05, arm.upper - 0.05, size=(calls, 7))
    arguments = {
        "q": [(q,) for q in qs],
        "cpsa": [(arm.cpsa(q), q) for q in qs],
        "hat": [(arm.hat(q), q) for q in qs],
    }
    reference = _pinocchio_reference(arm)
    results = []
    for label, function, kind, peer_name in operations(arm):
        functions = {"ours": (function, arguments[kind])}
        if peer_name is not None:
            functions["peer"] = (reference[peer_name], arguments["q"])
        timings = harness.interleaved_per_call(functions, repeats)
        results.append((label, timings["ours"], peer_name, timings.get("peer")))
    return results


MAIN_ROWS = ("FK + both states", "evaluators: both spaces", "IK from CPSA", "IK from HAT")


def run(quick: bool) -> harness.SuiteResult:
    """Every shipped arm; COMAN's states, Jacobians and IK go to the main table."""
    calls, repeats = (200, 3) if quick else (2000, 7)
    suite = harness.SuiteResult("kinematics", "Kinematics: states, Jacobians, IK (arm layer)")
    table = harness.Table(
        f"µs per call, {calls} random configurations, median (min–max) over {repeats} repeats",
        ("robot", "operation", "ours", "pinocchio reference", "ratio"),
    )
    rng = np.random.default_rng(0)
    for robot in robot_names():
        for label, ours, peer_name, peer in measure(robot, calls, repeats, rng):
            row = harness.Row(f"{label} ({robot})", ours, peer, peer_name or "")
            reference = harness.NO_VALUE if peer is None else f"{peer} ({peer_name})"
            table.add(robot, label, ours, reference, harness.format_ratio(row.ratio))
            if robot == MAIN_ROBOT and label in MAIN_ROWS:
                suite.rows.append(
                    harness.Row(f"kinematics: {label}, {robot}", ours, peer, f"({peer_name})")
                )
    suite.tables.append(table)
    suite.notes.append(
        "The pinocchio reference is a floor, not a competitor: our states and 7×7 Jacobians are "
        "computed from the same joint placements and joint Jacobians that `forwardKinematics` and "
        "`computeJointJacobians` produce (peer column: pinocchio; ratio = ours / pinocchio)."
    )
    return suite


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--calls", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=7)
    options = parser.parse_args()
    print(f"machine: {harness.machine()}")
    print(f"{'robot':<20} {'operation':<28} {'ours':>26} {'pinocchio':>26}")
    rng = np.random.default_rng(0)
    for robot in robot_names():
        for label, ours, _, peer in measure(robot, options.calls, options.repeats, rng):
            print(f"{robot:<20} {label:<28} {ours!s:>26} {peer or '—'!s:>26}")


if __name__ == "__main__":
    main()
