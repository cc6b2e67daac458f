"""Symbolic planning through `a2ml_tamp.pddl`: pyperplan and Fast Downward on every shipped
domain and problem, the worker's start-up apart from the cost of each plan.
Run: `python benchmarks/symbolic_planning.py [--repeats R]` (or as the `symbolic` suite of run.py).

- start-up: a fresh `PlannerWorker` from `start()` until it is ready (its Python, the imports of
  unified-planning and both planners), R fresh workers;
- first plan: each planner's first call in a fresh worker (lazy imports inside the planner);
- per plan: `worker.plan(problem, planner)` wall time in a warm worker (the PDDL written, sent,
  parsed by unified-planning, the compilations the planner needs, the search, the answer),
  R repeats with pyperplan and Fast Downward interleaved.
"""

from __future__ import annotations

import time

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py

from a2ml_tamp.pddl import (
    PLANNERS,
    PlannerWorker,
    SymbolicProblem,
    load_domain,
    load_problem,
    shipped_domain_file,
    shipped_domains,
    shipped_problem_file,
    shipped_problems,
)

BUDGET = 60.0  # [s] per plan
PYPERPLAN, FAST_DOWNWARD = PLANNERS


def shipped() -> list[tuple[str, SymbolicProblem]]:
    """('domain/problem', problem) for every shipped problem."""
    problems = []
    for domain_name in shipped_domains():
        domain = load_domain(shipped_domain_file(domain_name))
        for name in shipped_problems(domain_name):
            path = shipped_problem_file(domain_name, name)
            problems.append((f"{domain_name}/{name}", load_problem(domain, path)))
    return problems


def fresh_worker_costs(problem: SymbolicProblem) -> tuple[float, dict[str, float]]:
    """(start-up [s], first plan [s] per planner) of one fresh worker."""
    worker = PlannerWorker()
    try:
        began = time.perf_counter()
        worker.start()
        first = worker.plan(problem, PYPERPLAN, BUDGET)
        startup = (time.perf_counter() - began) - first.planning_time_s
        firsts = {PYPERPLAN: first.planning_time_s}
        firsts[FAST_DOWNWARD] = worker.plan(problem, FAST_DOWNWARD, BUDGET).planning_time_s
        return startup, firsts
    finally:
        worker.close()


def run(quick: bool, repeats: int | None = None) -> harness.SuiteResult:
    repeats = repeats or (1 if quick else 5)
    fresh = 1 if quick else 3
    problems = shipped()
    if quick:  # one problem per domain
        problems = [
            problems[k]
            for k in range(len(problems))
            if k == 0 or problems[k][0].split("/")[0] != problems[k - 1][0].split("/")[0]
        ]
    suite = harness.SuiteResult("symbolic", "Symbolic planning: pyperplan and Fast Downward")
    startups, firsts = [], {planner: [] for planner in PLANNERS}
    for _ in range(fresh):
        startup, first = fresh_worker_costs(problems[0][1])
        startups.append(startup)
        for planner, seconds in first.items():
            firsts[planner].append(seconds)
    startup_timing = harness.Timing.of(startups)
    suite.rows.append(
        harness.Row(
            "symbolic: planner worker start-up (once per process)",
            startup_timing,
            note=f"{fresh} fresh workers",
        )
    )
    table = harness.Table(
        f"Per plan in a warm worker, median (min–max) over {repeats} repeats; "
        "ratio = pyperplan / Fast Downward",
        ("problem", "steps", "pyperplan", "Fast Downward", "ratio", "compilations (pyperplan)"),
    )
    worker = PlannerWorker()
    worker.start()
    try:
        for planner in PLANNERS:  # warm: the first call of each planner is measured above
            worker.plan(problems[0][1], planner, BUDGET)
        all_pyperplan, all_fast_downward = [], []
        for label, problem in problems:
            answers = {}

            def timed(
                planner: str, problem: SymbolicProblem = problem, answers: dict = answers
            ) -> float:
                answers[planner] = worker.plan(problem, planner, BUDGET)
                return answers[planner].planning_time_s

            timings = harness.interleaved(
                {planner: lambda _, p=planner: timed(p) for planner in PLANNERS}, repeats
            )
            row = harness.Row(
                f"symbolic plan {label}, pyperplan",
                timings[PYPERPLAN],
                timings[FAST_DOWNWARD],
                "(Fast Downward)",
            )
            suite.rows.append(row)
            plan_steps = {len(a.plan) if a.solved else a.status.value for a in answers.values()}
            table.add(
                label,
                "/".join(str(s) for s in sorted(plan_steps, key=str)),
                timings[PYPERPLAN],
                timings[FAST_DOWNWARD],
                harness.format_ratio(row.ratio),
                ", ".join(answers[PYPERPLAN].compilations) or "none",
            )
            all_pyperplan += timings[PYPERPLAN].samples
            all_fast_downward += timings[FAST_DOWNWARD].samples
    finally:
        worker.close()
    costs = harness.Table(
        "Worker start-up and first plans (fresh workers)", ("figure", "median (min–max)")
    )
    costs.add("start-up: spawn until ready", startup_timing)
    for planner in PLANNERS:
        costs.add(f"first plan, {planner}", harness.Timing.of(firsts[planner]))
    costs.add("per plan, pyperplan, all problems", harness.Timing.of(all_pyperplan))
    costs.add("per plan, Fast Downward, all problems", harness.Timing.of(all_fast_downward))
    suite.tables += [costs, table]
    suite.notes.append(
        "Both planners are ours to choose (pyperplan is the default), so the peer column of the "
        "plan rows holds Fast Downward through the same worker: a ratio below 1 means pyperplan "
        "is faster on that problem. The start-up is paid once per process (the CLI starts the "
        "worker at once, so it overlaps with the loading of the arm and scene)."
    )
    return suite


def main() -> None:
    harness.script_main(run, __doc__, "--repeats", 5)


if __name__ == "__main__":
    main()
