"""Sec. 6.3, fig. 9 and eqs. 12–14: two type VII actions from one start to one goal.

    GC(A) = {G1 // G2};  PC(A) = {Os^p(rotation, axis=P3), soft},  P3 = r (a) or −z_b (b)
    G1 = P_w O_w: P_w = [0.27, −0.10, 0.05] m, f forward, p leftward;
    G2 = O_s: r along [cos 45°, −sin 45°, 0], l downward.

The decomposition (eq. 12) gives MS1 = O_s^p(P3, S3) +Pa θ_e O_w^g(G5), MS2 = P_w O_w^g(G1)
+Pa θ_sw^p(void), MS3 = P_w O_w^p(void) +Pa θ_sw^g(G4), with G4 = Opt1(G1, G2) (eq. 13,
θ_sw) and (S3, G5) = Opt2(G1 ∪ G4, P3) (eq. 14). The paper reports G4 = 63.2°, S_Os = 24.7°
(about r) and 37.8° (about −z_b), and G5 (θ_e, RPY of O_w) = 158.5°, (−15.5°, −11.5°,
−104.6°) and 102.9°, (−11.8°, −11.8°, −91.6°); its start configuration is unpublished, so
the digits cannot match — the shape must: both actions end at the same configuration
(G1 and G4) through different intermediate configurations (the ends of their MS1).

Start: COMAN_START_DEG (README.md). Every segment is solved by the executor's default
(the QP for these segments, as in the paper); the joined trajectory is validated.

    python experiments/fig9.py [--robot centauro_right_arm] [--out DIR]
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

if __package__ in (None, ""):  # run as a script: python experiments/fig9.py
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from a2ml_tamp import load_arm
from a2ml_tamp.arm import Arm
from a2ml_tamp.execution import ActionResult, plan_action
from a2ml_tamp.language import StateVariable
from a2ml_tamp.scene import CollisionWorld
from experiments.common import (
    AXES,
    deg,
    fig9_action,
    fmt,
    output_dir,
    pyplot,
    rpy_deg,
    start_for,
)

PAPER = {"G4": 63.2, "S": {"a": 24.7, "b": 37.8}}


@dataclass(frozen=True, eq=False)
class Fig9Action:
    """One of the two actions: its result and the figures the paper reports."""

    label: str  # "a" or "b"
    axis: str  # "r" or "-z_b"
    result: ActionResult
    g4: float  # θ_sw of G4 [rad] (Opt1, eq. 13)
    size: float  # S_Os [rad] (Opt2, eq. 14)
    g5_theta_e: float  # [rad]
    g5_O_w: np.ndarray  # (3, 3)
    opt2_residuals: dict[str, float]
    q_intermediate: np.ndarray  # the end of the executed MS1 [rad]
    theta_sw_intermediate: float  # [rad]

    @property
    def q_final(self) -> np.ndarray:
        return self.result.q_final


@dataclass(frozen=True, eq=False)
class Fig9Result:
    arm: Arm
    q_start: np.ndarray
    actions: tuple[Fig9Action, Fig9Action]

    @property
    def final_gap(self) -> float:
        """Largest joint difference [rad] between the two actions' final configurations."""
        a, b = self.actions
        return float(np.max(np.abs(a.q_final - b.q_final)))

    @property
    def intermediate_gap(self) -> float:
        """Largest joint difference [rad] between the two MS1 ends."""
        a, b = self.actions
        return float(np.max(np.abs(a.q_intermediate - b.q_intermediate)))


def run_action(
    arm: Arm, world: CollisionWorld, q_start: np.ndarray, label: str, seed: int = 0
) -> Fig9Action:
    axis = AXES[label]
    result = plan_action(arm, world, q_start, fig9_action(axis), timeout_s=60.0, seed=seed)
    decomposition = result.decomposition
    if not decomposition.feasible:
        raise RuntimeError(f"fig. 9 ({label}) on {arm.name}: {result.message}")
    opt1, opt2 = decomposition.optimisations[:2]
    ms1 = result.segments[0].result.q_final if result.segments else opt2.q
    return Fig9Action(
        label,
        axis,
        result,
        float(opt1.values[StateVariable.THETA_SW]),  # type: ignore[arg-type]
        float(opt2.size),  # type: ignore[arg-type]
        float(opt2.values[StateVariable.THETA_E]),  # type: ignore[arg-type]
        np.asarray(opt2.values[StateVariable.O_W]),
        dict(opt2.residuals),
        np.asarray(ms1),
        float(arm.cpsa(ms1).theta_sw),
    )


