"""The Python facade of the product's main jobs: one task, one action.

    from a2ml_tamp import solve, plan_action
    from a2ml_tamp.outputs.result import result_to_json
    result = solve("push_box", "push_box/paper_task", robot="coman_right_arm", timeout_s=60)
    result.status, result.steps, result.trajectory
    result_to_json(result)                # the plan result JSON (docs/ARCHITECTURE.md)
    plan_action(arm, scene, q0, "GC(A) = {…}").to_json()   # one action, the same schema

`solve` takes a domain and a problem as a shipped name, a file path or PDDL text; the
scene as a path, data, a Scene, or nothing (then `<problem>.scene.yaml` beside the problem
file); the robot as a shipped name, a descriptor path, an Arm, or nothing (the scene's
robot, else COMAN).
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm, load_arm
from a2ml_tamp.budget import DEFAULT_TIMEOUT_S, checked_timeout_s, renamed_timeout
from a2ml_tamp.errors import InputError, Location, UnknownNameError
from a2ml_tamp.scene import CollisionWorld, Scene, load_scene, scene_from_data

DEFAULT_ROBOT = "coman_right_arm"


def _domain(domain: str | Path) -> tuple[Any, Path | None]:
    from a2ml_tamp.pddl import load_domain, shipped_domain_file, shipped_domains

    text = str(domain)
    if isinstance(domain, str) and "(" not in text and text in shipped_domains():
        path = shipped_domain_file(text)
        return load_domain(path), path
    if "(" in text and not isinstance(domain, Path):
        return load_domain(text, source="<domain>"), None
    path = Path(text)
    if not path.is_file():
        if "/" not in text and not path.suffix:  # meant as a shipped domain's name
            raise UnknownNameError("domain", text, shipped_domains())
        raise InputError("file not found", Location(text))
    return load_domain(path), path


def _problem(domain_obj: Any, problem: str | Path, domain_name: str) -> tuple[Any, Path | None]:
    from a2ml_tamp.pddl import load_problem, shipped_problem_file, shipped_problems

    text = str(problem)
    if isinstance(problem, str) and "(" not in text and not Path(text).is_file():
        owner, _, name = text.rpartition("/")
        owner = owner or domain_name
        if owner in _shipped_domain_names() and name in shipped_problems(owner):
            path = shipped_problem_file(owner, name)
            return load_problem(domain_obj, path), path
        raise UnknownNameError(
            "problem",
            text,
            [f"{owner}/{p}" for p in shipped_problems(owner)]
            if owner in _shipped_domain_names()
            else [],
        )
    if "(" in text and not isinstance(problem, Path):
        return load_problem(domain_obj, text, source="<problem>"), None
    return load_problem(domain_obj, Path(text)), Path(text)


def _shipped_domain_names() -> list[str]:
    from a2ml_tamp.pddl import shipped_domains

    return list(shipped_domains())


def resolve_robot(robot: str | Path | Arm | None, scene: Scene | None = None) -> Arm:
    if isinstance(robot, Arm):
        return robot
    if robot is None:
        robot = scene.robot if scene is not None and scene.robot else DEFAULT_ROBOT
    return load_arm(robot)


def resolve_scene(
    scene: str | Path | Scene | Mapping[str, Any] | None, problem_path: Path | None
) -> Scene:
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, Mapping):
        return scene_from_data(dict(scene), "<scene>")
    if scene is not None:
        return load_scene(scene)
    if problem_path is None:
        return Scene()
    beside = problem_path.with_suffix(".scene.yaml")
    if beside.is_file():
        return load_scene(beside)
    fallback = problem_path.parent / "scene.yaml"
    return load_scene(fallback) if fallback.is_file() else Scene()


def start_state(
    scene: str | Path | Scene | Mapping[str, Any] | None,
    robot: str | Path | Arm | None,
    problem_path: Path | None = None,
) -> tuple[Arm, Scene, np.ndarray]:
    """The arm, the scene in its base frame and the start configuration, as `solve` resolves
    them (the scene's `initial_q`, else the arm's home)."""
    scene_obj = resolve_scene(scene, problem_path)
    arm = resolve_robot(robot, scene_obj)
    based = scene_obj.in_base_frame(arm.shoulder_centre, arm.name)
    q_start = based.start_configuration(arm.name) or arm.home
    return arm, based, np.asarray(q_start, dtype=float)


def unplanned_result(
    *,
    status: str,
    message: str,
    elapsed_s: float,
    scene: str | Path | Scene | Mapping[str, Any] | None = None,
    robot: str | Path | Arm | None = None,
    problem_path: Path | None = None,
    planner: str = "pyperplan",
    backend: str = "auto",
    domain: str = "",
    problem: str = "",
) -> Any:
    """The TaskResult of a task stopped before the planning loop answered (a budget that ran
    out, a job cancelled): no plan, the arm at rest at its start, nothing to verify."""
    arm, based, q_start = start_state(scene, robot, problem_path)
    return _stopped_result(
        arm,
        based,
        q_start,
        status=status,
        message=message,
        elapsed_s=elapsed_s,
        planner=planner,
        backend=backend,
        domain=domain,
        problem=problem,
    )


def _stopped_result(
    arm: Arm,
    based: Scene,
    q_start: np.ndarray,
    *,
    status: str,
    message: str,
    elapsed_s: float,
    planner: str,
    backend: str,
    domain: str,
    problem: str,
) -> Any:
    """The TaskResult of `unplanned_result` for an arm, scene and start already resolved."""
    from a2ml_tamp.tamp import TaskResult
    from a2ml_tamp.tamp.loop import no_motion_verification
    from a2ml_tamp.trajectory import JointTrajectory

    return TaskResult(
        status=status,
        arm=arm,
        scene=based,
        q_start=q_start,
        steps=(),
        trajectory=JointTrajectory.stationary(q_start),
        replans=(),
        verification=no_motion_verification(),
        timings={"symbolic_s": 0.0, "geometric_s": 0.0, "total_s": elapsed_s},
        message=message,
        planner=planner,
        backend=backend,
        domain=domain,
        problem=problem,
        symbolic_only=False,
    )


def _check_solver_names(planner: str, backend: str) -> None:
    """The symbolic planner and the segment solver are names the library knows."""
    from a2ml_tamp.motion.solver_names import BACKENDS
    from a2ml_tamp.pddl import PLANNERS

    if planner not in PLANNERS:
        raise UnknownNameError("planner", planner, PLANNERS)
    if backend not in BACKENDS:
        raise UnknownNameError("backend", backend, BACKENDS)


def _check_start(arm: Arm, scene: Scene, q: np.ndarray) -> None:
    """The start configuration `q` is within the arm's limits and clear of the scene."""
    violations = arm.limit_violations(q)
    if violations:
        name, value, lo, hi = violations[0]
        raise InputError(
            f"the start configuration puts {name} at {value:.4f}, outside [{lo:.4f}, {hi:.4f}]",
            Location(scene.source, field="initial_q"),
        )
    world = CollisionWorld(arm, scene)
    if world.in_collision(q):
        distances = world.distances(q)
        worst = int(np.argmin(distances.distance))
        raise InputError(
            f"the arm collides at its start configuration ({distances.pairs[worst]}, "
            f"{distances.distance[worst] * 1000:.1f} mm)",
            Location(scene.source, field="initial_q"),
        )


