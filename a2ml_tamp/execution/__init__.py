"""Execution: one action from its constraints to a validated joint trajectory."""

from a2ml_tamp.execution.action_planner import (
    ActionResult,
    SegmentRecord,
    parse_constraints,
    plan_action,
)

__all__ = ["ActionResult", "SegmentRecord", "parse_constraints", "plan_action"]
