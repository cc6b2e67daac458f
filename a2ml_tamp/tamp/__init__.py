"""Task-and-motion planning: grounding, the geometric world state, the feedback loop."""

from a2ml_tamp.tamp.loop import Replan, StepRecord, TaskResult, solve_task
from a2ml_tamp.tamp.step_grounding import SceneResolver, ground_constraints
from a2ml_tamp.tamp.world import WorldState, hand_pose

__all__ = [
    "Replan",
    "SceneResolver",
    "StepRecord",
    "TaskResult",
    "WorldState",
    "ground_constraints",
    "hand_pose",
    "solve_task",
]
