"""An explicit wrist motion for the GPM baseline: P_w(t) and O_w(t), from samples or a function.

The paper's sec. 6.3 runs the GPM (eqs. 15–16) not only along a segment's straight wrist
line but along three semi-elliptic detours around a column (fig. 12). Such a path is given
here as samples or as a function of time, and the GPM tracks it:

    path = WristPath.from_function(lambda t: (P_w(t), O_w(t)), duration=2.0)
    path = WristPath.from_samples(t, P_w, O_w)      # t (n,), P_w (n, 3), O_w (n, 3, 3)
    result = GpmSolver().track(arm, world, path, q_start, time_budget=5.0)

P_w is the wrist centre relative to the shoulder centre [m], O_w = [f, p, f×p], both in the
arm's base frame; t [s] from the path's start. Between samples P_w is interpolated linearly
and O_w along the shortest rotation (slerp); the reference velocity X' the GPM needs comes
from central differences on its control grid (angular velocities in the base frame).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation, Slerp

from a2ml_tamp.errors import A2mlError
from a2ml_tamp.trajectory import frozen_array

_ROTATION_TOLERANCE = 1e-6


@dataclass(frozen=True, eq=False)
class WristPath:
    """Samples of a wrist motion: times t (n,) [s] strictly increasing from 0, P_w (n, 3) [m]
    and O_w (n, 3, 3) rotation matrices, base frame. Arrays are read-only."""

    t: np.ndarray
    P_w: np.ndarray
    O_w: np.ndarray

    def __post_init__(self) -> None:
        t = np.asarray(self.t, dtype=float).reshape(-1)
        p_w = np.asarray(self.P_w, dtype=float)
        o_w = np.asarray(self.O_w, dtype=float)
        n = t.shape[0]
        if n < 2 or p_w.shape != (n, 3) or o_w.shape != (n, 3, 3):
            raise A2mlError(
                f"a wrist path needs n ≥ 2 samples: t (n,), P_w (n, 3), O_w (n, 3, 3); got "
                f"{t.shape}, {p_w.shape}, {o_w.shape}"
            )
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(p_w)) and np.all(np.isfinite(o_w))):
            raise A2mlError("a wrist path must be finite")
        if t[0] != 0.0 or np.any(np.diff(t) <= 0.0):
            raise A2mlError("a wrist path's times must start at 0 and increase strictly")
        orthogonality = np.abs(np.einsum("nji,njk->nik", o_w, o_w) - np.eye(3)).max()
        if orthogonality > _ROTATION_TOLERANCE or np.any(np.linalg.det(o_w) < 0.0):
            raise A2mlError("every O_w of a wrist path must be a rotation matrix")
        object.__setattr__(self, "t", frozen_array(t))
        object.__setattr__(self, "P_w", frozen_array(p_w))
        object.__setattr__(self, "O_w", frozen_array(o_w))

    @classmethod
    def from_samples(cls, t: ArrayLike, P_w: ArrayLike, O_w: ArrayLike) -> WristPath:
        """From sampled arrays (see the class docstring)."""
        return cls(np.asarray(t), np.asarray(P_w), np.asarray(O_w))

    @classmethod
    def from_function(
        cls,
        function: Callable[[float], tuple[ArrayLike, ArrayLike]],
        duration: float,
        dt: float = 0.01,
    ) -> WristPath:
        """Sample `function(t) -> (P_w (3,), O_w (3, 3))` every `dt` [s] over [0, duration]."""
        if not (math.isfinite(duration) and duration > 0.0 and math.isfinite(dt) and dt > 0.0):
            raise A2mlError(f"duration and dt must be positive, got {duration!r}, {dt!r}")
        count = max(2, math.ceil(duration / dt - 1e-9) + 1)
        times = np.linspace(0.0, duration, count)
        values = [function(float(time)) for time in times]
        return cls(
            times,
            np.array([value[0] for value in values], dtype=float),
            np.array([value[1] for value in values], dtype=float),
        )

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    def sample(self, times: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """P_w (m, 3), O_w (m, 3, 3), P_w' (m, 3) [m/s] and ω_w (m, 3) [rad/s] at `times`, an
        evenly spaced grid [s] (clamped to [0, duration]); velocities by central differences
        on that grid (one-sided at its ends)."""
        grid = np.clip(np.asarray(times, dtype=float).reshape(-1), 0.0, self.duration)
        positions = np.column_stack([np.interp(grid, self.t, self.P_w[:, i]) for i in range(3)])
        rotations = Slerp(self.t, Rotation.from_matrix(self.O_w))(grid)
        matrices = rotations.as_matrix()
        if grid.shape[0] < 2:
            return positions, matrices, np.zeros_like(positions), np.zeros_like(positions)
        step = np.gradient(grid)
        step[step == 0.0] = 1.0
        linear = np.gradient(positions, axis=0) / step[:, None]
        # ω from the rotation between the neighbours: log(R_{k+1} R_{k−1}ᵀ) / (t_{k+1} − t_{k−1})
        after = np.concatenate([np.arange(1, grid.shape[0]), [grid.shape[0] - 1]])
        before = np.concatenate([[0], np.arange(grid.shape[0] - 1)])
        span = grid[after] - grid[before]
        span[span == 0.0] = 1.0
        turn = (rotations[after] * rotations[before].inv()).as_rotvec()
        angular = turn / span[:, None]
        return positions, matrices, linear, angular
