"""Joint trajectories: the one output type every segment solver returns.

A trajectory is sampled at times t (strictly increasing, seconds) with joint positions
q [rad] and velocities qd [rad/s]; between samples it is the cubic Hermite curve
through both, so positions and velocities stay continuous when it is resampled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from a2ml_tamp.errors import A2mlError


def frozen_array(array: np.ndarray) -> np.ndarray:
    """`array` as read-only, C-contiguous floats (a view when it already is one)."""
    array = np.ascontiguousarray(array, dtype=float)
    array.flags.writeable = False
    return array


def hermite_accelerations(t: np.ndarray, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """q̈ [rad/s²] of the cubic Hermite curve through samples (t, q, qd) at both ends of each
    sample interval, (K, 2, n) for K intervals: [:, 0] at its start, [:, 1] at its end. On an
    interval q̈ is linear in time, so these are its extremes; at an inner sample the two
    sides may differ (the curve is C¹)."""
    t, q, qd = np.asarray(t, float), np.asarray(q, float), np.asarray(qd, float)
    h = np.diff(t)[:, None]
    v0, v1 = qd[:-1] * h, qd[1:] * h
    a = 2 * q[:-1] + v0 - 2 * q[1:] + v1
    b = -3 * q[:-1] - 2 * v0 + 3 * q[1:] - v1
    return np.stack([2 * b / h**2, (6 * a + 2 * b) / h**2], axis=1)


@dataclass(frozen=True, eq=False)
class JointTrajectory:
    """Samples (t, q, qd) of a 7-joint (or n-joint) motion; arrays are read-only."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray

    def __post_init__(self) -> None:
        t = np.asarray(self.t, dtype=float).reshape(-1)
        q = np.asarray(self.q, dtype=float)
        qd = np.asarray(self.qd, dtype=float)
        if q.ndim != 2 or q.shape[0] != t.shape[0] or qd.shape != q.shape:
            raise A2mlError(f"trajectory shapes disagree: t {t.shape}, q {q.shape}, qd {qd.shape}")
        if t.shape[0] == 0:
            raise A2mlError("a trajectory needs at least one sample")
        if t.shape[0] > 1 and np.any(np.diff(t) <= 0.0):
            raise A2mlError("trajectory times must increase strictly")
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
            raise A2mlError("trajectory has non-finite positions or velocities")
        object.__setattr__(self, "t", frozen_array(t))
        object.__setattr__(self, "q", frozen_array(q))
        object.__setattr__(self, "qd", frozen_array(qd))

    @classmethod
    def stationary(cls, q: np.ndarray, t: float = 0.0) -> JointTrajectory:
        """A single sample at rest."""
        q = np.asarray(q, dtype=float).reshape(1, -1)
        return cls(np.array([t]), q, np.zeros_like(q))

    @property
    def t_start(self) -> float:
        return float(self.t[0])

    @property
    def t_end(self) -> float:
        return float(self.t[-1])

    @property
    def duration(self) -> float:
        return self.t_end - self.t_start

    @property
    def dof(self) -> int:
        return int(self.q.shape[1])

    def __len__(self) -> int:
        return int(self.t.shape[0])

    def at(self, time: float) -> tuple[np.ndarray, np.ndarray]:
        """(q, qd) at `time` by cubic Hermite interpolation; clamped outside [t_start, t_end]."""
        t = self.t
        if time <= t[0] or len(t) == 1:
            return self.q[0].copy(), (self.qd[0].copy() if time == t[0] else np.zeros(self.dof))
        if time >= t[-1]:
            return self.q[-1].copy(), (self.qd[-1].copy() if time == t[-1] else np.zeros(self.dof))
        k = int(np.searchsorted(t, time, side="right")) - 1
        h = t[k + 1] - t[k]
        s = (time - t[k]) / h
        q0, q1 = self.q[k], self.q[k + 1]
        v0, v1 = self.qd[k] * h, self.qd[k + 1] * h
        s2, s3 = s * s, s * s * s
        pos = (
            (2 * s3 - 3 * s2 + 1) * q0
            + (s3 - 2 * s2 + s) * v0
            + (-2 * s3 + 3 * s2) * q1
            + (s3 - s2) * v1
        )
        vel = (
            (6 * s2 - 6 * s) * q0
            + (3 * s2 - 4 * s + 1) * v0
            + (-6 * s2 + 6 * s) * q1
            + (3 * s2 - 2 * s) * v1
        ) / h
        return pos, vel

    def resampled(self, times: np.ndarray) -> JointTrajectory:
        """The same motion sampled at `times` (within [t_start, t_end])."""
        times = np.asarray(times, dtype=float)
        qs = np.empty((times.shape[0], self.dof))
        qds = np.empty_like(qs)
        for i, time in enumerate(times):
            qs[i], qds[i] = self.at(float(time))
        return JointTrajectory(times, qs, qds)

    def shifted(self, dt: float) -> JointTrajectory:
        """The same motion, `dt` seconds later."""
        return JointTrajectory(self.t + dt, self.q, self.qd)

    def window(self, t_from: float, t_to: float) -> JointTrajectory:
        """The samples with t_from <= t <= t_to."""
        mask = (self.t >= t_from) & (self.t <= t_to)
        if not np.any(mask):
            raise A2mlError(f"no samples in [{t_from}, {t_to}]")
        return JointTrajectory(self.t[mask], self.q[mask], self.qd[mask])

    def then(self, other: JointTrajectory) -> JointTrajectory:
        """`other` appended after this one ends (sequential connection); `other` is shifted
        to start where this ends, and a shared first sample is merged."""
        if other.dof != self.dof:
            raise A2mlError(f"cannot join trajectories of {self.dof} and {other.dof} joints")
        shifted = other.shifted(self.t_end - other.t_start)
        if not np.allclose(shifted.q[0], self.q[-1], atol=1e-9):
            raise A2mlError(
                "sequential trajectories do not meet: the next one starts "
                f"{float(np.max(np.abs(shifted.q[0] - self.q[-1]))):.3g} rad away"
            )
        return JointTrajectory(
            np.concatenate([self.t, shifted.t[1:]]),
            np.concatenate([self.q, shifted.q[1:]]),
            np.concatenate([self.qd, shifted.qd[1:]]),
        )
