"""The CPSA and HAT variables of an arm along a recording, smoothed, with their rates.

The recording is resampled on a uniform grid (`SAMPLE_STEP`) and its joint positions are
smoothed by a Savitzky–Golay filter (scipy; cubic, over `SMOOTHING_WINDOW`), which also
gives the joint rates q'. The state variables are then the arm's forward maps of the
smoothed q (`Arm.states`), and their rates the 7×7 Jacobians times q' (eq. 8, B.4):
[P_w', ω_w, θ_sw'] in CPSA and [ω_s, θ_e', ω_w] in HAT (ω: angular velocity in the base
frame). Sampling noise of a few mrad on q is smoothed away before anything is fitted.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import savgol_filter

from a2ml_tamp.arm import Arm
from a2ml_tamp.errors import InputError, Location
from a2ml_tamp.language import StateVariable
from a2ml_tamp.motion.timing import PEAK_SPEED
from a2ml_tamp.transfer.recording import Recording

SAMPLE_STEP = 0.01  # [s] the uniform grid the recording is resampled on
SMOOTHING_WINDOW = 0.21  # [s] Savitzky–Golay window (cubic) on q
SMOOTHING_ORDER = 3


@dataclass(frozen=True, eq=False)
class StateSeries:
    """Per sample i of the uniform grid t [s]: q, q' and both spaces' variables and rates.

    P_w [m] (N×3, from the shoulder centre), O_w and O_s (N×3×3), theta_sw, theta_e [rad] (N);
    rates: P_w' [m/s], omega_w, omega_s [rad/s] (N×3), theta_sw', theta_e' [rad/s] (N)."""

    arm: Arm
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    P_w: np.ndarray
    O_w: np.ndarray
    theta_sw: np.ndarray
    O_s: np.ndarray
    theta_e: np.ndarray
    P_w_rate: np.ndarray
    omega_w: np.ndarray
    theta_sw_rate: np.ndarray
    omega_s: np.ndarray
    theta_e_rate: np.ndarray

    def __len__(self) -> int:
        return len(self.t)

    def speeds(self) -> dict[StateVariable, np.ndarray]:
        """|rate| of each variable, per sample ([m/s] for P_w, [rad/s] for the others)."""
        return {
            StateVariable.P_W: np.linalg.norm(self.P_w_rate, axis=1),
            StateVariable.O_W: np.linalg.norm(self.omega_w, axis=1),
            StateVariable.THETA_SW: np.abs(self.theta_sw_rate),
            StateVariable.O_S: np.linalg.norm(self.omega_s, axis=1),
            StateVariable.THETA_E: np.abs(self.theta_e_rate),
        }

    def normalised_speed(self) -> np.ndarray:
        """sqrt(Σ_k (|x_k'| / v_k)²) over the five variables, v_k the nominal peak speeds of
        `a2ml_tamp.execution.timing.PEAK_SPEED` (0.3 m/s for P_w, 0.9–1.2 rad/s for the
        angles): one dimensionless speed of the whole arm in both spaces."""
        total = np.zeros(len(self.t))
        for variable, speed in self.speeds().items():
            total += (speed / PEAK_SPEED[variable]) ** 2
        return np.sqrt(total)


def _window_samples(count: int) -> int:
    window = round(SMOOTHING_WINDOW / SAMPLE_STEP) | 1  # odd
    if count <= SMOOTHING_ORDER + 1:
        return 0
    return min(window, count if count % 2 == 1 else count - 1)


def state_series(arm: Arm, recording: Recording) -> StateSeries:
    """The smoothed state variables of `arm` along `recording` (module docstring)."""
    uniform = recording.resampled(SAMPLE_STEP)
    window = _window_samples(len(uniform.t))
    if window <= SMOOTHING_ORDER:
        raise InputError(
            f"the recording lasts {recording.duration:.3f} s: too short to describe",
            Location(recording.source),
        )
    q = savgol_filter(uniform.q, window, SMOOTHING_ORDER, axis=0, mode="interp")
    qd = savgol_filter(
        uniform.q, window, SMOOTHING_ORDER, deriv=1, delta=SAMPLE_STEP, axis=0, mode="interp"
    )
    count = len(uniform.t)
    P_w = np.empty((count, 3))
    O_w = np.empty((count, 3, 3))
    O_s = np.empty((count, 3, 3))
    theta_sw = np.empty(count)
    theta_e = np.empty(count)
    cpsa_rate = np.empty((count, 7))
    hat_rate = np.empty((count, 7))
    for i in range(count):
        differential = arm.differential(q[i])  # one pinocchio pass: states and Jacobians
        cpsa, hat = differential.cpsa, differential.hat
        P_w[i], O_w[i], theta_sw[i] = cpsa.P_w, cpsa.O_w, cpsa.theta_sw
        O_s[i], theta_e[i] = hat.O_s, hat.theta_e
        assert differential.J_cs is not None  # space "both"
        cpsa_rate[i] = differential.J_cs @ qd[i]
        hat_rate[i] = differential.J_tr @ qd[i]
    return StateSeries(
        arm=arm,
        t=uniform.t,
        q=q,
        qd=qd,
        P_w=P_w,
        O_w=O_w,
        theta_sw=np.unwrap(theta_sw),
        O_s=O_s,
        theta_e=theta_e,
        P_w_rate=cpsa_rate[:, 0:3],
        omega_w=cpsa_rate[:, 3:6],
        theta_sw_rate=cpsa_rate[:, 6],
        omega_s=hat_rate[:, 0:3],
        theta_e_rate=hat_rate[:, 3],
    )
