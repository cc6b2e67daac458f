"""One action's result as a plan result: a task of one step, in the same JSON schema, so the
viewer, plots, exports and the validator's report work on a single action too."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.execution.results import ActionResult
from a2ml_tamp.pddl.atoms import GroundAction
from a2ml_tamp.scene import CollisionWorld
from a2ml_tamp.status import task_status
from a2ml_tamp.tamp.loop import StepRecord, TaskResult

ACTION_NAME = "a2ml-action"
"""The name of the single step of an action's plan result."""


@dataclass(frozen=True, eq=False)
class PlannedAction:
    """An ActionResult with what a plan result also needs: the arm, the world, the start."""

    result: ActionResult
    arm: Arm
    world: CollisionWorld
    q_start: np.ndarray
    action_text: str = ""

    def __getattr__(self, name: str) -> Any:  # the ActionResult's fields and properties
        return getattr(self.result, name)

    def as_task_result(self) -> TaskResult:
        """The task of one step that this action is."""
        result = self.result
        duration = float(result.trajectory.duration)
        report = result.validation
        if report is None:
            verification: dict[str, object] = {
                "max_limit_violation": 0.0,
                "min_clearance": None,
                "ok": result.ok,
            }
        else:
            verification = {
                "max_limit_violation": report.max_limit_violation,
                "max_velocity_ratio": report.max_velocity_ratio,
                "min_clearance": report.min_clearance
                if np.isfinite(report.min_clearance)
                else None,
                "ok": report.ok,
                "checks": report.checks,
            }
        step = StepRecord(
            index=0,
            action=GroundAction(ACTION_NAME),
            annotation=None,
            result=result,
            t_start=0.0,
            t_end=duration,
            carried={},
            objects_after={b.name: b.pose for b in self.world.scene.objects},
            held_after=tuple(self.world.held),
            gc_text=self.action_text or result.a2ml,
            pc_text="void",
        )
        total = float(result.timings.get("total_s", 0.0))
        return TaskResult(
            status=task_status(result.status),
            arm=self.arm,
            scene=self.world.scene,
            q_start=np.asarray(self.q_start, dtype=float),
            steps=(step,),
            trajectory=result.trajectory,
            replans=(),
            verification=verification,
            timings={"symbolic_s": 0.0, "geometric_s": total, "total_s": total},
            message=result.message,
            plans=((ACTION_NAME,),),
        )

    def to_json(self) -> dict[str, Any]:
        """The plan result JSON (the schema of `a2ml_tamp.outputs.result`)."""
        from a2ml_tamp.outputs.result import result_to_json

        return result_to_json(self.as_task_result())
