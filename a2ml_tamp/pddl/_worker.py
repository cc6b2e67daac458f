"""The planner worker: a process of its own that reads PDDL text, compiles away what the chosen
planner lacks (unified-planning's compilers), runs the planner and answers with the plan.

Run as a script by planner.py (`python _worker.py`, PYTHONHASHSEED=0, its own session) and
talked to in JSON lines: requests on stdin, answers on the original stdout (fd 1 is pointed at
stderr, so what a planner prints cannot corrupt the answers). The first line it writes says it
is ready. It imports nothing of a2ml_tamp (no package __init__, no arm models): only the
standard library, unified-planning and the planners, so it starts in the time UP takes.

Request: {"op": "plan", "planner": "pyperplan" | "fast-downward", "domain": str,
"problem": str, "budget": seconds}. Answer: {"status": "solved" | "unsolvable" | "timeout" |
"error" | "unsupported", "plan": [[action, [objects]]], "compilations": [...],
"missing": [...], "message": str, "time": seconds}; names are those of the texts.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import sys
import threading
import time

# run as a script, the folder of this file leads sys.path: drop it, so that our module names
# (domain, problem, planner...) cannot shadow anything the planners import
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]

# (compiler module, class, CompilationKind): tried in this order, each at most once
_STAGES = (
    ("quantifiers_remover", "QuantifiersRemover", "QUANTIFIERS_REMOVING"),
    (
        "disjunctive_conditions_remover",
        "DisjunctiveConditionsRemover",
        "DISJUNCTIVE_CONDITIONS_REMOVING",
    ),
    ("conditional_effects_remover", "ConditionalEffectsRemover", "CONDITIONAL_EFFECTS_REMOVING"),
    ("grounder", "Grounder", "GROUNDING"),
    ("negative_conditions_remover", "NegativeConditionsRemover", "NEGATIVE_CONDITIONS_REMOVING"),
)
_STATUS = {
    "SOLVED_SATISFICING": "solved",
    "SOLVED_OPTIMALLY": "solved",
    "UNSOLVABLE_PROVEN": "unsolvable",
    "UNSOLVABLE_INCOMPLETELY": "unsolvable",
    "TIMEOUT": "timeout",
}

_engine = None  # the engine running now: its FD subprocess group is killed with the worker


def _terminate(signum, frame):
    process = getattr(_engine, "_process", None)
    if process is not None:
        with contextlib.suppress(OSError):
            os.killpg(process.pid, signal.SIGKILL)
    os._exit(0)


ORPHAN_CHECK_S = 0.5  # how often the worker looks whether its parent still lives
PARENT_VARIABLE = "A2ML_TAMP_PLANNER_PARENT"  # the spawning process's pid (planner.py sets it)


def _exit_with_parent(parent: int) -> None:
    """Watch the parent process; when it is gone (killed: SIGKILL, a Celery hard time limit,
    an out-of-memory kill), stop the planner run now (and its FD subprocess group) instead
    of planning on for nobody. A daemon thread: getppid() changes once the worker is
    reparented. (PR_SET_PDEATHSIG would fire when the parent *thread* that spawned the
    worker ends, which a thread pool does routinely.)"""

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(ORPHAN_CHECK_S)
        _terminate(signal.SIGTERM, None)

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()


def _sibling(name: str):
    """The standalone module `name`.py beside this file, loaded by path (no a2ml_tamp
    import), once."""
    key = f"_a2ml_{name}"
    module = sys.modules.get(key)
    if module is None:
        import importlib.util

        spec = importlib.util.spec_from_file_location(key, os.path.join(_HERE, f"{name}.py"))
        if spec is None or spec.loader is None:
            raise ImportError(f"cannot load {name}.py beside the worker")
        module = importlib.util.module_from_spec(spec)
        sys.modules[key] = module
        spec.loader.exec_module(module)
    return module


def _planners() -> tuple[dict, dict]:
    """The planner engine classes that import, and why the others do not."""
    classes, missing = {}, {}
    try:
        from up_pyperplan.engine import EngineImpl

        classes["pyperplan"] = EngineImpl
    except ImportError as error:
        missing["pyperplan"] = f"{error} (pip install up-pyperplan)"
    try:
        from up_fast_downward.fast_downward import FastDownwardPDDLPlanner

        classes["fast-downward"] = FastDownwardPDDLPlanner
    except ImportError as error:
        missing["fast-downward"] = f"{error} (pip install up-fast-downward)"
    return classes, missing


def _compile(engine, problem):
    """`problem` made acceptable to `engine`: (problem, [(kind, CompilerResult)], missing).

    Each round applies the first stage whose predicted problem kind lacks fewer of the
    features the engine does not support. The Grounder's prediction is conservative (it keeps
    what grounding really resolves, such as equalities), so when no prediction helps, it is
    tried for real and kept if the grounded problem lacks fewer features.
    """
    import importlib

    from unified_planning.engines import CompilationKind

    supported = set(engine.supported_kind().features)
    applied, used = [], set()

    def lacking(kind) -> set:
        return set(kind.features) - supported

    kind = problem.kind  # computing a problem's kind walks the whole problem: once a round
    while not engine.supports(kind):
        missing = lacking(kind)
        chosen = None
        for module, name, kind_name in _STAGES:
            if name in used:
                continue
            path = f"unified_planning.engines.compilers.{module}"
            compiler = getattr(importlib.import_module(path), name)()
            compilation = CompilationKind[kind_name]
            if not (compiler.supports(kind) and compiler.supports_compilation(compilation)):
                continue
            if lacking(compiler.resulting_problem_kind(kind, compilation)) < missing:
                chosen = (name, kind_name, compiler.compile(problem, compilation))
                break
        if chosen is None and "Grounder" not in used:
            from unified_planning.engines.compilers.grounder import Grounder

            used.add("Grounder")
            if Grounder.supports(kind):
                result = Grounder().compile(problem, CompilationKind.GROUNDING)
                if lacking(result.problem.kind) < missing:
                    chosen = ("Grounder", "GROUNDING", result)
            if chosen is None:
                continue
        if chosen is None:
            return None, applied, sorted(missing)
        name, kind_name, result = chosen
        applied.append((kind_name.lower().replace("_", "-"), result))
        problem = result.problem
        kind = problem.kind
        used.add(name)
    return problem, applied, []


def _plan(request: dict, classes: dict, missing: dict) -> dict:
    global _engine
    start = time.perf_counter()
    planner = request["planner"]
    if planner not in classes:
        return {"status": "error", "message": missing.get(planner, f"unknown planner {planner}")}
    from unified_planning.io import PDDLReader

    problem = _sibling("parse_cache").parse_problem_string(
        PDDLReader(), request["domain"], request["problem"]
    )
    engine = classes[planner]()
    compiled, applied, lacking = _compile(engine, problem)
    names = [kind for kind, _ in applied]
    if compiled is None:
        return {"status": "unsupported", "missing": lacking, "compilations": names}
    remaining = max(request["budget"] - (time.perf_counter() - start), 0.01)
    remaining = min(remaining, 86400.0)  # subprocess timeouts overflow beyond about 2**31 s
    _engine = engine
    try:
        if planner == "fast-downward":
            result = engine.solve(compiled, timeout=remaining)
        else:  # pyperplan has no timeout: the caller kills this process
            result = engine.solve(compiled)
    finally:
        _engine = None
    status = _STATUS.get(result.status.name, "error")
    answer: dict = {
        "status": status,
        "compilations": names,
        "plan": [],
        "budget": request["budget"],
    }
    if status == "error":
        logs = " ".join(m.message for m in (result.log_messages or []))[-2000:]
        answer["message"] = f"{result.status.name}: {logs}".strip()
    if status == "solved" and result.plan is not None:
        for instance in result.plan.actions:
            for _, compilation in reversed(applied):
                instance = compilation.map_back_action_instance(instance)
            args = [p.object().name for p in instance.actual_parameters]
            answer["plan"].append([instance.action.name, args])
    answer["time"] = time.perf_counter() - start
    return answer


def main() -> None:
    answers = os.fdopen(os.dup(1), "w", encoding="utf-8")
    os.dup2(2, 1)
    signal.signal(signal.SIGTERM, _terminate)
    _exit_with_parent(int(os.environ.get(PARENT_VARIABLE, os.getppid())))
    _sibling("lazy_configspace").install()  # UP's environment without scipy.stats: -1.2 s
    from unified_planning.io import PDDLReader

    PDDLReader()  # builds UP's environment (its engines): paid before "ready"

    classes, missing = _planners()
    ready = {
        "ready": True,
        "hash_randomization": sys.flags.hash_randomization,
        "planners": sorted(classes),
        "missing": missing,
    }
    answers.write(json.dumps(ready) + "\n")
    answers.flush()
    for line in sys.stdin:
        try:
            request = json.loads(line)
            answer = _plan(request, classes, missing)
        except Exception as error:  # a worker answers; it does not die of a bad request
            answer = {"status": "error", "message": f"{type(error).__name__}: {error}"}
        answers.write(json.dumps(answer) + "\n")
        answers.flush()


if __name__ == "__main__":
    main()
