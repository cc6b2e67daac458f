"""Motion transfer, worked example (the paper's sec. 7): a wave recorded on the
human-proportioned arm, described in A²ML, replayed on COMAN and on Centauro.

The "recording" is not a plan of ours: minimum-jerk wrist strokes (raise the hand beside
the head, wave three times across, lower it) through the human arm's IK, sampled at 100 Hz
with 2 mrad of joint noise. Run from the repository root:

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
SWING = 0.06  # [m] half the wave's stroke, along y


def wave_recording(noise: float = NOISE, seed: int = 0):  # type: ignore[no-untyped-def]
    """The recorded wave on the human arm (module docstring)."""
    arm = load_arm(SOURCE)
    rest = arm.cpsa(arm.home)
    up = arm.cpsa(arm.ik_cpsa(_raised(arm), arm.home))

    def at(dy: float) -> WristPose:
        return WristPose((up.P_w[0], up.P_w[1] + dy, up.P_w[2]), up.O_w, up.theta_sw)

    down = WristPose(tuple(rest.P_w), rest.O_w, rest.theta_sw)
    poses = [down, at(0.0), at(SWING), at(-SWING), at(SWING), at(0.0), down]
    durations = [1.6, 0.6, 1.0, 1.0, 0.6, 1.6]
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
        axis.plot(points[:, 1], points[:, 2], lw=1.5)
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
    echo("\nretargeting errors per arm (wrist path vs the recorded one scaled by k):")
    for name in TARGETS:
        transfer = replay(description, load_arm(name))
        transfers[name] = transfer
        errors = transfer.wrist_errors()
        reach = transfer.target.l_u + transfer.target.l_f
        status = (
            "reproduced" if transfer.ok else "NOT fully reproduced: " + "; ".join(transfer.problems)
        )
        echo(
            f"  {name}: k = {transfer.ratio:.3f}, {status}; Hausdorff "
            f"{errors['hausdorff'] * 1000:.1f} mm ({100 * errors['hausdorff'] / reach:.1f} % of "
            f"the reach), worst segment end {errors['goal_max'] * 1000:.1f} mm and "
            f"{np.degrees(errors['orientation_max']):.2f} deg (O_w), validated: "
            f"{transfer.task_result.verification['ok']}"
        )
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
