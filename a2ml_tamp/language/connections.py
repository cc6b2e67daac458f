"""How movement primitives, segments and actions connect (Rule 6, sec. 4.3, App. A).

- Parallel (+Pa): the parts of a segment start together and last the same T. The structure
  enforces it: a Primitive and a Segment refuse parts of different durations.
- Transitional (+Tr): segment 2 starts at t_s² before segment 1 ends at t_e¹; over the window
  the joint trajectories are blended by eq. A.1 (`blend`).
- Sequential (+Se): the next action starts when the previous one has ended:
  `JointTrajectory.then` (a2ml_tamp.trajectory).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from a2ml_tamp.errors import A2mlError
from a2ml_tamp.trajectory import JointTrajectory


def transition_weight(t: ArrayLike, t_s2: float, t_e1: float) -> tuple[np.ndarray, np.ndarray]:
    """β(t) = 0.5 cos(π (t − t_s²)/(t_e¹ − t_s²)) + 0.5 of eq. A.1 and β'(t) [1/s]; β is 1
    before the window, 0 after it, and β' is 0 at both of its ends."""
    if not t_e1 > t_s2:
        raise A2mlError(f"a transition window needs t_s2 < t_e1, got [{t_s2}, {t_e1}]")
    width = t_e1 - t_s2
    phase = math.pi * (np.clip(np.asarray(t, dtype=float), t_s2, t_e1) - t_s2) / width
    return 0.5 * np.cos(phase) + 0.5, -0.5 * math.pi / width * np.sin(phase)


def blend(
    first: JointTrajectory, second: JointTrajectory, t_s2: float, t_e1: float
) -> JointTrajectory:
    """The transitional connection of eq. A.1: `first` until t_s², then
    q = β q¹ + (1 − β) q² and q' = β q¹' + (1 − β) q²' + β' (q¹ − q²) up to t_e¹, then `second`.

    Both trajectories are on the same clock: `first` must reach t_e¹ and `second` start by t_s².
    Over the window both are sampled at the union of their sample times (Hermite resampling
    where the grids differ). With t_e¹ = t_s² the connection is sequential (`then`).
    """
    if first.dof != second.dof:
        raise A2mlError(f"cannot blend trajectories of {first.dof} and {second.dof} joints")
    if t_e1 == t_s2:
        return first.window(first.t_start, t_e1).then(second.window(t_s2, second.t_end))
    tolerance = 1e-9
    if first.t_start > t_s2 + tolerance or first.t_end < t_e1 - tolerance:
        raise A2mlError(
            f"the first trajectory [{first.t_start}, {first.t_end}] must cover the window "
            f"[{t_s2}, {t_e1}]"
        )
    if second.t_start > t_s2 + tolerance or second.t_end < t_e1 - tolerance:
        raise A2mlError(
            f"the second trajectory [{second.t_start}, {second.t_end}] must cover the window "
            f"[{t_s2}, {t_e1}]"
        )
    inside = np.concatenate([first.t, second.t])
    inside = inside[(inside > t_s2) & (inside < t_e1)]
    times = np.unique(np.concatenate([[t_s2], inside, [t_e1]]))
    one = first.resampled(np.clip(times, first.t_start, first.t_end))
    two = second.resampled(np.clip(times, second.t_start, second.t_end))
    beta, beta_rate = transition_weight(times, t_s2, t_e1)
    b = beta[:, None]
    q = b * one.q + (1.0 - b) * two.q
    qd = b * one.qd + (1.0 - b) * two.qd + beta_rate[:, None] * (one.q - two.q)
    before = first.t < t_s2
    after = second.t > t_e1
    return JointTrajectory(
        np.concatenate([first.t[before], times, second.t[after]]),
        np.concatenate([first.q[before], q, second.q[after]]),
        np.concatenate([first.qd[before], qd, second.qd[after]]),
    )
