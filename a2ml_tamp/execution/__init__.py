"""Execution: one action from its constraints to a validated joint trajectory."""

from a2ml_tamp.execution.action_planner import plan_action
from a2ml_tamp.execution.reading import parse_constraints
from a2ml_tamp.execution.results import ActionResult, SegmentRecord

__all__ = ["ActionResult", "SegmentRecord", "parse_constraints", "plan_action"]
