"""Motion transfer (the paper's sec. 6.4 and 7): a recorded joint trajectory of any supported
arm read as A²ML — segmented at the speed minima of its CPSA/HAT variables, each segment
recognised as primitives with fitted parameters and fit errors — and replayed on another
arm through `plan_action`, positions scaled by the ratio of the arms' lengths.

    recording = read_recording("plan.json")          # or the CSV / ROS-style export
    description = describe(load_arm("coman_right_arm"), recording)
    print(description.text())                          # A²ML that `a2ml-tamp parse` reads
    transfer = replay(description, load_arm("centauro_right_arm"))
    transfer.ok, transfer.problems, transfer.wrist_errors()
"""

from importlib import import_module
from typing import Any

_EXPORTS = {
    "Description": "description",
    "describe": "description",
    "parse_description": "description",
    "PrimitiveFit": "recognition",
    "SegmentFit": "recognition",
    "recognise_segment": "recognition",
    "Recording": "recording",
    "read_recording": "recording",
    "recording_from_data": "recording",
    "Transfer": "retargeting",
    "length_ratio": "retargeting",
    "replay": "retargeting",
    "scaled_task": "retargeting",
    "Window": "segmentation",
    "segment_series": "segmentation",
    "StateSeries": "series",
    "state_series": "series",
    "UpperArmPose": "synthetic",
    "WristPose": "synthetic",
    "minimum_jerk": "synthetic",
    "minimum_jerk_recording": "synthetic",
}
"""Public name → its module. Imported on first use (PEP 562), so that the CLI can register
its subcommands (`a2ml_tamp.transfer.command`) without loading pinocchio for `--help`."""

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(import_module(f"a2ml_tamp.transfer.{_EXPORTS[name]}"), name)
