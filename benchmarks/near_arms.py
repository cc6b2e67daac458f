"""IK and a QP step on arms whose axes miss (near-anthropomorphic) and on rounded URDFs,
beside the exact COMAN arm. Run: `python benchmarks/near_arms.py [--states N]` (or through
run.py as the `near_arms` suite).

Arms, by class: exact (COMAN as shipped); rounded (the three shipped arms perturbed as real
URDFs are: rpy to 5 digits after an error of that size, joint offsets up to 1e-5 m; iCub,
Romeo, the human model and simple_humanoid of example-robot-data, whose URDFs carry
1.5708-style numbers); near (Unitree G1, TALOS, Franka Panda). The example-robot-data arms
are the shipped descriptors of the robots extra (their meshes as hulls). Per arm: its class
and largest offset, IK success on N random in-limit states in both spaces (the state's own
configuration recovered), the largest FK residual of the solutions, and the time per call of
`Arm.ik_nearest` (the decomposition's inner loop) and `Arm.ik_cpsa`, measured interleaved
with COMAN's (ratio = this arm / COMAN).
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path
from typing import Any

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py
import numpy as np

sys.path.insert(0, str(harness.ROOT))
from a2ml_tamp import load_arm
from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.qp.solver import QpSolver
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.facade import solve
from a2ml_tamp.language import parse
from a2ml_tamp.scene import CollisionWorld
from tests.arm.arm_variants import hand_written_arms, perturbed_copy, real_robots

REFERENCE = "coman_right_arm"
QP_SEGMENT = "Pw^p(linear, d=[0, 0, 1], S=0.1, T=2) +Pa Pw^-p(void, T=2)"


def arms(folder: Path) -> list[tuple[str, Arm]]:
    """(class label, arm) for every arm of the suite."""
    out: list[tuple[str, Arm]] = [("exact", load_arm(REFERENCE))]
    for name in hand_written_arms():
        out.append(("rounded", load_arm(perturbed_copy(name, folder))))
    for name in real_robots():
        arm = load_arm(name)
        out.append(("near" if arm.arm_class.kind == "near" else "rounded", arm))
    return out


def success(arm: Arm, qs: np.ndarray) -> dict[str, Any]:
    """Share of states whose own configuration IK recovers, per space, and the worst residual."""
    found = {"cpsa": 0, "hat": 0}
    worst = 0.0
    for q in qs:
        for space in found:
            state = arm.cpsa(q) if space == "cpsa" else arm.hat(q)
            try:
                solution = arm.ik_cpsa(state, q) if space == "cpsa" else arm.ik_hat(state, q)
            except A2mlError:
                continue
            a, b = arm.pose(solution), arm.pose(q)
            worst = max(worst, float(np.max(np.abs(a.wrist - b.wrist))))
            worst = max(worst, float(np.max(np.abs(a.O_w - b.O_w))))
            found[space] += bool(np.max(np.abs(solution - q)) < 1e-6)
    return {"cpsa": found["cpsa"] / len(qs), "hat": found["hat"] / len(qs), "residual": worst}


def timings(arm: Arm, reference: Arm, calls: int, repeats: int) -> dict[str, harness.Timing]:
    rng = np.random.default_rng(1)
    functions: dict[str, tuple[Any, list[tuple[Any, ...]]]] = {}
    for tag, subject in (("arm", arm), ("ref", reference)):
        qs = rng.uniform(subject.lower, subject.upper, size=(calls, 7))
        functions[f"{tag} nearest cpsa"] = (
            subject.ik_nearest,
            [(subject.cpsa(q), q) for q in qs],
        )
        functions[f"{tag} nearest hat"] = (subject.ik_nearest, [(subject.hat(q), q) for q in qs])
        functions[f"{tag} ik_cpsa"] = (subject.ik_cpsa, [(subject.cpsa(q), q) for q in qs])
    return harness.interleaved_per_call(functions, repeats)


def qp_steps(arm: Arm, reference: Arm, repeats: int) -> tuple[dict[str, harness.Timing], bool]:
    """Mean step of the 2 s wrist line (0.1 m up, orientation held) in an empty world, on
    `arm` and `reference` interleaved."""
    reached = True

    def step(subject: Arm) -> float:
        nonlocal reached
        world = CollisionWorld(
            subject, exclude=[pair.names for pair in CollisionWorld(subject).pairs]
        )
        result = QpSolver(solver="daqp").solve(
            subject, world, parse(QP_SEGMENT), subject.home, time_budget=30.0
        )
        reached = reached and result.reached
        return 1e-6 * float(result.stats["mean_step_us"])

    timings = harness.interleaved(
        {"arm": lambda _: step(arm), "ref": lambda _: step(reference)}, repeats
    )
    return timings, reached


def flagships(repeats: int) -> tuple[dict[str, harness.Timing], dict[str, str]]:
    """push_box/paper_task solved on G1 (near, its meshes as hulls) and COMAN (exact),
    interleaved: the solve's own total time; and how each ended (status, actions,
    verification)."""
    robots = {"g1_right_arm": "g1_right_arm", REFERENCE: REFERENCE}
    outcome: dict[str, str] = {}

    def run_one(name: str) -> float:
        result = solve("push_box", "push_box/paper_task", robot=robots[name], timeout=120)
        outcome[name] = (
            f"{result.status}, {len(result.steps)} actions, {len(result.replans)} replan(s), "
            f"verification {'ok' if result.verification.get('ok') else 'FAILED'}"
        )
        return float(result.timings["total_s"])

    timings = harness.interleaved(
        {name: (lambda _, n=name: run_one(n)) for name in robots}, repeats
    )
    return timings, outcome


def run(quick: bool, states: int | None = None) -> harness.SuiteResult:
    count = states or (200 if quick else 1000)
    calls, repeats = (200, 3) if quick else (1000, 5)
    suite = harness.SuiteResult("near_arms", "Near-anthropomorphic and rounded arms: IK and QP")
    success_table = harness.Table(
        f"IK success on {count} random in-limit states (own configuration recovered)",
        ("arm", "class", "largest offset", "CPSA", "HAT", "worst residual"),
    )
    time_table = harness.Table(
        f"µs per call, {calls} random states, median (min–max) over {repeats} repeats, "
        f"interleaved with {REFERENCE}",
        ("arm", "class", "ik_nearest CPSA", "ik_nearest HAT", "ik_cpsa", "ratio (ik_cpsa)"),
    )
    qp_table = harness.Table(
        f"QP (daqp) mean step, the 2 s wrist line, median (min–max) over {repeats} runs",
        ("arm", "class", "mean step", f"{REFERENCE} (interleaved)", "reached", "ratio"),
    )
    reference = load_arm(REFERENCE)
    with tempfile.TemporaryDirectory() as folder:
        for label, arm in arms(Path(folder)):
            shown = (
                f"{arm.name} (perturbed)"
                if label == "rounded" and arm.name in hand_written_arms()
                else arm.name
            )
            rng = np.random.default_rng(21)
            rates = success(arm, rng.uniform(arm.lower, arm.upper, size=(count, 7)))
            success_table.add(
                shown,
                label,
                f"{1000 * arm.arm_class.largest:.3g} mm",
                f"{100 * rates['cpsa']:.1f} %",
                f"{100 * rates['hat']:.1f} %",
                f"{rates['residual']:.1e}",
            )
            times = timings(arm, reference, calls, repeats)
            ratio = times["arm ik_cpsa"].median / times["ref ik_cpsa"].median
            time_table.add(
                shown,
                label,
                times["arm nearest cpsa"],
                times["arm nearest hat"],
                times["arm ik_cpsa"],
                harness.format_ratio(ratio),
            )
            if arm.name in ("g1_right_arm", "talos_right_arm", "panda_arm"):
                steps, reached = qp_steps(arm, reference, repeats)
                qp_table.add(
                    arm.name,
                    label,
                    steps["arm"],
                    steps["ref"],
                    "yes" if reached else "no",
                    harness.format_ratio(steps["arm"].median / steps["ref"].median),
                )
                suite.rows.append(
                    harness.Row(
                        f"near arms: IK from CPSA, {arm.name}",
                        times["arm ik_cpsa"],
                        times["ref ik_cpsa"],
                        REFERENCE,
                    )
                )
    flagship, outcome = flagships(1 if quick else 3)
    flagship_table = harness.Table(
        "push_box/paper_task (pyperplan), the solve's total time, interleaved",
        ("arm", "class", "total", "result"),
    )
    flagship_table.add(REFERENCE, "exact", flagship[REFERENCE], outcome[REFERENCE])
    flagship_table.add("g1_right_arm", "near", flagship["g1_right_arm"], outcome["g1_right_arm"])
    suite.rows.append(
        harness.Row(
            "near arms: push_box/paper_task solve, g1_right_arm",
            flagship["g1_right_arm"],
            flagship[REFERENCE],
            REFERENCE,
        )
    )
    suite.tables += [success_table, time_table, qp_table, flagship_table]
    suite.notes.append(
        "Before this change (commit 3644d78, same perturbation and seeds, 1000 states): the "
        "perturbed shipped arms failed IK on 85.8 / 64.0 % (Centauro, CPSA / HAT), 91.3 / 94.5 % "
        "(COMAN) and 85.7 / 94.5 % (human) of the states; G1, TALOS and Panda were refused (axes "
        "1-2 13.8 mm, 136.5 mm; wrist 88 mm). Now the IK is the same closed form on every arm "
        "(S, E, W fixed in their links make each step exact: `a2ml_tamp.arm.centres`), so it "
        "costs what it cost on the exact arms (ratio column) and needs no numerical polish. "
        "Before / after on the exact shipped arms (medians of 6 alternating runs of each tree, "
        "1000 states, measured once by hand: two package versions cannot share a process): "
        "ik_nearest CPSA 0.98–1.08, HAT 0.99–1.01, ik_cpsa 0.98–1.05 × before."
    )
    return suite


if __name__ == "__main__":
    harness.script_main(run, __doc__ or "", "--states", 1000)
