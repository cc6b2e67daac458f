"""A realised joint path with the hand's orientation O_w put back on eq. 9's reference, in
step with the wrist.

Where a collision damper deflects the wrist mid-segment, the QP's acceleration bound
clips the catch-up and O_w wobbles away from its reference and back — an out-and-back
motion that no re-timing can give one bell. The wrist joints q5..q7 move O_w alone (in
both spaces q1..q4 fix P_w and θ_sw, or O_s and θ_e), so along the realised path each
sample's wrist joints can be solved again for O_w's reference at that sample's progress,
leaving every other variable where the QP put it:

    u_k = the wrist's arc-length fraction at sample k,   σ(τ_k) = u_k  (eq. 9's profile),
    q5..7 ← Newton on ‖e_Ow(q, O_w,ref(τ_k T))‖ (the 3×3 wrist block of J, eq. 8).

Timed afterwards with eq. 9's bell along the wrist's arc length, O_w then follows its
reference at the wrist's pace: one bell with it.
"""

from __future__ import annotations

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.language import Segment, SegmentReference, Space, SpaceState, progress

NEWTON_STEPS = 4
"""Newton iterations per sample at most (the QP's O_w is within millirad of its reference)."""
SOLVED = 1e-7
"""[rad] Largest orientation error left at a sample for the projection to count."""
GRID = 2001
"""Points on which eq. 9's σ(τ) is inverted."""
WRIST = slice(4, 7)
"""The wrist joints q5..q7 (0-based columns)."""
HAND = {
    Space.CPSA: ("cpsa", slice(3, 12), slice(3, 6)),
    Space.HAT: ("hat", slice(10, 19), slice(4, 7)),
}
"""Per space: the arm evaluator's name, where O_w lies in its flat state and its rows in J
(`a2ml_tamp.arm.evaluator`'s layout)."""


def wrist_progress(arm: Arm, q: np.ndarray) -> np.ndarray | None:
    """u (n,): the wrist centre's arc-length fraction at each sample of q (n, 7); None when
    the wrist does not move."""
    wrist = np.array([arm.pose(qi).P_w for qi in q])
    length = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(wrist, axis=0), axis=1))])
    if not length[-1] > 0.0:
        return None
    return length / length[-1]


def hand_in_step(arm: Arm, segment: Segment, q: np.ndarray) -> np.ndarray | None:
    """The samples q (n, 7) of a realised path of `segment` from q[0], their wrist joints
    solved for O_w's eq. 9 reference at the wrist's progress (module docstring); None when
    the wrist does not move, a sample's O_w cannot be met, or a wrist joint would leave
    its limits."""
    duration = float(segment.duration)  # type: ignore[arg-type]
    u = wrist_progress(arm, q)
    if u is None:
        return None
    tau = np.linspace(0.0, 1.0, GRID)
    times = duration * np.interp(u, progress(tau, 1.0)[0], tau)
    reference = SegmentReference(segment, SpaceState.from_states(*arm.states(q[0])))
    hands = np.asarray(reference.state(times).O_w, dtype=float).reshape(-1, 9).tolist()
    name, where, rows = HAND[segment.space]
    kinematics = arm.evaluator(name)
    result = np.array(q, dtype=float)
    for k in range(result.shape[0]):
        for step in range(NEWTON_STEPS + 1):
            kinematics.update(result[k])
            target = list(kinematics.state)
            target[where] = hands[k]  # the rest as it is: only O_w's error is non-zero
            error = np.asarray(kinematics.error(target))[rows]
            if step == NEWTON_STEPS or float(np.max(np.abs(error))) <= SOLVED:
                break
            try:
                result[k, WRIST] += np.linalg.solve(kinematics.jacobian[rows, WRIST], error)
            except np.linalg.LinAlgError:
                return None
        if not float(np.max(np.abs(error))) <= SOLVED:
            return None
    if not (np.all(result >= arm.lower) and np.all(result <= arm.upper)):
        return None
    return result