def _load_task(
    domain: str | Path,
    problem: str | Path,
    scene: str | Path | Scene | Mapping[str, Any] | None,
    robot: str | Path | Arm | None,
    q_start: Any,
) -> tuple[Any, Any, Arm, Scene, np.ndarray]:
    """The domain, the problem, the arm, the scene in the arm's base frame and the checked
    start configuration (`q_start`, else the scene's) of a task."""
    domain_obj, _ = _domain(domain)
    problem_obj, problem_path = _problem(domain_obj, problem, domain_obj.name)
    arm, based, q_default = start_state(scene, robot, problem_path)
    q = q_default if q_start is None else np.asarray(q_start, dtype=float)
    _check_start(arm, based, q)
    return domain_obj, problem_obj, arm, based, q


def _loading_timeout(
    arm: Arm,
    based: Scene,
    q: np.ndarray,
    *,
    timeout_s: float,
    loading_s: float,
    started: float,
    planner: str,
    backend: str,
    domain: str,
    problem: str,
) -> Any:
    """The TaskResult of a budget spent while loading the task: nothing planned."""
    from a2ml_tamp.status import TaskStatus

    return _stopped_result(
        arm,
        based,
        q,
        status=TaskStatus.TIMEOUT,
        message=(
            f"the time budget of {timeout_s:g} s ran out while loading the task "
            f"({loading_s:.2f} s): nothing was planned"
        ),
        elapsed_s=time.perf_counter() - started,
        planner=planner,
        backend=backend,
        domain=domain,
        problem=problem,
    )


