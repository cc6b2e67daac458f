"""Eq. 9's reference kept within the wrist joints' limits before the QP of eq. 7 tracks it.

Eq. 9 interpolates every variable of a segment on its own (a line for P_w, a geodesic for
O_w, …) with one bell σ(t) shared by all. Both ends lie within the joint limits, but the
configurations between them need not: a swivel angle moved while the hand is held, or a
hand turned while the upper arm rotates, can take a wrist joint beyond its range mid-way.
The QP then meets the limit there; its position and braking bounds stop that joint, the
variables it drives lag their reference and the feedback K e catches up afterwards: the
speed has two bells or more (and a held wrist drifts while it catches up).

In both spaces the wrist joints q5..q7 move O_w alone (P_w and θ_sw, or O_s and θ_e, are
fixed by q1..q4), so O_w's reference can be re-planned without touching the others. With
q(σ) the configurations along the reference (`reference_configurations`: one Newton step
per sample from the start, the branch followed continuously) and q̄(σ) = q(0) + σ (q(1) −
q(0)) the joint-space line between its ends (within the box limits, being a line between
two points inside them), the wrist joints get

    q_j(σ) = q̄_j(σ) + β_j (q_j(σ) − q̄_j(σ)),   β_j ∈ [0, 1],

β_j the largest value that keeps joint j `LIMIT_MARGIN` inside its limits over the whole
segment (1 when it stays inside already). β_j is constant, so the wrist joints stay
functions of σ: O_w's new reference O_w(q1..4(σ), q5..7(σ)) is one bell in time with the
rest, it ends where eq. 9 ends, and its deviation is the least a constant blend allows —
the limit is anticipated over the whole segment instead of braked against mid-way.
"""

from __future__ import annotations

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.qp.kinematics import space_kinematics
from a2ml_tamp.language import Space, progress

WRIST = slice(4, 7)
"""The wrist joints q5..q7 (0-based columns)."""
LIMIT_MARGIN = 0.01
"""[rad] How far inside its limits the re-planned reference keeps a wrist joint (less where
the segment starts or ends closer)."""
MAX_STEP = 0.5
"""[rad] A Newton step larger than this on one sample means a singularity: no re-planning."""
END_TOLERANCE = 1e-6
"""Largest error of the configurations' last sample against the reference's end."""
ORIENTATION = {Space.CPSA: (slice(3, 12), slice(3, 6)), Space.HAT: (slice(10, 19), slice(4, 7))}
"""Where O_w lies in a flat state and in the velocity layout of eq. 7."""


def reference_configurations(
    arm: Arm, space: Space, states: np.ndarray, q_start: np.ndarray
) -> np.ndarray | None:
    """q (n, 7) [rad] realising the flat reference `states` (n, 13 or 19) sample by sample
    (limits ignored): from `q_start` one Newton step per sample, q_{k+1} = q_k + J(q_k)⁻¹
    (x_{k+1} − x(q_k)) in eq. 7's error layout. None near a singularity (a step above
    `MAX_STEP`) or when the end misses the reference by more than `END_TOLERANCE`."""
    kinematics = space_kinematics(arm, space)
    q = np.array(q_start, dtype=float)
    result = np.empty((states.shape[0], 7))
    result[0] = q
    for k in range(1, states.shape[0]):
        kinematics.update(q)
        try:
            step = np.linalg.solve(kinematics.jacobian, kinematics.error(states[k].tolist()))
        except np.linalg.LinAlgError:
            return None
        if not float(np.max(np.abs(step))) <= MAX_STEP:
            return None
        q = q + step
        result[k] = q
    kinematics.update(q)
    if not float(np.max(np.abs(kinematics.error(states[-1].tolist())))) <= END_TOLERANCE:
        return None
    return result


def blend_factors(
    q: np.ndarray, sigma: np.ndarray, lower: np.ndarray, upper: np.ndarray
) -> np.ndarray:
    """β (k,) of the module docstring for the columns of q (n, k) at eq. 9's progress `sigma`
    (n,), between `lower` and `upper` (k,): the largest β_j ∈ [0, 1] that keeps q̄_j + β_j
    (q_j − q̄_j) within the limits narrowed by `LIMIT_MARGIN` (no further than q̄_j's ends)."""
    line = q[0] + sigma[:, None] * (q[-1] - q[0])
    low = np.minimum(lower + LIMIT_MARGIN, line.min(axis=0))
    high = np.maximum(upper - LIMIT_MARGIN, line.max(axis=0))
    excursion = q - line
    with np.errstate(divide="ignore", invalid="ignore"):
        above = np.where(excursion > 0.0, (high - line) / excursion, np.inf)
        below = np.where(excursion < 0.0, (low - line) / excursion, np.inf)
    return np.clip(np.minimum(above.min(axis=0), below.min(axis=0)), 0.0, 1.0)


def within_wrist_limits(
    arm: Arm,
    space: Space,
    states: np.ndarray,
    velocities: np.ndarray,
    q_start: np.ndarray,
    times: np.ndarray,
    duration: float,
) -> tuple[np.ndarray, np.ndarray, dict[str, float]] | None:
    """The reference on the control grid (flat `states` (n, ·) and V_ref `velocities`
    (n, 7) at `times` (n,) [s], equally spaced, of a segment lasting `duration` [s]) with
    O_w re-planned so that the wrist joints stay
    within their limits (module docstring), and β per joint that was blended; None when
    the reference already stays inside (or cannot be followed: a singularity)."""
    q = reference_configurations(arm, space, states, q_start)
    if q is None:
        return None
    sigma = progress(times, duration)[0]
    beta = blend_factors(q[:, WRIST], sigma, arm.lower[WRIST], arm.upper[WRIST])
    if not np.any(beta < 1.0):
        return None
    line = q[0, WRIST] + sigma[:, None] * (q[-1, WRIST] - q[0, WRIST])
    q[:, WRIST] = line + beta * (q[:, WRIST] - line)
    rates = np.gradient(q, times, axis=0)
    rates[0] = rates[-1] = 0.0  # eq. 9 starts and ends at rest
    states, velocities = np.array(states), np.array(velocities)
    where, rows = ORIENTATION[space]
    kinematics = space_kinematics(arm, space)
    for k in range(q.shape[0]):
        kinematics.update(q[k])
        states[k, where] = kinematics.state[where]
        velocities[k, rows] = kinematics.jacobian[rows] @ rates[k]
    names = arm.joint_names[WRIST]
    blended = {name: float(b) for name, b in zip(names, beta, strict=True) if b < 1.0}
    return states, velocities, blended
