"""How a task, an action and a failure end: the words every layer, the result JSON, the CLI's
exit codes and the HTTP service share, defined once.

They are StrEnums: a member equals its word (`TaskStatus.SOLVED == "solved"`) and prints as
it, so the result JSON and the printed reports hold the plain words. The segment solvers' own
`SegmentStatus` (`backends.base`) and the symbolic planner's `PlanStatus` (`pddl.planner`)
are the inner layers' words; the action and the task translate them into these.
"""

from __future__ import annotations

from enum import StrEnum


class TaskStatus(StrEnum):
    """How a task ended (`TaskResult.status`, the result JSON's `status`)."""

    SOLVED = "solved"  # one validated trajectory for the whole plan
    UNSOLVABLE = "unsolvable"  # the symbolic planner finds no plan (before any failure)
    GEOMETRIC_FAILURE = "geometric_failure"  # no plan left once the failures were fed back
    TIMEOUT = "timeout"  # the budget ran out


class ActionStatus(StrEnum):
    """How one action's refinement ended (`ActionResult.status`)."""

    SOLVED = "solved"
    GEOMETRIC_FAILURE = "geometric_failure"
    TIMEOUT = "timeout"


def task_status(action: ActionStatus) -> TaskStatus:
    """The status of a task of one action (`plan_action` read as a task): the same word."""
    return TaskStatus(ActionStatus(action).value)


class FailureCause(StrEnum):
    """Why an action failed (`ActionResult.cause`)."""

    UNREACHABLE = "unreachable"  # no IK for a goal, out of reach
    LIMITS = "limits"  # only outside the joint limits
    COLLISION = "collision"  # every candidate configuration collides
    BLOCKED = "blocked"  # the motion stalled against a body
    NOT_FOUND = "not_found"  # a search ended without a path
    STALLED = "stalled"  # stopped short without a blocker
    UNSAFE = "unsafe"  # a trajectory broke the limits or collided (validation)
    THRASHING = "thrashing"  # every path found travels absurdly far for where it goes
    TIMEOUT = "timeout"  # the budget ran out inside the action


class FeedbackCause(StrEnum):
    """The causes a domain's `@on-failure` rule names (`pddl.annotations`), which the TAMP
    loop derives from a `FailureCause` to choose the facts it feeds back."""

    COLLISION = "collision"  # scene bodies blocked the motion (the rule's variable: the body)
    UNREACHABLE = "unreachable"  # no IK, search exhausted, stalled without a blocker
    LIMITS = "limits"  # only the joint limits stood in the way
    ANY = "any"  # a rule for every cause, added to the specific one