def run(robot: str = "coman_right_arm", seed: int = 0) -> Fig9Result:
    """Both fig. 9 actions on `robot` from the start of README.md, in free space."""
    arm = load_arm(robot)
    coman = arm if robot == "coman_right_arm" else load_arm("coman_right_arm")
    q_start = start_for(arm, coman)
    world = CollisionWorld(arm)
    a = run_action(arm, world, q_start, "a", seed)
    b = run_action(arm, world, q_start, "b", seed)
    return Fig9Result(arm, q_start, (a, b))


def report(result: Fig9Result) -> str:
    arm = result.arm
    start = arm.cpsa(result.q_start)
    lines = [
        f"fig. 9 on {arm.name}",
        f"start q = {deg(result.q_start)}°: P_w = {fmt(start.P_w)} m, "
        f"θ_sw = {math.degrees(start.theta_sw):.1f}°, "
        f"α = {math.degrees(arm.hat(result.q_start).alpha):.1f}°",
    ]
    first = result.actions[0]
    g2_gap = math.degrees(first.result.decomposition.optimisations[0].error)
    lines.append(
        f"G4 = Opt1(G1, G2): θ_sw = {math.degrees(first.g4):.1f}°  (paper {PAPER['G4']}°); "
        f"G2 only approached: O_s {g2_gap:.1f}° away"
    )
    for action in result.actions:
        decomposition = action.result.decomposition
        lines.append(
            f"({action.label}) MS1 about {action.axis}: S_Os = {math.degrees(action.size):.1f}° "
            f"(paper {PAPER['S'][action.label]}°); "
            f"G5: θ_e = {math.degrees(action.g5_theta_e):.1f}°, "
            f"O_w RPY = {fmt(rpy_deg(action.g5_O_w), 1)}°; MS1 ends at θ_sw = "
            f"{math.degrees(action.theta_sw_intermediate):.1f}°, "
            f"{', '.join(f'{k} {v:.3g}' for k, v in action.opt2_residuals.items())} from G1 ∪ G4"
        )
        lines.append(f"    intermediate q = {deg(action.q_intermediate)}°")
        lines.append(
            f"    {action.result.status}: "
            + "; ".join(
                f"MS{r.index + 1} {r.backend} {r.t_start:.2f}–{r.t_end:.2f} s"
                for r in action.result.segments
            )
            + f"; final q = {deg(action.q_final)}°; {len(decomposition.segments)} segments, "
            f"validated {action.result.validation.ok if action.result.validation else False}"
        )
    lines.append(
        f"same goal: final configurations {math.degrees(result.final_gap):.3f}° apart; "
        f"different paths: MS1 ends {math.degrees(result.intermediate_gap):.1f}° apart"
    )
    return "\n".join(lines)


def plot(result: Fig9Result, out: Path) -> Path:
    plt = pyplot()
    arm = result.arm
    figure, axes = plt.subplots(3, 1, figsize=(9, 10), sharex=False)
    for action, style in zip(result.actions, ("-", "--"), strict=True):
        trajectory = action.result.trajectory
        for j in range(7):
            axes[0 if action.label == "a" else 1].plot(
                trajectory.t, np.degrees(trajectory.q[:, j]), label=arm.joint_names[j]
            )
        swivel = np.unwrap([arm.cpsa(q).theta_sw for q in trajectory.q])
        axes[2].plot(
            trajectory.t,
            np.degrees(swivel),
            style,
            label=f"({action.label}) θ_sw, about {action.axis}",
        )
        axes[2].plot(
            trajectory.t,
            np.degrees([arm.hat(q).alpha for q in trajectory.q]),
            style,
            label=f"({action.label}) θ_e",
        )
        for record in action.result.segments:
            axes[0 if action.label == "a" else 1].axvline(record.t_start, color="0.8", lw=0.8)
    for k, label in enumerate(("(a) about r", "(b) about −z_b")):
        axes[k].set_title(f"{arm.name}: joints, action {label}")
        axes[k].set_ylabel("q [°]")
        axes[k].legend(fontsize=7, ncol=4)
    axes[2].axhline(math.degrees(result.actions[0].g4), color="k", lw=0.8, ls=":", label="G4")
    axes[2].set_ylabel("[°]")
    axes[2].set_xlabel("t [s]")
    axes[2].legend(fontsize=7)
    figure.tight_layout()
    path = out / f"fig9_{arm.name}.png"
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--robot", default="coman_right_arm")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default=None, help="plot folder (default /tmp/a2ml-experiments)")
    args = parser.parse_args(argv)
    result = run(args.robot, args.seed)
    print(report(result))
    print(f"plot: {plot(result, output_dir(args.out))}")


if __name__ == "__main__":
    main()
