"""One RRT segment of ours beside plain OMPL RRTConnect in joint space, same start, goal, scene.
Run: `python benchmarks/rrt_vs_ompl.py [--seeds N]` (or as the `rrt` suite of run.py).

The task: COMAN from its home configuration to a configuration whose wrist is 0.19 m higher and
0.16 m to the right; a 6 cm ball sits where the straight joint-space motion puts the wrist
halfway, so the direct motion collides and the planner must go around it.

- ours: `RrtSolver` (`get_solver("rrt")`) on the all-goal segment `Pw Ow theta_sw^g(…)` of the
  goal's CPSA state; one `solve` = the goal's IK branches (collision-free ones are the goals),
  RRTConnect in joint space with every motion checked by conservative advancement (distance
  steps that are provably free, 5 mm of arm point motion where the arm is closer), shortcutting,
  the time-parameterised trajectory and its validation.
- peer: OMPL's `SimpleSetup` on a `RealVectorStateSpace(7)` bounded by the joint limits, the
  same goal configurations as `GoalStates`, state validity = `not world.in_collision(q)` on the
  same `CollisionWorld`, OMPL's default motion check (discrete, 1 % of the space's extent),
  `RRTConnect`, then `simplifySolution`. Its time covers the set-up, the search and the
  simplification.

One sample per seed (ours and the peer with the same seed, interleaved); the figure is the
median over the seeds. Each peer path is then checked (not timed) at our 5 mm resolution: OMPL's
coarser default check can pass motions that clip the ball.
"""

from __future__ import annotations

import itertools
import math
import time

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py
import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from a2ml_tamp import load_arm
from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.registry import get_solver
from a2ml_tamp.language import Segment, parse
from a2ml_tamp.scene import CollisionWorld, scene_from_data
from a2ml_tamp.scene import collision as collision_module

ROBOT = "coman_right_arm"
GOAL_OFFSET = (-0.9, -0.6, 0.3, 0.6, 0.3, 0.2, 0.0)  # [rad] the goal relative to home
BALL_RADIUS = 0.06
TIME_BUDGET = 10.0  # [s] per solve, both sides
SEGMENT_DURATION = 2.0
CHECK_RESOLUTION = 0.005  # [m] of arm point motion, ours and the after-the-fact check

ou.setLogLevel(ou.LogLevel.LOG_NONE)


def goal_segment(arm: Arm, q_goal: np.ndarray, duration: float = SEGMENT_DURATION) -> Segment:
    """The all-goal CPSA segment that ends at q_goal's state."""
    state = arm.cpsa(q_goal)
    return parse(
        f"Pw Ow theta_sw^g(Pw={state.P_w.tolist()}, Ow=(f={state.f.tolist()}, "
        f"p={state.p.tolist()}), theta_sw={state.theta_sw!r}, T={duration:g})",
        start="segment",
    )


def task(arm: Arm, obstacles: list[dict] | None = None) -> tuple[np.ndarray, np.ndarray, list]:
    """(start, goal configuration, obstacles as scene data); by default the ball at the wrist's
    halfway point of the direct motion."""
    q_start = np.array(arm.home, dtype=float)
    q_goal = np.clip(q_start + np.array(GOAL_OFFSET), arm.lower + 0.05, arm.upper - 0.05)
    if obstacles is None:
        halfway = arm.pose(0.5 * (q_start + q_goal)).wrist
        obstacles = [
            {
                "name": "ball",
                "shape": "sphere",
                "radius": BALL_RADIUS,
                "pose": {"xyz": halfway.tolist()},
            }
        ]
    return q_start, q_goal, obstacles


def world_of(arm: Arm, obstacles: list[dict]) -> CollisionWorld:
    return CollisionWorld(arm, scene_from_data({"obstacles": obstacles}))


