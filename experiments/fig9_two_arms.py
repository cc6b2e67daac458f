"""The fig. 9 actions on COMAN and on Centauro: the same language text, different joints.

Sec. 6.4 makes the point with a whole task; here it is made with the two fig. 9 actions.
Both arms start in the same posture — COMAN's start (README.md) as a HAT state (r, l, α,
O_w), which Centauro's IK turns into its own joints — and are given the identical A²ML text
(`fig9_action`). The decomposition, the optimisers and the solvers work per arm through its
kinematics and limits alone; so the figures (G4, S_Os, G5) and the joint trajectories
differ while the segments' structure (eq. 12) is the same.

    python experiments/fig9_two_arms.py [--out DIR]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

if __package__ in (None, ""):  # run as a script: python experiments/fig9_two_arms.py
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from experiments import fig9
from experiments.common import AXES, deg, fig9_action, output_dir, pyplot

ROBOTS = ("coman_right_arm", "centauro_right_arm")


def run(seed: int = 0) -> dict[str, fig9.Fig9Result]:
    return {robot: fig9.run(robot, seed) for robot in ROBOTS}


def report(results: dict[str, fig9.Fig9Result]) -> str:
    lines = ["the same text on two arms:"]
    for label, axis in AXES.items():
        lines.append(f"  ({label}) {fig9_action(axis)}")
    header = f"{'':22}" + "".join(f"{robot:>52}" for robot in results)
    lines.append(header)

    def row(name: str, values: list[str]) -> None:
        lines.append(f"{name:22}" + "".join(f"{v:>52}" for v in values))

    row("start q [°]", [deg(r.q_start) for r in results.values()])
    row("G4 θ_sw [°]", [f"{math.degrees(r.actions[0].g4):.1f}" for r in results.values()])
    for k, label in enumerate(AXES):
        row(
            f"({label}) S_Os [°]",
            [f"{math.degrees(r.actions[k].size):.1f}" for r in results.values()],
        )
        row(
            f"({label}) G5 θ_e [°]",
            [f"{math.degrees(r.actions[k].g5_theta_e):.1f}" for r in results.values()],
        )
        row(
            f"({label}) MS1 end q [°]", [deg(r.actions[k].q_intermediate) for r in results.values()]
        )
        row(f"({label}) final q [°]", [deg(r.actions[k].q_final) for r in results.values()])
        row(
            f"({label}) solvers",
            [" ".join(s.backend for s in r.actions[k].result.segments) for r in results.values()],
        )
    return "\n".join(lines)


def plot(results: dict[str, fig9.Fig9Result], out: Path) -> Path:
    plt = pyplot()
    figure, axes = plt.subplots(2, 2, figsize=(12, 7), sharex="col")
    for column, (robot, result) in enumerate(results.items()):
        for row, action in enumerate(result.actions):
            trajectory = action.result.trajectory
            axis = axes[row][column]
            for j in range(7):
                axis.plot(trajectory.t, np.degrees(trajectory.q[:, j]), label=f"q{j + 1}")
            axis.set_title(f"{robot}: ({action.label}) about {action.axis}")
            axis.set_ylabel("q [°]")
            axis.legend(fontsize=7, ncol=4)
    for axis in axes[1]:
        axis.set_xlabel("t [s]")
    figure.tight_layout()
    path = out / "fig9_two_arms.png"
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default=None)
    args = parser.parse_args(argv)
    results = run(args.seed)
    print(report(results))
    print(f"plot: {plot(results, output_dir(args.out))}")


if __name__ == "__main__":
    main()
