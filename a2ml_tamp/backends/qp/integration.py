"""How the velocity-level solvers (QP of eq. 7, GPM of eq. 15) turn joint velocities into a
trajectory: the trapezoid rule, on a fixed step.

The velocity a controller computes at sample k is the joint velocity q'_{k+1} at the NEXT
sample, and positions follow

    q_{k+1} = q_k + (q'_k + q'_{k+1}) dt / 2.

Between two samples the motion is then exactly a quadratic with a linear velocity, which is
the cubic Hermite curve `JointTrajectory` puts through (t, q, qd): the validator checks
precisely the motion that was integrated. Two consequences make limits easy to keep:

- |q'| between samples never exceeds its value at either sample;
- with the look-ahead q̃_k = q_k + q'_k dt/2 (where the joint would be half a step on),
  q̃_{k+1} = q̃_k + q'_{k+1} dt and q_{k+1} = (q̃_k + q̃_{k+1})/2; an extremum inside a step
  lies between q_k and q̃_k. So if q̃ stays within a bound at every sample, the whole curve
  does, and a bound on q'_{k+1} that keeps q̃_{k+1} inside keeps the trajectory inside;
  q'_{k+1} = 0 always does.
"""

from __future__ import annotations

import numpy as np

from a2ml_tamp.trajectory import JointTrajectory


class TrapezoidRecorder:
    """Samples of a motion integrated by the trapezoid rule at the fixed step `dt` [s].

    `q` is the configuration at the last sample, `qd` its velocity, `half_step` = qd·dt/2
    and `lookahead` the q̃ = q + qd·dt/2 of the module docstring (all views of internal
    buffers, read-only by convention). The motion starts at rest at `q_start`.
    """

    def __init__(self, q_start: np.ndarray, dt: float, capacity: int) -> None:
        self.dt = dt
        self._half = 0.5 * dt
        self._positions = np.empty((capacity + 1, 7))
        self._velocities = np.zeros((capacity + 1, 7))
        self._positions[0] = q_start
        self.count = 1
        self.q = self._positions[0]
        self.qd = self._velocities[0]
        self.lookahead = np.array(q_start, dtype=float)
        self.half_step = np.zeros(7)

    @property
    def capacity(self) -> int:
        return self._positions.shape[0] - 1

    def slot(self) -> np.ndarray:
        """The buffer of the next sample's velocity: write it there, then `advance()`."""
        return self._velocities[self.count]

    def advance(self, velocity: np.ndarray | None = None) -> np.ndarray:
        """Append the sample whose velocity is `velocity` [rad/s] (default: what was written
        into `slot()`); returns its q."""
        k = self.count
        if velocity is not None:
            self._velocities[k] = velocity
        velocity = self._velocities[k]
        half_step = np.multiply(velocity, self._half, out=self.half_step)
        q = np.add(self.lookahead, half_step, out=self._positions[k])  # q_{k+1} = q̃_k + v dt/2
        np.add(q, half_step, out=self.lookahead)  # q̃_{k+1} = q_{k+1} + v dt/2
        self.count = k + 1
        self.q = q
        self.qd = velocity
        return q

    def stop(self, acceleration_limit: np.ndarray | None = None) -> None:
        """End at rest: one last sample with zero velocity (q moves by qd·dt/2, to q̃); with
        an `acceleration_limit` [rad/s²], as many samples as braking at that limit takes
        (each velocity change at most limit·dt; the capacity must allow for them)."""
        if self.count <= 1 or not np.any(self.qd != 0.0):
            return
        if acceleration_limit is None:
            self.advance(np.zeros(7))
            return
        change = np.asarray(acceleration_limit, dtype=float) * self.dt
        while np.any(self.qd != 0.0) and self.count < self._positions.shape[0]:
            self.advance(self.qd - np.clip(self.qd, -change, change))

    def trajectory(self) -> JointTrajectory:
        count = self.count
        return JointTrajectory(
            self.dt * np.arange(count), self._positions[:count], self._velocities[:count]
        )
