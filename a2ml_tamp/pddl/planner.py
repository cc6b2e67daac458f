"""Symbolic planning through unified-planning: pyperplan (default) or Fast Downward, run in a
persistent worker process, reproducible and bounded in time.

The worker (_worker.py) is started once and reused, so the imports of unified-planning and the
planners (about 2 s) are paid once per process, not per call. It runs with PYTHONHASHSEED=0
(pyperplan's plans follow Python's string hashing) and receives PDDL text written
deterministically (writing.py), so the same input gives the same plan on every run and in
every fresh worker. It decides, from `engine.supports(problem.kind)`, which of UP's compilers
the planner needs (negative preconditions, quantifiers, disjunctions, conditional effects) and
maps the plan back through them. A call that exceeds its budget kills the worker (and its
planner's subprocesses) and gives `timeout`; a new worker starts at once for the next call.

Why a subprocess with JSON lines rather than multiprocessing: its environment is given
explicitly (no change of os.environ under other threads), it starts in a session of its own
(so a timeout kills Fast Downward's children too), and spawning it does not re-import the
caller's __main__ (under the CLI that would import the whole stack).

Expected outcomes are results (`PlanStatus`); misuse raises: an unknown planner name
(UnknownNameError), a budget that is not positive, a problem the planner cannot take even
after compilation (InputError naming the missing features).
"""

from __future__ import annotations

import atexit
import json
import os
import select
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from enum import Enum
from pathlib import Path
from typing import IO, TYPE_CHECKING

from a2ml_tamp.budget import DEFAULT_TIMEOUT_S, checked_timeout_s, renamed_timeout
from a2ml_tamp.errors import A2mlError, InputError, Location, UnknownNameError
from a2ml_tamp.pddl._worker import PARENT_VARIABLE
from a2ml_tamp.pddl.atoms import GroundAction

if TYPE_CHECKING:
    from a2ml_tamp.pddl.problem import SymbolicProblem

PLANNERS: tuple[str, ...] = ("pyperplan", "fast-downward")
_WORKER = Path(__file__).with_name("_worker.py")
_GRACE_S = 0.5  # how long past its budget a call waits for the worker before killing it


class PlanStatus(str, Enum):
    """How a planner call ended."""

    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"  # the planner says no plan exists
    TIMEOUT = "timeout"  # the budget ran out
    ERROR = "error"  # the planner failed (crash, memory); `message` says how


@dataclass(frozen=True)
class SymbolicPlanResult:
    """A planner call: status, plan, planner, planning time [s] (the call's wall time, worker
    start excluded), the UP compilations applied, a message for what is not `solved`, and the
    worker start-up this call waited for [s] (0 when the worker was ready)."""

    status: PlanStatus
    plan: tuple[GroundAction, ...]
    planner: str
    planning_time_s: float
    compilations: tuple[str, ...] = ()
    message: str = ""
    startup_time_s: float = 0.0

    @property
    def solved(self) -> bool:
        return self.status is PlanStatus.SOLVED


class _WorkerDied(Exception):
    pass


