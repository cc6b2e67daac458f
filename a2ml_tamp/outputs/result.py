"""The plan result JSON (docs/ARCHITECTURE.md, "Plan result JSON"): self-contained, so anyone
can check it without the inputs — the robot (with its URDF text), the scene (obstacles and objects,
with the objects' poses after every action and what the hand carried), the plan, the joint
trajectory, the replanning iterations, the verification and the timings.

Beyond the contract's core fields: the hand axes and locked joints of the robot (so the arm can be
rebuilt from the result alone, `a2ml_tamp.outputs.result_arm`), each segment's eq. 9
reference (`reference`) and the human-likeness report (`likeness`): per segment (the
segment's own trajectory as its solver produced it, from rest to rest, before the +Tr
blending), per action and for the whole task (the executed trajectory), with the
definitions of the measures at the top level (`a2ml_tamp.outputs.likeness`).

The JSON Schema every result validates against is `plan_result.schema.json` beside this file.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.language import Kind
from a2ml_tamp.motion.kinematic_series import KinematicSeries, kinematic_series
from a2ml_tamp.outputs.likeness import (
    DEFINITIONS,
    likeness_of_series,
    likeness_summary,
    segment_likeness,
)
from a2ml_tamp.outputs.reference import segment_reference_data
from a2ml_tamp.tamp import Replan, TaskResult

SCHEMA_PATH = Path(__file__).with_name("plan_result.schema.json")
FORMAT_VERSION = 2


def _finite(value: float | None) -> float | None:
    if value is None or not math.isfinite(float(value)):
        return None
    return float(value)


def _robot(result: TaskResult) -> dict[str, Any]:
    arm = result.arm
    return {
        "name": arm.name,
        "urdf": arm.urdf_text,
        "joint_names": list(arm.joint_names),
        "lower": arm.lower.tolist(),
        "upper": arm.upper.tolist(),
        "velocity_limit": arm.velocity_limit.tolist(),
        "acceleration_limit": arm.acceleration_limit.tolist(),
        "jerk_limit": None if arm.jerk_limit is None else arm.jerk_limit.tolist(),
        "base_frame": arm.descriptor.base_frame,
        "hand_frame": arm.descriptor.hand_frame,
        "shoulder_centre": arm.shoulder_centre.tolist(),
        "l_u": arm.l_u,
        "l_f": arm.l_f,
        "finger_axis": np.asarray(arm.descriptor.finger_axis, dtype=float).tolist(),
        "palm_axis": np.asarray(arm.descriptor.palm_axis, dtype=float).tolist(),
        "hand_length": arm.hand_length,
        "hand_depth": arm.hand_depth,
        "locked_joints": dict(arm.descriptor.locked_joints),
        "collision_exclude": [list(pair) for pair in arm.collision_exclude],
        "collision_mesh": arm.descriptor.collision.mesh,
        "urdf_path": str(arm.descriptor.urdf_path),  # where its meshes resolve from
        "package_dirs": [str(d) for d in arm.descriptor.package_dirs],
        "static_links": (
            None
            if arm.descriptor.collision.static_links is None
            else list(arm.descriptor.collision.static_links)
        ),
    }


def _scene(result: TaskResult) -> dict[str, Any]:
    scene = result.scene
    data = scene.to_data()
    data.pop("initial_q", None)
    data.pop("robot", None)
    data["frame"] = "base"
    data["q_start"] = result.q_start.tolist()
    data["object_poses"] = [
        {
            "after_action": step.index,
            "t": step.t_end,
            "poses": {name: pose.to_data() for name, pose in step.objects_after.items()},
            "held": list(step.held_after),
        }
        for step in result.steps
    ]
    return data


def _window(series: KinematicSeries, t_start: float, t_end: float) -> KinematicSeries | None:
    """The samples of `series` with t_start <= t <= t_end (None if fewer than one)."""
    mask = (series.t >= t_start - 1e-9) & (series.t <= t_end + 1e-9)
    if not np.any(mask):
        return None
    return KinematicSeries(
        **{name: getattr(series, name)[mask] for name in KinematicSeries.__dataclass_fields__}
    )


def _segment(arm: Arm, step: Any, record: Any) -> dict[str, Any]:
    own = record.result.trajectory  # the solver's trajectory, from rest to rest
    return {
        "a2ml": record.text,
        "backend": record.backend,
        "attempts": [
            {"backend": b, "status": s, "reason": reason} for b, s, reason in record.attempts
        ],
        "message": record.result.message,
        "t_start": step.t_start + record.t_start,
        "t_end": step.t_start + record.t_end,
        "status": record.result.status.value,
        "residuals": dict(record.result.residuals),
        "reference": segment_reference_data(arm, record.segment, own.q[0]),
        "likeness": segment_likeness(
            arm,
            own,
            sorted({b.variable.symbol for b in record.segment.basics if b.kind is Kind.GOAL}),
        ),
        "stretched_by": record.result.stats.get("stretched_by"),
        "smoothing": _smoothing(record.result.stats.get("smoothing")),
        "a2ml_path": _smoothing(record.result.stats.get("a2ml_path")),
    }


def _smoothing(stats: Any) -> dict[str, Any] | None:
    """What the sampling backend's smoothing did (`motion.path_timing`), or what a QP
    motion's rebuild as the A²ML path through its own path did (`execution.qp_as_corridor`),
    or None."""
    if not isinstance(stats, dict):
        return None
    return {key: _finite(v) if isinstance(v, float) else v for key, v in stats.items()}


def _action(arm: Arm, step: Any, series: KinematicSeries) -> dict[str, Any]:
    entry: dict[str, Any] = {
        "action": str(step.action),
        "index": step.index,
        "t_start": step.t_start,
        "t_end": step.t_end,
        "carried": [
            {"object": name, "placement_in_hand": pose.to_data()}
            for name, pose in step.carried.items()
        ],
    }
    if step.result is None:
        entry.update(
            type=None,
            gc="void",
            pc="void",
            a2ml="",
            segments=[],
            symbolic_only=True,
            likeness=None,
        )
        return entry
    result = step.result
    window = _window(series, step.t_start, step.t_end)
    decomposition = result.decomposition
    entry.update(
        type=decomposition.type.value,
        gc=step.gc_text,
        pc=step.pc_text,
        a2ml=result.a2ml,
        notes=list(decomposition.notes),
        optimisations=[
            {
                "name": o.name,
                "feasible": o.feasible,
                "error": _finite(o.error),
                "residuals": dict(o.residuals),
                "size": o.size,
            }
            for o in decomposition.optimisations
        ],
        segments=[_segment(arm, step, record) for record in result.segments],
        validation=result.validation.to_data() if result.validation is not None else None,
        likeness=likeness_of_series(arm, window).to_data() if window is not None else None,
    )
    return entry


def _as_task_result(result: object) -> TaskResult:
    """A TaskResult, or one action's result (`a2ml_tamp.plan_action`) as a task's."""
    as_task = getattr(result, "as_task_result", None)
    if as_task is not None:
        task: TaskResult = as_task()
        return task
    if not isinstance(result, TaskResult):
        from a2ml_tamp.errors import A2mlError

        raise A2mlError(
            f"result_to_json takes a task's result or a2ml_tamp.plan_action's, got "
            f"{type(result).__name__} (wrap an ActionResult with "
            "a2ml_tamp.outputs.action_result.PlannedAction)"
        )
    return result


def _replan(replan: Replan) -> dict[str, Any]:
    """One iteration of the feedback loop, as the schema's `replans` item."""
    return {
        "iteration": replan.iteration,
        "failed_action": replan.failed_action,
        "reason": replan.reason,
        "fact_added": list(replan.facts_added),
        "replanned_from": replan.replanned_from,
    }


