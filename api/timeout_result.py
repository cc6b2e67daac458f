"""The plan result of a job whose budget ran out before its worker answered.

The worker was stopped (or never reached), so the server writes the answer itself: the plan
result JSON with status `timeout`, the robot and the scene resolved through the facade's own
helpers exactly as `solve` resolves them, no plan, and the arm at rest at its start. A
failure here means the inputs were bad (`solve` would have refused them within
milliseconds): it is raised as the facade's InputError.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from a2ml_tamp.api.inputs import PlanJob
from a2ml_tamp.facade import resolve_robot, resolve_scene
from a2ml_tamp.outputs.result import result_to_json
from a2ml_tamp.pddl import shipped_problem_file
from a2ml_tamp.tamp import TaskResult
from a2ml_tamp.trajectory import JointTrajectory


def timeout_result(job: PlanJob, message: str, elapsed_s: float) -> dict[str, Any]:
    """The plan result JSON (status "timeout") of `job`, stopped after `elapsed_s` seconds."""
    problem_path = (
        shipped_problem_file(*job.shipped_problem) if job.shipped_problem is not None else None
    )
    scene = resolve_scene(job.scene, problem_path)
    arm = resolve_robot(job.robot, scene)
    based = scene.in_base_frame(arm.shoulder_centre, arm.name)
    q_start = np.asarray(based.start_configuration(arm.name) or arm.home, dtype=float)
    result = TaskResult(
        status="timeout",
        arm=arm,
        scene=based,
        q_start=q_start,
        steps=(),
        trajectory=JointTrajectory.stationary(q_start),
        replans=(),
        verification={"max_limit_violation": 0.0, "min_clearance": None, "ok": True},
        timings={"symbolic_s": 0.0, "geometric_s": 0.0, "total_s": elapsed_s},
        message=message,
        planner=job.planner,
        backend=job.backend,
        domain=job.domain_label,
        problem=job.problem_label,
        symbolic_only=False,
    )
    return result_to_json(result)
