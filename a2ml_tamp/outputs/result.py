"""The plan result JSON of DESIGN.md ("Plan result JSON"): self-contained, so anyone can check
it without the inputs — the robot (with its URDF text), the scene (obstacles and objects,
with the objects' poses after every action and what the hand carried), the plan, the joint
trajectory, the replanning iterations, the verification and the timings.

The JSON Schema every result validates against is `plan_result.schema.json` beside this file.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from a2ml_tamp.tamp import TaskResult

SCHEMA_PATH = Path(__file__).with_name("plan_result.schema.json")
FORMAT_VERSION = 1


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
        "base_frame": arm.descriptor.base_frame,
        "hand_frame": arm.descriptor.hand_frame,
        "shoulder_centre": arm.shoulder_centre.tolist(),
        "l_u": arm.l_u,
        "l_f": arm.l_f,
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


def _action(step: Any) -> dict[str, Any]:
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
        entry.update(type=None, gc="void", pc="void", a2ml="", segments=[], symbolic_only=True)
        return entry
    result = step.result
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
        segments=[
            {
                "a2ml": record.text,
                "backend": record.backend,
                "attempts": [{"backend": b, "status": s} for b, s in record.attempts],
                "t_start": step.t_start + record.t_start,
                "t_end": step.t_start + record.t_end,
                "status": record.result.status.value,
                "residuals": dict(record.result.residuals),
            }
            for record in result.segments
        ],
        validation=result.validation.to_data() if result.validation is not None else None,
    )
    return entry


def result_to_json(result: TaskResult) -> dict[str, Any]:
    """The plan result as JSON-ready data (DESIGN.md's contract, plus a few extra fields)."""
    trajectory = result.trajectory
    verification = dict(result.verification)
    verification["min_clearance"] = _finite(verification.get("min_clearance"))  # type: ignore[arg-type]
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
        "scene": _scene(result),
        "plan": [_action(step) for step in result.steps],
        "trajectory": {
            "joint_names": list(result.arm.joint_names),
            "t": trajectory.t.tolist(),
            "q": trajectory.q.tolist(),
            "qd": trajectory.qd.tolist(),
        },
        "replans": [
            {
                "iteration": r.iteration,
                "failed_action": r.failed_action,
                "reason": r.reason,
                "fact_added": list(r.facts_added),
                "replanned_from": r.replanned_from,
            }
            for r in result.replans
        ],
        "symbolic_plans": [list(p) for p in result.plans],
        "verification": verification,
        "timings": {
            "symbolic_s": result.timings.get("symbolic_s", 0.0),
            "geometric_s": result.timings.get("geometric_s", 0.0),
            "total_s": result.timings.get("total_s", 0.0),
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


def validate(data: Any, source: str = "<result>") -> None:
    """Raise InputError naming the field if `data` is not a valid plan result."""
    import jsonschema

    from a2ml_tamp.errors import InputError, Location

    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(data), key=lambda e: list(e.path))
    if errors:
        error = errors[0]
        where = ".".join(str(p) for p in error.absolute_path) or None
        raise InputError(f"not a plan result: {error.message}", Location(source, field=where))


def schema() -> dict[str, Any]:
    return json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