def ours(arm: Arm, world: CollisionWorld, segment: Segment, q_start: np.ndarray, seed: int):  # type: ignore[no-untyped-def]
    """(wall time [s], result) of one RrtSolver.solve."""
    solver = get_solver("rrt")
    return harness.wall_time(
        lambda: solver.solve(arm, world, segment, q_start, time_budget=TIME_BUDGET, seed=seed)
    )


def plain_ompl(
    arm: Arm, world: CollisionWorld, q_start: np.ndarray, goals: list[np.ndarray], seed: int
) -> tuple[float, float, list[np.ndarray] | None]:
    """(wall time [s], search time [s], path or None) of plain OMPL RRTConnect in joint space."""
    began = time.perf_counter()
    ou.RNG.setSeed(int(seed) % (2**31 - 1) + 1)
    space = ob.RealVectorStateSpace(7)
    bounds = ob.RealVectorBounds(7)
    for i in range(7):
        bounds.setLow(i, float(arm.lower[i]))
        bounds.setHigh(i, float(arm.upper[i]))
    space.setBounds(bounds)
    setup = og.SimpleSetup(space)
    information = setup.getSpaceInformation()
    setup.setStateValidityChecker(
        lambda state: not world.in_collision(np.array([state[i] for i in range(7)]))
    )
    start = space.allocState()
    for i in range(7):
        start[i] = float(q_start[i])
    setup.setStartState(start)
    goal_states = ob.GoalStates(information)
    buffers = []
    for goal in goals:
        buffer = space.allocState()
        for i in range(7):
            buffer[i] = float(goal[i])
        goal_states.addState(buffer)
        buffers.append(buffer)
    setup.setGoal(goal_states)
    setup.setPlanner(og.RRTConnect(information))
    searched = time.perf_counter()
    status = setup.solve(TIME_BUDGET)
    search = time.perf_counter() - searched
    path = None
    if setup.haveExactSolutionPath() and str(status) == "Exact solution":
        setup.simplifySolution()
        solution = setup.getSolutionPath()
        path = [
            np.array([solution.getState(k)[i] for i in range(7)])
            for k in range(solution.getStateCount())
        ]
    return time.perf_counter() - began, search, path


def path_is_free(world: CollisionWorld, radii: np.ndarray, path: list[np.ndarray]) -> bool:
    """Whether every motion of the path is free when checked at CHECK_RESOLUTION."""
    for a, b in itertools.pairwise(path):
        steps = max(1, math.ceil(float(radii @ np.abs(b - a)) / CHECK_RESOLUTION))
        if any(world.in_collision(a + (k / steps) * (b - a)) for k in range(steps + 1)):
            return False
    return True


def compare(seeds: int) -> dict:  # type: ignore[type-arg]
    """Ours and the peer per seed, interleaved: timings, search times, success counts."""
    arm = load_arm(ROBOT)
    q_start, q_goal, obstacles = task(arm)
    world = world_of(arm, obstacles)
    segment = goal_segment(arm, q_goal)
    state = arm.cpsa(q_goal)
    goals = [c.q for c in arm.ik_branches(state, q_start) if not world.in_collision(c.q)]
    radii = world.motion_radii()
    record: dict[str, list] = {  # type: ignore[type-arg]
        "ours": [],
        "peer": [],
        "ours search": [],
        "peer search": [],
        "ours status": [],
        "peer status": [],
    }
    for seed in range(seeds):
        order = ("ours", "peer") if seed % 2 == 0 else ("peer", "ours")
        for side in order:
            if side == "ours":
                wall, result = ours(arm, world, segment, q_start, seed)
                record["ours"].append(wall)
                record["ours search"].append(result.stats.get("planning_time", wall))
                record["ours status"].append(result.status.value)
            else:
                wall, search, path = plain_ompl(arm, world, q_start, goals, seed)
                record["peer"].append(wall)
                record["peer search"].append(search)
                if path is None:
                    record["peer status"].append("not found")
                else:
                    free = path_is_free(world, radii, path)
                    record["peer status"].append("free" if free else "clips the ball")
    record["goals"] = len(goals)
    record["checks"] = collision_checks(arm, world, segment, q_start, goals)
    return record


