"""The RRT on sec. 6.2's forward-bar segment beside plain OMPL RRTConnect in joint space.

    python benchmarks/rrt_segment.py [--seeds 20] [--budget 30]

The case (experiments/sec62.py): Centauro, the type IV segment P_w^p(linear, d = [0.356, 0,
0.935], S = 0.30 m) +Pa O_w θ_sw^g(G3) from its start to its goal, a 0.015 m-radius bar
beside the arm that the elbow must pass.

- ours: `RrtSolver` (RRTConnect) in the constrained CPSA space (σ along the line, θ_sw, the
  wrist joints; every state on the line by construction), every motion checked so that no
  point of the arm moves more than 5 mm between collision checks; then shortcutting, the
  time parameterisation and the validator. Reported: the search (OMPL's solve) and the
  whole solve.
- plain: `ompl_adapter.plan` on a joint-space problem (the 7 joints within their limits),
  the same start and goal configuration, the same collision checker as state validity,
  OMPL's own discrete motion check (every 1 % of the space's extent), RRTConnect, OMPL's
  simplification. It ignores the path constraint. Each path it returns is then made into
  a trajectory as ours are (straight joint motions, the same time parameterisation) and
  given to the same validator: OMPL's coarse motion check lets some paths through the bar.

Both per seed, interleaved; medians over the seeds, their ratio, and collision checks per
second of search (`CollisionWorld.in_collision` calls / search time).
"""

from __future__ import annotations

import argparse
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from a2ml_tamp.backends.rrt import ompl_adapter
from a2ml_tamp.backends.rrt.solver import RrtSolver
from a2ml_tamp.backends.rrt.space import ConstrainedSpace
from a2ml_tamp.scene import validate_trajectory
from experiments import sec62


class _Counted:
    """Counts `world.in_collision` calls while active (instance attribute over the method)."""

    def __init__(self, world) -> None:  # type: ignore[no-untyped-def]
        self.world, self.calls = world, 0

    def __enter__(self) -> _Counted:
        original = self.world.in_collision

        def counted(q: np.ndarray) -> bool:
            self.calls += 1
            return original(q)

        self.world.in_collision = counted
        return self

    def __exit__(self, *exc: object) -> None:
        del self.world.in_collision


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--budget", type=float, default=30.0, help="[s] per solve, both")
    args = parser.parse_args(argv)

    from a2ml_tamp import load_arm
    from a2ml_tamp.decompose.decomposition import decompose
    from a2ml_tamp.execution import parse_constraints
    from a2ml_tamp.motion.timing import initial_state, segment_duration

    arm = load_arm(sec62.ROBOT)
    q_start = sec62.start_configuration(arm)
    q_built = sec62.goal_configuration(arm, q_start)
    world = sec62.world_with(arm, sec62.FORWARD_BAR)
    goal, path = parse_constraints(sec62.action_text(arm, q_built))
    segment = decompose(arm, goal, path, q_start, clearance=world.clearance).segments[0]
    segment = segment.with_duration(segment_duration(segment, initial_state(arm, q_start)))
    solved = ConstrainedSpace(arm, segment, q_start).goal()
    assert solved is not None
    q_goal = solved[1]  # the segment's goal configuration, as ours plans to it
    solver = RrtSolver()

    def valid(q: np.ndarray) -> bool:
        return not world.in_collision(q)

    plain_problem = ompl_adapter.SamplingProblem(
        components=[ompl_adapter.RealInterval(arm.lower.tolist(), arm.upper.tolist())],
        start=q_start,
        goals=[q_goal],
        is_valid=valid,
        motion_is_valid=None,  # OMPL's own discrete check
    )
    rows = {"ours": [], "plain": []}
    for seed in range(args.seeds):
        for side in ("ours", "plain") if seed % 2 == 0 else ("plain", "ours"):
            with _Counted(world) as count:
                began = time.perf_counter()
                if side == "ours":
                    result = solver.solve(
                        arm, world, segment, q_start, time_budget=args.budget, seed=seed
                    )
                    wall = time.perf_counter() - began
                    search = float(result.stats.get("planning_time", wall))
                    report = validate_trajectory(arm, world, result.trajectory)
                    outcome = result.status.value
                    on_line = None
                    if result.reached:
                        start = arm.cpsa(q_start).P_w
                        offsets = np.array([arm.cpsa(q).P_w - start for q in result.trajectory.q])
                        along = offsets @ sec62.UNIT
                        on_line = float(
                            np.max(np.linalg.norm(offsets - np.outer(along, sec62.UNIT), axis=1))
                        )
                    ok = result.reached and report.ok
                else:
                    planned = ompl_adapter.plan(
                        plain_problem, planner="rrtconnect", seed=seed, time_budget=args.budget
                    )
                    wall = time.perf_counter() - began
                    search = planned.planning_time
                    on_line = None
                    if planned.found:
                        trajectory = solver.joint_path_trajectory(arm, world, planned.path)
                        report = validate_trajectory(arm, world, trajectory)
                        ok = report.ok
                        outcome = "valid" if ok else f"invalid ({report.first_violation.kind})"
                    else:
                        ok, outcome = False, planned.status
            checks = count.calls
            rows[side].append(
                {
                    "seed": seed,
                    "search": search,
                    "wall": wall,
                    "ok": ok,
                    "outcome": outcome,
                    "checks": checks,
                    "on_line": on_line,
                }
            )
        o, p = rows["ours"][-1], rows["plain"][-1]
        line = "" if o["on_line"] is None else f", off its line {o['on_line']:.1e} m"
        print(
            f"seed {seed:2d}: ours {o['search']:6.2f} s search, {o['wall']:6.2f} s solve, "
            f"{o['outcome']}{line} | plain {p['search']:6.3f} s, {p['outcome']}",
            flush=True,
        )

    def median(side: str, key: str) -> float:
        return statistics.median(r[key] for r in rows[side])

    print()
    print(
        f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}"
    )
    print(f"{args.seeds} seeds, budget {args.budget:g} s each; Centauro, sec. 6.2 forward bar")
    ours_search, plain_search = median("ours", "search"), median("plain", "search")
    ours_wall, plain_wall = median("ours", "wall"), median("plain", "wall")
    print(
        f"median search: ours {ours_search:.3f} s, plain OMPL {plain_search:.3f} s, "
        f"ratio {ours_search / plain_search:.1f}"
    )
    print(
        f"median whole solve: ours {ours_wall:.3f} s, plain OMPL (plan + simplify) "
        f"{plain_wall:.3f} s, ratio {ours_wall / plain_wall:.1f}"
    )
    for side in ("ours", "plain"):
        ok = sum(r["ok"] for r in rows[side])
        rate = sum(r["checks"] for r in rows[side]) / sum(r["wall"] for r in rows[side])
        # (calls of in_collision over the whole call: search, simplification, post-processing)
        outcomes = sorted({r["outcome"] for r in rows[side]})
        counts = ", ".join(f"{sum(r['outcome'] == x for r in rows[side])} {x}" for x in outcomes)
        print(
            f"{side}: {ok}/{args.seeds} valid ({counts}); {rate:,.0f} collision checks/s "
            f"(median {statistics.median(r['checks'] for r in rows[side]):,.0f} per solve)"
        )
    lines = [r["on_line"] for r in rows["ours"] if r["on_line"] is not None]
    if lines:
        print(
            f"ours: wrist off its line at most {max(lines):.1e} m over every sample of every path"
        )


if __name__ == "__main__":
    main()
