"""Motion transfer, worked example (the paper's sec. 7): a wave recorded on the
human-proportioned arm, described in A²ML, replayed on COMAN and on Centauro.

The "recording" is not a plan of ours: minimum-jerk strokes through the human arm's IK,
sampled at 100 Hz with 2 mrad of joint noise — the wrist raised beside the head along a line
(CPSA), the forearm swung four times by turning the upper arm ±20° about its own axis r with
the hand going along (HAT, the receptionist domain's wave), the wrist lowered along a line.
Each arm replays it twice: r and l of the turns as its own axes (A²ML's meaning, axes
"arm") and as the human arm's fixed vectors (axes "base"). Run from the repository root:

    .venv/bin/python experiments/wave_transfer.py [--out DIR]

It writes (to DIR, else $A2ML_EXPERIMENTS_OUT, else /tmp/a2ml-experiments) wave_human.csv
(the recording, in the CSV export format), wave.a2ml (its description),
wave_<robot>.json (each replay as a plan result), wrist_paths.png
(the three wrist paths side by side) and prints the fit errors per primitive and the
retargeting errors per arm.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path
from typing import Any

import numpy as np

if __package__ in (None, ""):  # run as a script: python experiments/wave_transfer.py
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from a2ml_tamp import load_arm
from a2ml_tamp.outputs.exports import write_export
from a2ml_tamp.outputs.result import result_to_json
from a2ml_tamp.transfer import (
    UpperArmPose,
    WristPose,
    describe,
    minimum_jerk_recording,
    read_recording,
    replay,
)
from experiments.common import output_dir, pyplot

SOURCE = "human_right_arm"
TARGETS = ("coman_right_arm", "centauro_right_arm")
NOISE = 0.002  # [rad] joint noise of the recording
RAISED = (0.279, -0.249, 0.191)  # [m] the wrist beside the head (from the shoulder)
SWING = np.radians(20.0)  # [rad] the upper arm's turn about r either way


def wave_recording(noise: float = NOISE, seed: int = 0):  # type: ignore[no-untyped-def]
    """The recorded wave on the human arm (module docstring)."""
    from scipy.spatial.transform import Rotation

    arm = load_arm(SOURCE)
    rest = arm.cpsa(arm.home)
    q_up = arm.ik_cpsa(_raised(arm), arm.home)
    up, raised = arm.cpsa(q_up), arm.hat(q_up)

    def swing(angle: float) -> UpperArmPose:
        turn = Rotation.from_rotvec(angle * raised.O_s[:, 0]).as_matrix()
        return UpperArmPose(turn @ raised.O_s, raised.theta_e, turn @ raised.O_w)

    down = WristPose(tuple(rest.P_w), rest.O_w, rest.theta_sw)
    hand_up = WristPose(tuple(up.P_w), up.O_w, up.theta_sw)
    poses = [down, hand_up, swing(SWING), swing(-SWING), swing(SWING), swing(0.0), down]
    durations = [1.6, 0.7, 1.0, 1.0, 0.7, 1.6]
    recording = minimum_jerk_recording(arm, poses, durations, source="wave_human.csv")
    return recording.with_noise(noise, seed) if noise > 0 else recording


def _raised(arm):  # type: ignore[no-untyped-def]
    from a2ml_tamp.arm import CpsaState

    q = np.array([-1.255, -0.836, -0.053, -1.486, 0.492, -0.187, 0.196])  # a raised hand
    state = arm.cpsa(q)
    return CpsaState.trusted(np.array(RAISED), state.O_w, state.theta_sw)


def write_csv(recording, path: Path) -> None:  # type: ignore[no-untyped-def]
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(["t", *(f"q{i + 1}" for i in range(7))])
        for t, q in zip(recording.t, recording.q, strict=True):
            writer.writerow([repr(float(t)), *(repr(float(v)) for v in q)])


def plot_wrist_paths(paths: dict[str, np.ndarray], path: Path) -> None:
    plt = pyplot()
    figure, axes = plt.subplots(1, len(paths), figsize=(4.2 * len(paths), 4.2))
    for axis, (name, points) in zip(axes, paths.items(), strict=True):
        axis.plot(points[:, 1], points[:, 2], lw=1.2)
        axis.plot(points[0, 1], points[0, 2], "o", color="k", ms=4, label="start")
        axis.set_title(name, fontsize=10)
        axis.set_xlabel("y [m] (from the shoulder, left +)")
        axis.set_ylabel("z [m] (up +)")
        axis.set_aspect("equal", adjustable="datalim")
        axis.invert_xaxis()  # seen from the front
        axis.grid(alpha=0.3)
    axes[0].legend(loc="lower left", fontsize=8)
    figure.suptitle("wrist centre paths, seen from the front: recorded (human) and replayed")
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def run(out: Path, echo: Any = print) -> dict[str, Any]:
    """The whole example into `out`; returns the description and each arm's transfer."""
    csv_path = out / "wave_human.csv"
    write_csv(wave_recording(), csv_path)
    recording = read_recording(csv_path)
    source = load_arm(SOURCE)
    description = describe(source, recording)
    text = description.text()
    (out / "wave.a2ml").write_text(text, encoding="utf-8")
    echo(text)
    echo("fit errors per primitive (recorded wave on the human arm):")
    for number, fit in enumerate(description.segments, start=1):
        errors = ", ".join(f.describe() for f in fit.fits)
        echo(f"  MS{number} ({fit.space.value}): {errors}")
    paths = {f"{SOURCE} (recorded)": description.series.P_w}
    transfers = {}
    echo("\nretargeting errors per arm (against the recording, positions scaled by k):")
    for name in TARGETS:
        for axes in ("arm", "base"):
            transfer = replay(description, load_arm(name), axes=axes)
            transfers[(name, axes)] = transfer
            errors = transfer.wrist_errors()
            turn = np.degrees(errors["orientation_max"])
            valid = transfer.task_result.verification["ok"]
            reach = transfer.target.l_u + transfer.target.l_f
            status = (
                "reproduced"
                if transfer.ok
                else "NOT fully reproduced: " + "; ".join(transfer.problems)
            )
            echo(
                f"  {name}, axes {axes}: k = {transfer.ratio:.3f}, {status}; wrist path "
                f"Hausdorff {errors['hausdorff'] * 1000:.1f} mm "
                f"({100 * errors['hausdorff'] / reach:.1f} % of the reach); worst segment end "
                f"{errors['goal_max'] * 1000:.1f} mm, O_w {turn:.2f} deg; validated: {valid}"
            )
            if axes != "arm":
                continue
            write_export(result_to_json(transfer.task_result), out / f"wave_{name}.json")
            trajectory = transfer.task_result.trajectory
            paths[f"{name} (replayed, k = {transfer.ratio:.2f})"] = np.array(
                [transfer.target.cpsa(q).P_w for q in trajectory.q]
            )
    plot_wrist_paths(paths, out / "wrist_paths.png")
    echo(f"\nwrote {out}/wave_human.csv, wave.a2ml, wave_<robot>.json, wrist_paths.png")
    return {"description": description, "transfers": transfers}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", help="output directory")
    args = parser.parse_args()
    run(output_dir(args.out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