class PlannerWorker:
    """A persistent planner process; `plan` calls are serialised (one planner at a time)."""

    def __init__(self, startup_timeout_s: float = 120.0) -> None:
        self.startup_timeout_s = startup_timeout_s
        self._lock = threading.Lock()
        self._process: subprocess.Popen[bytes] | None = None
        self._stderr: IO[bytes] | None = None
        self._buffer = b""
        self._ready: dict | None = None
        self._spawned_at = 0.0
        self._owner = os.getpid()  # a forked child must not talk to its parent's worker

    @property
    def pid(self) -> int | None:
        """The worker's process id, if one is running."""
        return self._process.pid if self._process is not None else None

    @property
    def info(self) -> dict | None:
        """What the worker said when ready: planners available, missing, hash randomisation."""
        return self._ready

    def start(self) -> None:
        """Start the worker if none runs; returns at once (it imports in the background)."""
        if self._owner != os.getpid():  # forked: the pipes are the parent's; start afresh
            self._process, self._stderr, self._ready, self._owner = None, None, None, os.getpid()
            self._lock = threading.Lock()
        if self._process is not None and self._process.poll() is None:
            return
        self._stderr = tempfile.TemporaryFile()  # noqa: SIM115 - lives as long as the worker
        # the worker exits when this process is gone (its watchdog compares the pid)
        environment = {**os.environ, "PYTHONHASHSEED": "0", PARENT_VARIABLE: str(os.getpid())}
        self._process = subprocess.Popen(
            [sys.executable, str(_WORKER)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=self._stderr,
            env=environment,
            start_new_session=True,
            close_fds=True,
        )
        self._buffer, self._ready, self._spawned_at = b"", None, time.perf_counter()

    def plan(
        self,
        problem: SymbolicProblem,
        planner: str = "pyperplan",
        timeout_s: float = DEFAULT_TIMEOUT_S,
        *,
        time_budget: float | None = None,
    ) -> SymbolicPlanResult:
        """A plan for `problem` by `planner` within `timeout_s` seconds (see `plan`);
        `time_budget` is the former name of `timeout_s` (deprecated)."""
        if planner not in PLANNERS:
            raise UnknownNameError("planner", planner, PLANNERS)
        timeout_s = checked_timeout_s(
            renamed_timeout(timeout_s, time_budget, "time_budget", "plan")
        )
        text = problem.to_pddl()
        with self._lock:
            startup = self._wait_ready()
            request = {
                "op": "plan",
                "planner": planner,
                "domain": text.domain,
                "problem": text.problem,
                "budget": timeout_s,
            }
            began = time.perf_counter()
            try:
                answer = self._ask(request, timeout_s + _GRACE_S)
            except _WorkerDied as died:
                self._discard()
                return SymbolicPlanResult(
                    status=PlanStatus.ERROR,
                    plan=(),
                    planner=planner,
                    planning_time_s=time.perf_counter() - began,
                    message=str(died),
                    startup_time_s=startup,
                )
            elapsed = time.perf_counter() - began
            if answer is None:
                self._kill()
                self.start()  # the next call finds a worker importing already
                message = f"no plan within the budget of {timeout_s:g} s"
                return SymbolicPlanResult(
                    status=PlanStatus.TIMEOUT,
                    plan=(),
                    planner=planner,
                    planning_time_s=elapsed,
                    message=message,
                    startup_time_s=startup,
                )
        return self._result(answer, problem, text, planner, elapsed, startup)

    def close(self) -> None:
        """Stop the worker (it is started again by the next `plan`). If a call is running
        and does not end within 5 s, the worker is killed under it."""
        if self._owner != os.getpid():
            return  # the parent's worker is the parent's to stop
        if self._lock.acquire(timeout=5.0):
            try:
                self._discard()
            finally:
                self._lock.release()
        else:
            self._kill()

    def __enter__(self) -> PlannerWorker:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- talking to the process

    def _wait_ready(self) -> float:
        """Start the worker if needed and wait for its ready line; the seconds waited."""
        self.start()
        if self._ready is not None:
            return 0.0
        began = time.perf_counter()
        remaining = self.startup_timeout_s - (began - self._spawned_at)
        try:
            line = self._read_line(max(remaining, 0.0))
        except _WorkerDied as died:
            self._discard()
            raise A2mlError(f"the planner worker did not start: {died}") from None
        if line is None:
            self._kill()
            raise A2mlError(f"the planner worker did not start within {self.startup_timeout_s:g} s")
        self._ready = json.loads(line)
        return time.perf_counter() - began

    def _ask(self, request: dict, timeout: float) -> dict | None:
        assert self._process is not None and self._process.stdin is not None
        try:
            self._process.stdin.write((json.dumps(request) + "\n").encode("utf-8"))
            self._process.stdin.flush()
        except (BrokenPipeError, OSError):
            raise _WorkerDied(self._why_dead()) from None
        line = self._read_line(timeout)
        return None if line is None else json.loads(line)

    def _read_line(self, timeout: float) -> str | None:
        """The worker's next line, None after `timeout` seconds; _WorkerDied if it ended."""
        assert self._process is not None and self._process.stdout is not None
        deadline = time.perf_counter() + timeout
        descriptor = self._process.stdout.fileno()
        while b"\n" not in self._buffer:
            left = deadline - time.perf_counter()
            if left <= 0:
                return None
            readable, _, _ = select.select([descriptor], [], [], min(left, 60.0))
            if not readable:
                continue
            chunk = os.read(descriptor, 1 << 16)
            if not chunk:
                raise _WorkerDied(self._why_dead())
            self._buffer += chunk
        line, self._buffer = self._buffer.split(b"\n", 1)
        return line.decode("utf-8")

    def _why_dead(self) -> str:
        process = self._process
        code = process.wait(timeout=5) if process is not None else None
        tail = ""
        if self._stderr is not None:
            self._stderr.seek(0)
            tail = self._stderr.read().decode("utf-8", "replace").strip()[-1500:]
        return f"the planner worker ended (exit code {code}){': ' + tail if tail else ''}"

    def _kill(self) -> None:
        """End the worker and everything in its session (a planner's subprocesses)."""
        process = self._process
        if process is not None and process.poll() is None:
            for sig, wait in ((signal.SIGTERM, 0.5), (signal.SIGKILL, 5.0)):
                try:
                    os.killpg(process.pid, sig)
                except OSError:
                    break
                try:
                    process.wait(timeout=wait)
                    break
                except subprocess.TimeoutExpired:
                    continue
        self._discard()

    def _discard(self) -> None:
        process, self._process, self._ready = self._process, None, None
        if process is not None:
            if process.poll() is None:
                if process.stdin is not None:
                    process.stdin.close()  # the worker ends at the end of its input
                try:
                    process.wait(timeout=2)
                except subprocess.TimeoutExpired:
                    os.killpg(process.pid, signal.SIGKILL)
                    process.wait()
            for stream in (process.stdin, process.stdout):
                if stream is not None and not stream.closed:
                    stream.close()
        if self._stderr is not None:
            self._stderr.close()
            self._stderr = None

    # -- the answer as a result

    @staticmethod
    def _result(
        answer: dict,
        problem: SymbolicProblem,
        text: object,
        planner: str,
        elapsed: float,
        startup: float,
    ) -> SymbolicPlanResult:
        compilations = tuple(answer.get("compilations", ()))
        status = answer.get("status")
        if status == "unsupported":
            missing = ", ".join(answer.get("missing", ())) or "unknown features"
            others = [p for p in PLANNERS if p != planner]
            message = (
                f"{planner} cannot take this problem: it needs {missing}, which no compiler of "
                f"unified-planning removes here; try --planner {' or '.join(others)}"
            )
            raise InputError(message, Location(problem.domain.source))
        if status not in {s.value for s in PlanStatus}:
            status, answer = "error", {"message": f"unexpected answer {answer!r}"}
        steps = tuple(
            GroundAction(
                text.original_name(name),  # type: ignore[attr-defined]
                tuple(text.original_name(arg) for arg in args),  # type: ignore[attr-defined]
            )
            for name, args in answer.get("plan", ())
        )
        message = answer.get("message", "")
        if status == PlanStatus.UNSOLVABLE and not message:
            message = f"{planner} found that no plan reaches the goal"
        if status == PlanStatus.TIMEOUT and not message:
            message = f"no plan within the budget of {answer.get('budget', 0):g} s"
        return SymbolicPlanResult(
            status=PlanStatus(status),
            plan=steps,
            planner=planner,
            planning_time_s=elapsed,
            compilations=compilations,
            message=message,
            startup_time_s=startup,
        )


_default: PlannerWorker | None = None
_default_lock = threading.Lock()


def default_worker() -> PlannerWorker:
    """The worker `plan` uses, created on first use and stopped at exit."""
    global _default
    with _default_lock:
        if _default is None:
            _default = PlannerWorker()
            atexit.register(_default.close)
        return _default


def plan(
    problem: SymbolicProblem,
    planner: str = "pyperplan",
    timeout_s: float = DEFAULT_TIMEOUT_S,
    *,
    time_budget: float | None = None,
) -> SymbolicPlanResult:
    """A plan for `problem` by `planner` ('pyperplan' or 'fast-downward') within `timeout_s`
    seconds, in the shared worker process. The same input gives the same plan every time.
    `time_budget` is the former name of `timeout_s` (deprecated)."""
    timeout_s = renamed_timeout(timeout_s, time_budget, "time_budget", "plan")
    return default_worker().plan(problem, planner, timeout_s)