class _CountingPinocchio:
    """pinocchio as the collision module sees it, counting its distance computations."""

    def __init__(self, module: object, calls: list[int]) -> None:
        self._module, self._calls = module, calls

    def __getattr__(self, name: str) -> object:
        return getattr(self._module, name)

    def computeDistances(self, *args: object) -> object:
        self._calls[0] += 1
        return self._module.computeDistances(*args)


def collision_checks(
    arm: Arm, world: CollisionWorld, segment: Segment, q_start: np.ndarray, goals: list
) -> tuple[int, int]:
    """Collision tests plus distance computations (the motion checks' conservative
    advancement and the validation) of one solve with seed 0, ours and the peer (not timed)."""
    original, calls = world.in_collision, [0]

    def counted(q: np.ndarray) -> bool:
        calls[0] += 1
        return original(q)

    world.in_collision = counted  # type: ignore[method-assign]
    pinocchio = collision_module.pin
    collision_module.pin = _CountingPinocchio(pinocchio, calls)  # type: ignore[assignment]
    try:
        ours(arm, world, segment, q_start, 0)
        mine, calls[0] = calls[0], 0
        plain_ompl(arm, world, q_start, goals, 0)
        return mine, calls[0]
    finally:
        del world.in_collision
        collision_module.pin = pinocchio


def run(quick: bool, seeds: int | None = None) -> harness.SuiteResult:
    """The comparison over `seeds` seeds (3 quick, 12 full)."""
    seeds = seeds or (3 if quick else 12)
    record = compare(seeds)
    suite = harness.SuiteResult("rrt", "RRT segment beside plain OMPL RRTConnect (joint space)")
    ours_t, peer_t = harness.Timing.of(record["ours"]), harness.Timing.of(record["peer"])
    suite.rows.append(
        harness.Row(
            f"RRT segment around a ball, {seeds} seeds (ours: full solve; peer: plain OMPL)",
            ours_t,
            peer_t,
            "(OMPL)",
        )
    )
    search = harness.Row(
        "RRT search alone (RRTConnect)",
        harness.Timing.of(record["ours search"]),
        harness.Timing.of(record["peer search"]),
        "(OMPL)",
    )
    suite.rows.append(search)
    ours_ok = record["ours status"].count("reached")
    peer_free = record["peer status"].count("free")
    table = harness.Table(
        f"{ROBOT}, {record['goals']} goal configuration(s), median (min–max) over {seeds} seeds",
        ("figure", "ours", "plain OMPL", "ratio"),
    )
    table.add("whole solve", ours_t, peer_t, harness.format_ratio(suite.rows[0].ratio))
    table.add("search alone", search.ours, search.peer, harness.format_ratio(search.ratio))
    table.add(
        "outcome",
        f"{ours_ok}/{seeds} reached and validated ("
        + ", ".join(sorted(set(record["ours status"])))
        + ")",
        f"{peer_free}/{seeds} paths free at 5 mm ("
        + ", ".join(
            f"{record['peer status'].count(s)} {s}" for s in sorted(set(record["peer status"]))
        )
        + ")",
        harness.NO_VALUE,
    )
    mine, theirs = record["checks"]
    label = "collision tests + distance computations in one solve (seed 0)"
    table.add(label, mine, theirs, harness.NO_VALUE)
    suite.tables.append(table)
    suite.notes.append(
        "Ours does more per solve than the peer: it finds the goal's IK branches, checks every "
        "motion so that no point of the arm moves more than 5 mm between checks (OMPL's default "
        "steps 1 % of the joint space's extent), shortcuts, time-parameterises and validates the "
        "trajectory. The search-alone row compares the RRTConnect calls only. 'unsafe' outcomes "
        "of ours are trajectories the validator refused (a motion it does not pass is never "
        "returned as solved)."
    )
    return suite


def main() -> None:
    harness.script_main(run, __doc__, "--seeds", 12)


if __name__ == "__main__":
    main()
