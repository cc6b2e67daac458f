"""The `describe` and `transfer` subcommands of the CLI (their whole behaviour; cli.py only
registers them). Bad input raises A2mlError, which the CLI prints with its location."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

from a2ml_tamp.errors import InputError, Location

if TYPE_CHECKING:  # the heavy modules load when a command runs, not for `--help`
    from a2ml_tamp.arm import Arm
    from a2ml_tamp.transfer.description import Description
    from a2ml_tamp.transfer.recording import Recording


def _source_arm(recording: Recording, robot: str | None, option: str) -> Arm:
    """The arm the recording was made on: `robot`, else the one a plan result names (rebuilt
    from the result's own URDF and descriptor fields when it is not a shipped one)."""
    from a2ml_tamp.arm import load_arm

    if robot is None and recording.robot_data is not None:
        from a2ml_tamp.outputs.result_arm import arm_of_result

        return arm_of_result({"robot": recording.robot_data})
    name = robot or recording.robot
    if name is None:
        raise InputError(
            f"the recording does not name its robot: give {option} ROBOT",
            Location(recording.source),
        )
    arm = load_arm(name)
    if recording.robot is not None and robot is not None and recording.robot != arm.name:
        raise InputError(
            f"the recording was made on {recording.robot}, not {arm.name} ({option})",
            Location(recording.source, field="robot.name"),
        )
    return arm


def _description(path: str, robot: str | None, option: str) -> Description:
    from a2ml_tamp.transfer.description import describe
    from a2ml_tamp.transfer.recording import read_recording

    recording = read_recording(Path(path))
    return describe(_source_arm(recording, robot, option), recording)


def run_describe(args: argparse.Namespace, out: TextIO) -> int:
    """`a2ml-tamp describe RECORDING [--robot ROBOT]`: print the A²ML description."""
    out.write(_description(args.recording, args.robot, "--robot").text())
    return 0


def run_transfer(args: argparse.Namespace, out: TextIO) -> int:
    """`a2ml-tamp transfer RECORDING --from R --to R [--scene S] [--out plan.json]`."""
    from a2ml_tamp.arm import load_arm
    from a2ml_tamp.facade import resolve_scene
    from a2ml_tamp.outputs.exports import write_export
    from a2ml_tamp.outputs.result import result_to_json
    from a2ml_tamp.transfer.retargeting import replay

    description = _description(args.recording, args.source, "--from")
    target = load_arm(args.target)
    scene = resolve_scene(args.scene, None).in_base_frame(target.shoulder_centre, target.name)
    transfer = replay(description, target, scene, axes=args.axes, seed=args.seed)
    errors = transfer.wrist_errors()
    out.write(
        f"{description.arm.name} → {target.name}: k = {transfer.ratio:.4f}; "
        f"{len(description.segments)} segments in {len(description.actions)} actions; start "
        f"by {transfer.start_from} IK\n"
    )
    for replayed in transfer.replays:
        verdict = (
            "reproduced" if replayed.problem is None else f"NOT reproduced: {replayed.problem}"
        )
        out.write(f"  A{replayed.index + 1} ({replayed.backends}): {verdict}\n")
    out.write(
        f"wrist path vs the recorded one scaled: Hausdorff {errors['hausdorff'] * 1000:.1f} mm, "
        f"worst segment end {errors['goal_max'] * 1000:.1f} mm and "
        f"{math.degrees(errors['orientation_max']):.2f} deg (O_w); validated: "
        f"{transfer.task_result.verification['ok']}\n"
    )
    if args.out:
        write_export(result_to_json(transfer.task_result), Path(args.out), args.format)
        out.write(f"wrote {args.out} ({args.format})\n")
    return 0 if transfer.ok else 1


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register `describe` and `transfer` on the CLI's subparsers."""
    describe_parser = sub.add_parser(
        "describe", help="print a recorded arm motion (plan JSON, CSV, ROS JSON) as A²ML"
    )
    describe_parser.add_argument("recording", metavar="RECORDING")
    describe_parser.add_argument(
        "--robot", help="the arm it was recorded on (default: the one a plan result names)"
    )
    describe_parser.set_defaults(handler=run_describe)

    transfer = sub.add_parser(
        "transfer", help="replay a recorded arm motion on another arm (sec. 7)"
    )
    transfer.add_argument("recording", metavar="RECORDING")
    transfer.add_argument(
        "--from", dest="source", help="the recorded arm (default: the one a plan result names)"
    )
    transfer.add_argument("--to", dest="target", required=True, help="the arm to replay it on")
    transfer.add_argument("--scene", help="a scene file for the target arm (default: none)")
    transfer.add_argument(
        "--axes",
        default="arm",
        choices=("arm", "base"),
        help="r and l of rotations: the target's own (arm) or the recorded arm's as fixed "
        "vectors (base: keeps the recorded orientations)",
    )
    transfer.add_argument("--seed", type=int, default=0)
    transfer.add_argument("--out", help="write the replay as a plan result here")
    transfer.add_argument("--format", default="json", choices=("json", "csv", "ros"))
    transfer.set_defaults(handler=run_transfer)