def result_to_json(result: TaskResult) -> dict[str, Any]:
    """The plan result as JSON-ready data (plan_result.schema.json); `result` may also be one
    action's result from `a2ml_tamp.plan_action`."""
    result = _as_task_result(result)
    trajectory = result.trajectory
    verification = dict(result.verification)
    verification["min_clearance"] = _finite(verification.get("min_clearance"))  # type: ignore[arg-type]
    series = kinematic_series(result.arm, trajectory)
    plan = [_action(result.arm, step, series) for step in result.steps]
    segments = [segment["likeness"] for action in plan for segment in action["segments"]]
    return {
        "format_version": FORMAT_VERSION,
        "status": result.status,
        "message": result.message,
        "domain": result.domain,
        "problem": result.problem,
        "planner": result.planner,
        "backend": result.backend,
        "symbolic_only": result.symbolic_only,
        "robot": _robot(result),
        "warnings": list(result.arm.warnings),
        "scene": _scene(result),
        "plan": plan,
        "trajectory": {
            "joint_names": list(result.arm.joint_names),
            "t": trajectory.t.tolist(),
            "q": trajectory.q.tolist(),
            "qd": trajectory.qd.tolist(),
        },
        "replans": [_replan(r) for r in result.replans],
        "symbolic_plans": [list(p) for p in result.plans],
        "verification": verification,
        "timings": {
            "symbolic_s": result.timings.get("symbolic_s", 0.0),
            "geometric_s": result.timings.get("geometric_s", 0.0),
            "total_s": result.timings.get("total_s", 0.0),
        },
        "likeness": {
            "definitions": dict(DEFINITIONS),
            "task": likeness_of_series(result.arm, series).to_data(),
            "summary": likeness_summary(segments),
        },
    }


