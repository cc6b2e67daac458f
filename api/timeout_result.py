"""The plan result of a job stopped before its worker answered (its budget ran out, or it
was cancelled).

The worker was stopped (or never reached), so the server writes the answer itself through
the facade (`unplanned_result`): the plan result JSON with the job's status, the robot and
the scene resolved exactly as `solve` resolves them, no plan, and the arm at rest at its
start. A failure here means the inputs were bad (`solve` would have refused them within
milliseconds): it is raised as the facade's InputError.
"""

from __future__ import annotations

from typing import Any

from a2ml_tamp.api.inputs import PlanJob
from a2ml_tamp.facade import unplanned_result
from a2ml_tamp.outputs.result import result_to_json
from a2ml_tamp.pddl import shipped_problem_file
from a2ml_tamp.status import TaskStatus


def stopped_result(
    job: PlanJob, message: str, elapsed_s: float, status: TaskStatus = TaskStatus.TIMEOUT
) -> dict[str, Any]:
    """The plan result JSON of `job` with `status`, stopped after `elapsed_s` seconds."""
    problem_path = (
        shipped_problem_file(*job.shipped_problem) if job.shipped_problem is not None else None
    )
    result = unplanned_result(
        status=status,
        message=message,
        elapsed_s=elapsed_s,
        scene=job.scene,
        robot=job.robot,
        problem_path=problem_path,
        planner=job.planner,
        backend=job.backend,
        domain=job.domain_label,
        problem=job.problem_label,
    )
    return result_to_json(result)


def timeout_result(job: PlanJob, message: str, elapsed_s: float) -> dict[str, Any]:
    """The plan result JSON (status "timeout") of `job`, stopped after `elapsed_s` seconds."""
    return stopped_result(job, message, elapsed_s, TaskStatus.TIMEOUT)
