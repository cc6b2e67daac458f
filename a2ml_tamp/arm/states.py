"""The arm configuration in the paper's two representation spaces (section 4.2, fig. 2).

CPSA: wrist position P_w, wrist orientation O_w, swivel angle θ_sw.
HAT:  shoulder frame O_s = [r, l, r×l], elbow angle θ_e = α, wrist frame O_w = [f, p, f×p].

All vectors are in the arm's base frame (z up), lengths in m, angles in rad.
States are frozen and validated: unit vectors, r ⟂ l, f ⟂ p.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from a2ml_tamp.errors import A2mlError

UNIT_TOLERANCE = 1e-6


def _readonly(value: np.ndarray) -> np.ndarray:
    value = np.array(value, dtype=float)
    value.flags.writeable = False
    return value


def frame_from_axes(x_axis: np.ndarray, y_axis: np.ndarray) -> np.ndarray:
    """The rotation [x, y, x×y] (columns) of two orthonormal axes."""
    x0, x1, x2 = (float(v) for v in x_axis)
    y0, y1, y2 = (float(v) for v in y_axis)
    return np.array(
        [
            [x0, y0, x1 * y2 - x2 * y1],
            [x1, y1, x2 * y0 - x0 * y2],
            [x2, y2, x0 * y1 - x1 * y0],
        ]
    )


def _check_axes(name_x: str, x: np.ndarray, name_y: str, y: np.ndarray) -> None:
    values = []
    for name, v in ((name_x, x), (name_y, y)):
        if v.shape != (3,):
            raise A2mlError(f"{name} must be a 3-vector, got shape {v.shape}")
        a, b, c = v.tolist()
        norm_sq = a * a + b * b + c * c
        if not math.isfinite(norm_sq):
            raise A2mlError(f"{name} must be a finite 3-vector, got {v!r}")
        if abs(norm_sq - 1.0) > 2 * UNIT_TOLERANCE:
            raise A2mlError(f"{name} must be a unit vector (norm {math.sqrt(norm_sq):.9g})")
        values.append((a, b, c))
    (a0, a1, a2), (b0, b1, b2) = values
    dot = a0 * b0 + a1 * b1 + a2 * b2
    if abs(dot) > UNIT_TOLERANCE:
        raise A2mlError(f"{name_x} and {name_y} must be perpendicular (dot {dot:.3g})")


def _check_rotation(name: str, frame: np.ndarray) -> np.ndarray:
    frame = np.asarray(frame, dtype=float)
    if frame.shape != (3, 3) or not np.all(np.isfinite(frame)):
        raise A2mlError(f"{name} must be a finite 3x3 rotation matrix")
    if np.max(np.abs(frame.T @ frame - np.eye(3))) > 1e-6 or np.linalg.det(frame) < 0:
        raise A2mlError(f"{name} is not a rotation matrix (columns must be orthonormal, det +1)")
    return frame


@dataclass(frozen=True, eq=False)
class CpsaState:
    """Cartesian-posture-swivel-angle state.

    P_w: wrist centre W relative to the shoulder centre S [m] (3,);
    O_w: wrist frame [f, p, f×p] (3, 3), f the finger direction, p the outward palm normal;
    theta_sw: swivel angle [rad] in (−π, π], full circle as eq. 10 defines it.
    """

    P_w: np.ndarray
    O_w: np.ndarray
    theta_sw: float

    def __post_init__(self) -> None:
        p_w = np.asarray(self.P_w, dtype=float)
        if p_w.shape != (3,) or not np.all(np.isfinite(p_w)):
            raise A2mlError(f"P_w must be a finite 3-vector, got {self.P_w!r}")
        o_w = _check_rotation("O_w", self.O_w)
        if not math.isfinite(self.theta_sw):
            raise A2mlError("theta_sw must be finite")
        object.__setattr__(self, "P_w", _readonly(p_w))
        object.__setattr__(self, "O_w", _readonly(o_w))
        object.__setattr__(self, "theta_sw", float(self.theta_sw))

    @classmethod
    def trusted(cls, P_w: np.ndarray, O_w: np.ndarray, theta_sw: float) -> CpsaState:
        """A state from values already known to be valid (computed, not read): no checks.
        For the optimisers' and planners' inner loops; everything else uses the constructor."""
        state = object.__new__(cls)
        state.__dict__.update(P_w=P_w, O_w=O_w, theta_sw=float(theta_sw))
        return state

    @classmethod
    def from_axes(cls, P_w: np.ndarray, f: np.ndarray, p: np.ndarray, theta_sw: float) -> CpsaState:
        """From the finger and palm directions (each a unit vector, f ⟂ p)."""
        f = np.asarray(f, dtype=float)
        p = np.asarray(p, dtype=float)
        _check_axes("f", f, "p", p)
        return cls(np.asarray(P_w, dtype=float), frame_from_axes(f, p), theta_sw)

    @property
    def f(self) -> np.ndarray:
        return self.O_w[:, 0]

    @property
    def p(self) -> np.ndarray:
        return self.O_w[:, 1]

    def as_dict(self) -> dict[str, object]:
        return {
            "P_w": self.P_w.tolist(),
            "f": self.f.tolist(),
            "p": self.p.tolist(),
            "theta_sw": self.theta_sw,
        }


@dataclass(frozen=True, eq=False)
class HatState:
    """Human-arm-triangle state.

    r: upper-arm direction (E − S)/|E − S|; l: unit normal of the arm triangle S, E, W with
    l ∝ (W − E) × (E − S) (elbow extension turns the forearm about +l);
    alpha: the triangle's angle at E [rad] in [0, π] (θ_e = α); f, p: as in CpsaState.
    """

    r: np.ndarray
    l: np.ndarray
    alpha: float
    f: np.ndarray
    p: np.ndarray

    def __post_init__(self) -> None:
        r = np.asarray(self.r, dtype=float)
        l_axis = np.asarray(self.l, dtype=float)
        f = np.asarray(self.f, dtype=float)
        p = np.asarray(self.p, dtype=float)
        _check_axes("r", r, "l", l_axis)
        _check_axes("f", f, "p", p)
        if not (math.isfinite(self.alpha) and -1e-9 <= self.alpha <= math.pi + 1e-9):
            raise A2mlError(f"alpha must lie in [0, π], got {self.alpha!r}")
        for name, value in (("r", r), ("l", l_axis), ("f", f), ("p", p)):
            object.__setattr__(self, name, _readonly(value))
        object.__setattr__(self, "alpha", float(self.alpha))

    @classmethod
    def trusted_frames(cls, O_s: np.ndarray, theta_e: float, O_w: np.ndarray) -> HatState:
        """As `from_frames`, for values already known to be valid: no checks (inner loops)."""
        state = object.__new__(cls)
        state.__dict__.update(
            r=O_s[:, 0], l=O_s[:, 1], alpha=float(theta_e), f=O_w[:, 0], p=O_w[:, 1]
        )
        return state

    @classmethod
    def from_frames(cls, O_s: np.ndarray, theta_e: float, O_w: np.ndarray) -> HatState:
        """From the shoulder frame [r, l, r×l], the elbow angle and the wrist frame."""
        O_s = _check_rotation("O_s", O_s)
        O_w = _check_rotation("O_w", O_w)
        return cls(O_s[:, 0], O_s[:, 1], theta_e, O_w[:, 0], O_w[:, 1])

    @property
    def O_s(self) -> np.ndarray:
        return frame_from_axes(self.r, self.l)

    @property
    def theta_e(self) -> float:
        return self.alpha

    @property
    def O_w(self) -> np.ndarray:
        return frame_from_axes(self.f, self.p)

    def as_dict(self) -> dict[str, object]:
        return {
            "r": self.r.tolist(),
            "l": self.l.tolist(),
            "alpha": self.alpha,
            "f": self.f.tolist(),
            "p": self.p.tolist(),
        }
