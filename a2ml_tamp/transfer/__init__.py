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

from a2ml_tamp.transfer.description import Description, describe, parse_description
from a2ml_tamp.transfer.recognition import PrimitiveFit, SegmentFit, recognise_segment
from a2ml_tamp.transfer.recording import Recording, read_recording, recording_from_data
from a2ml_tamp.transfer.retargeting import Transfer, length_ratio, replay, scaled_task
from a2ml_tamp.transfer.segmentation import Window, segment_series
from a2ml_tamp.transfer.series import StateSeries, state_series
from a2ml_tamp.transfer.synthetic import WristPose, minimum_jerk, minimum_jerk_recording

__all__ = [
    "Description",
    "PrimitiveFit",
    "Recording",
    "SegmentFit",
    "StateSeries",
    "Transfer",
    "Window",
    "WristPose",
    "describe",
    "length_ratio",
    "minimum_jerk",
    "minimum_jerk_recording",
    "parse_description",
    "read_recording",
    "recognise_segment",
    "recording_from_data",
    "replay",
    "scaled_task",
    "segment_series",
    "state_series",
]
