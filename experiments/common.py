"""What the experiments share: the fig. 9 action texts, the start configurations, output
paths and small formatting helpers.

Frames: everything in the arm's base frame (COMAN: DWYTorso; Centauro: torso_2), x forward,
y left, z up; P_w relative to the shoulder centre S, as the paper's CPSA space has it.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from a2ml_tamp.arm import Arm

# -- sec. 6.3, fig. 9 ------------------------------------------------------------------------
G1 = "Pw Ow^g(Pw=[0.27, -0.10, 0.05], Ow=(f=[1, 0, 0], p=[0, 1, 0]))"
"""The higher-priority goal: the wrist 0.27 m in front of the shoulder, 0.10 m to its right,
0.05 m above it; fingers forward (f = x_b), palm normal leftward (p = y_b)."""
G2 = "Os^g(Os=(r=[cos(45deg), -sin(45deg), 0], l=[0, 0, -1]))"
"""The lower-priority goal: the upper arm horizontal, 45° to the right of forward; l down."""
AXES = {"a": "r", "b": "-z_b"}
"""MS1's path: the upper arm rotating about its own direction r (action a) or about −z_b (b)."""

G1_P_W = np.array([0.27, -0.10, 0.05])
G1_O_W = np.eye(3)  # [f, p, f×p] = [x_b, y_b, z_b]


def fig9_action(axis: str) -> str:
    """The type VII action of fig. 9 with MS1 rotating the upper arm about `axis`."""
    return f"GC(A) = {{{G1} // {G2}}}; PC(A) = {{Os^p(rotation, axis={axis}), soft}}"


COMAN_START_DEG = (-70.0, -43.0, 73.0, -105.0, -87.0, -10.0, -38.0)
"""The start of figs. 9–12 on COMAN [deg] (the paper's is unpublished): the upper arm
raised forward and out, elbow bent (α = 84°), forearm pronated, the fingers pointing
forward-left; see README.md for why."""


def coman_start(arm: Arm) -> np.ndarray:
    """COMAN's start configuration [rad] (COMAN_START_DEG)."""
    if arm.name != "coman_right_arm":
        raise ValueError(f"COMAN's start is for coman_right_arm, not {arm.name}")
    return np.radians(COMAN_START_DEG)


def same_posture(coman: Arm, other: Arm) -> np.ndarray:
    """The configuration of `other` with COMAN's start posture: the same HAT state (upper arm
    direction r, arm-plane normal l, elbow angle α, wrist frame O_w), by `other`'s IK."""
    return other.ik_hat(coman.hat(coman_start(coman)), other.home)


def start_for(arm: Arm, coman: Arm) -> np.ndarray:
    """The fig. 9 start on any arm: COMAN's own, or COMAN's posture on the other arm."""
    return coman_start(arm) if arm.name == "coman_right_arm" else same_posture(coman, arm)


# -- output ----------------------------------------------------------------------------------
def output_dir(path: str | os.PathLike[str] | None = None) -> Path:
    """Where plots go: `path`, else $A2ML_EXPERIMENTS_OUT, else /tmp/a2ml-experiments."""
    chosen = Path(
        path or os.environ.get("A2ML_EXPERIMENTS_OUT", "") or "/tmp/a2ml-experiments"
    ).expanduser()
    chosen.mkdir(parents=True, exist_ok=True)
    return chosen


def pyplot():  # type: ignore[no-untyped-def]
    """matplotlib.pyplot on the file-only Agg backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def rpy_deg(rotation: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw [deg] of a rotation matrix, R = R_z(yaw) R_y(pitch) R_x(roll) (the
    language's `rpy`)."""
    return np.degrees(Rotation.from_matrix(np.asarray(rotation)).as_euler("xyz"))


def deg(values: object) -> str:
    """Angles [rad] as a compact degree string."""
    array = np.atleast_1d(np.degrees(np.asarray(values, dtype=float)))
    return "[" + ", ".join(f"{v:.1f}" for v in array) + "]" if array.size > 1 else f"{array[0]:.1f}"


def fmt(values: object, digits: int = 3) -> str:
    array = np.atleast_1d(np.asarray(values, dtype=float))
    return "[" + ", ".join(f"{v:.{digits}f}" for v in array) + "]"


def angle_deg(a: float) -> float:
    return math.degrees(a)
