"""The A²ML description of a recording: its segments connected into actions and a task.

Segments with a transitional connection (the arm did not stop between them) form an action
(eq. 4 line 17, +Tr with the overlap of their eq. 9 bells); where the arm comes to rest
the next action starts (+Se, line 18). The text names each segment (`MS1 = …`) under a
comment with its time span and each primitive's fit error, then each action
(`A1 = MS1 +Tr(0.21) MS2`), then the task (`A1 +Se A2`): `a2ml-tamp parse` reads it back
(`#` starts a comment in the notation) and its value is the described Task.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from a2ml_tamp.arm import Arm, CpsaState, HatState
from a2ml_tamp.errors import InputError, Location
from a2ml_tamp.language import Action, Task, parse, to_text
from a2ml_tamp.transfer.recognition import DIGITS, SegmentFit, recognise_segment
from a2ml_tamp.transfer.recording import Recording
from a2ml_tamp.transfer.segmentation import segment_series
from a2ml_tamp.transfer.series import StateSeries, state_series


@dataclass(frozen=True, eq=False)
class Description:
    """A recording described in A²ML: the arm it was made on, its series, the recognised
    segments grouped into actions, the task, and the states it starts from."""

    arm: Arm
    recording: Recording
    series: StateSeries
    actions: tuple[tuple[SegmentFit, ...], ...]
    task: Task
    q_start: np.ndarray

    @property
    def segments(self) -> tuple[SegmentFit, ...]:
        return tuple(fit for action in self.actions for fit in action)

    @property
    def start_states(self) -> tuple[CpsaState, HatState]:
        return self.arm.states(self.q_start)

    def text(self) -> str:
        """The description in A²ML notation, with the fit errors as comments."""
        lines = [
            f"# {self.recording.source} on {self.arm.name}: {len(self.segments)} segments in "
            f"{len(self.actions)} actions, {self.series.t[-1] - self.series.t[0]:.2f} s",
            "# fit error per primitive: the largest distance of the record from the primitive's",
            "# path (goal: from the shortest path to G); tolerances in brackets",
        ]
        number = 0
        action_lines = []
        for a, (action, structure) in enumerate(zip(self.actions, self.task.actions, strict=True)):
            names = []
            for fit in action:
                number += 1
                names.append(f"MS{number}")
                errors = "; ".join(
                    f"{f.describe()} [{_amount(f.tolerance, f.unit)}]" for f in fit.fits
                )
                lines.append(
                    f"# MS{number}: t = {fit.t_start:.2f}–{fit.t_end:.2f} s, {fit.space.value}; "
                    f"{errors}"
                )
                lines.append(f"MS{number} = {to_text(fit.segment)}")
            parts = [names[0]]
            for i, name in enumerate(names[1:]):
                parts.append(f"+Tr({round(structure.overlaps[i] or 0.0, DIGITS)}) {name}")
            action_lines.append(f"A{a + 1} = " + " ".join(parts))
        lines.extend(action_lines)
        lines.append(" +Se ".join(f"A{a + 1}" for a in range(len(self.actions))))
        return "\n".join(lines) + "\n"


def _amount(value: float, unit: str) -> str:
    return f"{value * 1000:.1f} mm" if unit == "m" else f"{np.degrees(value):.2f} deg"


LIMIT_SLACK = 0.05  # [rad] a recording may pass a joint limit by this much (noise, grazing)


def _check_limits(arm: Arm, recording: Recording) -> None:
    """InputError naming the first sample and joint beyond the arm's limits by more than
    LIMIT_SLACK: the recording is then not one of this arm (a wrong --robot, say)."""
    below = recording.q < arm.lower - LIMIT_SLACK
    above = recording.q > arm.upper + LIMIT_SLACK
    outside = below | above
    if not outside.any():
        return
    sample, joint = (int(v) for v in np.argwhere(outside)[0])
    raise InputError(
        f"sample {sample} (t = {recording.t[sample]:.3f} s) puts {arm.joint_names[joint]} at "
        f"{recording.q[sample, joint]:.4f} rad, outside [{arm.lower[joint]:.4f}, "
        f"{arm.upper[joint]:.4f}]: is this a recording of {arm.name}?",
        Location(recording.source, field=f"q[{sample}][{joint}]"),
    )


def describe(arm: Arm, recording: Recording) -> Description:
    """Segment `recording` of `arm` and recognise each segment (`segmentation`,
    `recognition`). Raises InputError when the recording shows no motion or leaves the
    arm's joint limits (by more than LIMIT_SLACK)."""
    recording = recording.in_joint_order(tuple(arm.joint_names))
    _check_limits(arm, recording)
    series = state_series(arm, recording)
    windows = segment_series(series)
    if not windows:
        raise InputError("the recording shows no motion to describe", Location(recording.source))
    fits = [recognise_segment(series, w) for w in windows]
    actions: list[list[SegmentFit]] = [[]]
    for fit in fits:
        actions[-1].append(fit)
        if fit.window.after == "rest":
            actions.append([])
    groups = tuple(tuple(a) for a in actions if a)
    task = Task(
        tuple(
            Action(
                tuple(f.segment for f in group),
                tuple(round(f.window.overlap, DIGITS) for f in group[:-1]),
            )
            for group in groups
        )
    )
    return Description(arm, recording, series, groups, task, series.q[windows[0].start].copy())


def parse_description(text: str) -> Task:
    """The Task of a description's text (an Action or Task value, as a Task)."""
    value = parse(text, source="<description>")
    if isinstance(value, Task):
        return value
    if isinstance(value, Action):
        return Task((value,))
    from a2ml_tamp.language import Segment

    if isinstance(value, Segment):
        return Task((Action((value,)),))
    raise InputError(f"a description is a task, got a {type(value).__name__}")