def dumps(data: dict[str, Any]) -> str:
    """JSON text of a result (NaN and infinities are not JSON: they were made None)."""
    return json.dumps(data, indent=1, allow_nan=False, default=_default)


def _default(value: object) -> object:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.floating | np.integer):
        return value.item()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def load_result(path: Path) -> dict[str, Any]:
    """A plan result JSON file, checked against the schema; errors are located InputErrors."""
    from a2ml_tamp.errors import InputError, Location

    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError("file not found", Location(str(path))) from None
    except json.JSONDecodeError as exc:
        where = Location(str(path), exc.lineno, exc.colno)
        raise InputError(f"not JSON: {exc.msg}", where) from None
    validate(data, str(path))
    return data


_BULK = {"t": 0, "q": 7, "qd": 7}
"""The trajectory's sample arrays: field → row length (0: a number per item). They are all
but a few kB of a result: jsonschema checks their first item, `_bulk_error` the rest."""


def validate(data: Any, source: str = "<result>") -> None:
    """Raise InputError naming the field if `data` is not a valid plan result.

    The schema checks everything but the trajectory's sample arrays past their first item
    (t, q, qd: the schema's "number" and "seven_numbers"), which `_bulk_error` checks with
    the same rules in a plain loop, several times faster on a result of thousands of samples."""
    import jsonschema

    from a2ml_tamp.errors import InputError, Location

    light, bulk = data, None
    trajectory = data.get("trajectory") if isinstance(data, dict) else None
    if isinstance(trajectory, dict):
        arrays = {k: trajectory[k] for k in _BULK if isinstance(trajectory.get(k), list)}
        light = {**data, "trajectory": {**trajectory, **{k: v[:1] for k, v in arrays.items()}}}
        bulk = _bulk_error(arrays)
    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(light), key=lambda e: list(e.path))
    if errors:
        error = errors[0]
        where = ".".join(str(p) for p in error.absolute_path) or None
        raise InputError(f"not a plan result: {error.message}", Location(source, field=where))
    if bulk is not None:
        where, message = bulk
        raise InputError(f"not a plan result: {message}", Location(source, field=where))


def _is_number(value: Any) -> bool:
    """JSON Schema's "number": an int or a float, not a bool."""
    return type(value) is float or type(value) is int


def _bulk_error(arrays: dict[str, list[Any]]) -> tuple[str, str] | None:
    """(field, message) of the first item past the first of t, q or qd that breaks the
    schema's rule for its array, or None."""
    for name, items in arrays.items():
        width = _BULK[name]
        for index in range(1, len(items)):
            item = items[index]
            where = f"trajectory.{name}.{index}"
            if width == 0:
                if not _is_number(item):
                    return where, f"{item!r} is not of type 'number'"
            elif not isinstance(item, list) or len(item) != width:
                return where, f"{item!r} is not an array of {width} numbers"
            elif not all(map(_is_number, item)):
                return where, f"{item!r} holds a value that is not of type 'number'"
    return None


def schema() -> dict[str, Any]:
    return json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