def solve(
    domain: str | Path,
    problem: str | Path,
    *,
    scene: str | Path | Scene | Mapping[str, Any] | None = None,
    robot: str | Path | Arm | None = None,
    planner: str = "pyperplan",
    backend: str = "auto",
    timeout_s: float = DEFAULT_TIMEOUT_S,
    seed: int = 0,
    max_replans: int = 5,
    q_start: Any = None,
    progress: Any = None,
    timeout: float | None = None,
) -> Any:
    """Plan a task end to end (see the module docstring) within `timeout_s` seconds, counted
    from this call: reading the domain, the problem and the scene and building the collision
    world spend the budget too (a cold process reads its first domain in ~0.8 s), and the loop
    gets what is left; returns a TaskResult whose `timings` add `loading_s` and whose
    `total_s` is the whole call. `timeout` is the former name of `timeout_s` (deprecated)."""
    started = time.perf_counter()
    from a2ml_tamp.pddl import default_worker
    from a2ml_tamp.tamp import solve_task

    _check_solver_names(planner, backend)
    timeout_s = checked_timeout_s(renamed_timeout(timeout_s, timeout, "timeout", "solve"))
    default_worker().start()  # the planner's imports overlap with the rest of the loading
    domain_obj, problem_obj, arm, based, q = _load_task(domain, problem, scene, robot, q_start)
    loading_s = time.perf_counter() - started
    if loading_s >= timeout_s:
        return _loading_timeout(
            arm,
            based,
            q,
            timeout_s=timeout_s,
            loading_s=loading_s,
            started=started,
            planner=planner,
            backend=backend,
            domain=domain_obj.name,
            problem=problem_obj.name,
        )
    result = solve_task(
        arm,
        domain_obj,
        problem_obj,
        based,
        q,
        planner=planner,
        backend=backend,
        timeout_s=timeout_s - loading_s,
        seed=int(seed),
        max_replans=int(max_replans),
        progress=progress,
    )
    result.timings["loading_s"] = loading_s
    result.timings["total_s"] = time.perf_counter() - started
    return result


def plan_action(
    arm: str | Arm,
    scene: Scene | CollisionWorld | Mapping[str, Any] | str | Path | None,
    q_start: Any,
    action: Any,
    **options: Any,
) -> Any:
    """Plan one A²ML action (`"GC(A) = {…}; PC(A) = {…}"`, segments, or goal=/path=)
    from q_start; returns a PlannedAction: the ActionResult's fields (see
    `a2ml_tamp.execution.plan_action`) and `to_json()`, the plan result JSON of one step."""
    from a2ml_tamp.execution import plan_action as _plan_action
    from a2ml_tamp.outputs.action_result import PlannedAction

    arm_obj = arm if isinstance(arm, Arm) else load_arm(arm)
    if isinstance(scene, CollisionWorld):
        world = scene
    else:
        scene_obj = resolve_scene(scene, None) if scene is not None else Scene()
        world = CollisionWorld(
            arm_obj, scene_obj.in_base_frame(arm_obj.shoulder_centre, arm_obj.name)
        )
    q = np.asarray(q_start, dtype=float)
    result = _plan_action(arm_obj, world, q, action, **options)
    return PlannedAction(
        result=result,
        arm=arm_obj,
        world=world,
        q_start=q,
        action_text=action if isinstance(action, str) else "",
    )
