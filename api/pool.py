"""The planning pool: worker processes (worker.py) that the server stops at a job's deadline.

`PlanningPool.run(message_for, budget_s)` waits for a free worker (the wait counts against
the budget), sends it the job with the budget left, and waits for the answer until the budget
plus `kill_grace_s`. The facade honours its budget by itself and answers `timeout`; when it
does not in time (a planner or a solver stuck in native code), the worker and every process
under it are killed (process_tree.py) and a fresh one is started in its place, so nothing a
request does can hold the server or a worker past its deadline.

At most `max_in_flight` jobs run or wait at once; one more raises `PoolBusy` (a 503 with
Retry-After, estimated from the measured durations of the last plans). Expected endings are
outcomes (`Answer`, `Expired`). A worker that ends mid-plan is replaced and the plan is run
once more on another worker; a second loss raises `WorkerCrashed` (a 503 with Retry-After).
Any failure while a job is handed to a worker gives the worker back (nothing was sent) or
replaces it (something was): no failure leaks a worker. A cancelled run (the request went
away, the job was cancelled) stops its worker and frees its slot at once.
"""

from __future__ import annotations

import asyncio
import contextlib
import itertools
import json
import logging
import math
import os
import statistics
import sys
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from a2ml_tamp.api.process_tree import kill_tree

log = logging.getLogger("a2ml_tamp.api")

_LINE_LIMIT = 256 * 1024 * 1024  # an answer is one line: a plan result with its trajectory
_STOP_WAIT_S = 3.0


class PoolBusy(Exception):
    """Every slot is taken; try again after `retry_after_s` seconds."""

    def __init__(self, retry_after_s: int, in_flight: int) -> None:
        self.retry_after_s = retry_after_s
        self.in_flight = in_flight
        super().__init__(f"{in_flight} plans are running or waiting; retry in {retry_after_s} s")


class WorkerCrashed(Exception):
    """Workers ended while they planned (a crash of native code, memory) twice in a row; they
    were replaced, and the job may be tried again after `retry_after_s` seconds."""

    def __init__(self, message: str, retry_after_s: int = 1) -> None:
        self.retry_after_s = retry_after_s
        super().__init__(message)


class JobNotSent(Exception):
    """The job could not be written for a worker (its worker was given back untouched)."""


@dataclass(frozen=True)
class Answer:
    """What the worker answered (worker.py's answer) and the seconds the job took."""

    data: dict[str, Any]
    elapsed_s: float


@dataclass(frozen=True)
class Expired:
    """The budget ran out: while the job waited for a worker (`stopped` False, `waited` True),
    before it could start although a worker was free (both False: a budget too small to
    plan in), or while it ran, so that its worker was stopped (`stopped` True)."""

    stopped: bool
    elapsed_s: float
    waited: bool = True


class _Worker:
    """One worker process and its pipes."""

    def __init__(self, process: asyncio.subprocess.Process, number: int) -> None:
        self.process = process
        self.number = number

    @property
    def pid(self) -> int:
        return self.process.pid

    async def read(
        self, timeout_s: float, on_event: Callable[[dict[str, Any]], None] | None = None
    ) -> dict[str, Any]:
        """The next answer (its events before it go to `on_event`); TimeoutError after
        `timeout_s`; WorkerCrashed if it ended."""
        assert self.process.stdout is not None
        deadline = time.monotonic() + timeout_s
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError
            line = await asyncio.wait_for(self.process.stdout.readline(), left)
            if not line.endswith(b"\n"):
                code = await self.process.wait()
                raise WorkerCrashed(f"the planning process ended (exit code {code})")
            data = await asyncio.to_thread(json.loads, line)
            if "event" not in data:
                return data
            if on_event is not None:
                on_event(data["event"])

    async def ask(
        self,
        line: bytes,
        timeout_s: float,
        on_event: Callable[[dict[str, Any]], None] | None = None,
    ) -> dict[str, Any]:
        """Send one job (a JSON line) and read its answer."""
        assert self.process.stdin is not None
        try:
            self.process.stdin.write(line)
            await self.process.stdin.drain()
        except (BrokenPipeError, ConnectionResetError):
            code = await self.process.wait()
            raise WorkerCrashed(f"the planning process ended (exit code {code})") from None
        return await self.read(timeout_s, on_event)

    async def kill(self) -> None:
        await asyncio.to_thread(kill_tree, self.pid)
        with contextlib.suppress(ProcessLookupError):
            await self.process.wait()

    async def stop(self) -> None:
        """End the worker: at the end of its input, or killed if it does not end soon."""
        if self.process.returncode is None and self.process.stdin is not None:
            self.process.stdin.close()
            try:
                await asyncio.wait_for(self.process.wait(), _STOP_WAIT_S)
                return
            except TimeoutError:
                pass
        await self.kill()


class PlanningPool:
    """`size` worker processes shared by the requests; see the module docstring."""

    def __init__(
        self,
        size: int,
        max_in_flight: int,
        kill_grace_s: float = 1.0,
        start_timeout_s: float = 120.0,
        command: tuple[str, ...] | None = None,
        environment: dict[str, str] | None = None,
    ) -> None:
        if size < 1 or max_in_flight < 1:
            raise ValueError("a pool needs at least one worker and one slot")
        self.size = size
        self.max_in_flight = max_in_flight
        self.kill_grace_s = kill_grace_s
        self.start_timeout_s = start_timeout_s
        self.command = command or (sys.executable, "-m", "a2ml_tamp.api.worker")
        self.environment = {**os.environ, "PYTHONUNBUFFERED": "1", **(environment or {})}
        self.restarts = 0
        self._durations: deque[float] = deque(maxlen=32)  # seconds of the last plans
        self._idle: list[_Worker] = []
        self._waiters: deque[asyncio.Future[_Worker]] = deque()
        self._busy: dict[int, float] = {}  # worker number -> the job's hard deadline
        self._starting = 0
        self._in_flight = 0
        self._numbers = itertools.count(1)
        self._tasks: set[asyncio.Task[None]] = set()
        self._workers: set[_Worker] = set()
        self._closed = False

    # -- life

    def start(self) -> None:
        """Start the workers in the background (each imports the stack: seconds)."""
        for _ in range(self.size):
            self._spawn_soon()

    async def close(self) -> None:
        """Stop every worker (those planning or starting are killed)."""
        self._closed = True
        for task in list(self._tasks):
            task.cancel()
        for waiter in self._waiters:
            if not waiter.done():
                waiter.cancel()
        # a free worker ends at the end of its input; one planning or warming up is killed
        idle = set(self._idle)
        endings = [w.stop() if w in idle else w.kill() for w in list(self._workers)]
        await asyncio.gather(*endings, return_exceptions=True)
        self._workers.clear()
        self._idle.clear()

    def status(self) -> dict[str, int]:
        return {
            "size": self.size,
            "ready": len(self._idle),
            "busy": len(self._busy),
            "starting": self._starting,
            "in_flight": self._in_flight,
            "max_in_flight": self.max_in_flight,
            "restarts": self.restarts,
        }

    def _spawn_soon(self, delay_s: float = 0.0) -> None:
        if self._closed:
            return
        task = asyncio.get_running_loop().create_task(self._spawn(delay_s))
        self._tasks.add(task)
        task.add_done_callback(self._tasks.discard)

    async def _spawn(self, delay_s: float) -> None:
        self._starting += 1
        try:
            await asyncio.sleep(delay_s)
            try:
                process = await asyncio.create_subprocess_exec(
                    *self.command,
                    stdin=asyncio.subprocess.PIPE,
                    stdout=asyncio.subprocess.PIPE,
                    start_new_session=True,  # its own group: a terminal's ^C is the server's
                    limit=_LINE_LIMIT,
                    env=self.environment,
                )
            except OSError as error:  # out of processes or memory: try again later
                log.error("cannot start a planning worker: %s", error)
                self._spawn_soon(delay_s=min(2 * delay_s + 1.0, 30.0))
                return
            worker = _Worker(process, next(self._numbers))
            self._workers.add(worker)
            try:
                ready = await worker.read(self.start_timeout_s)
                if not ready.get("ready"):
                    raise WorkerCrashed(f"unexpected first line {ready!r}")
            except (TimeoutError, WorkerCrashed, ValueError) as error:
                log.error("planning worker %d did not start: %s", worker.number, error)
                self._workers.discard(worker)
                await worker.kill()
                self._spawn_soon(delay_s=min(2 * delay_s + 1.0, 30.0))
                return
            log.info("planning worker %d ready (pid %d)", worker.number, worker.pid)
            self._release(worker)
        finally:
            self._starting -= 1

    # -- lending workers to jobs

    def _release(self, worker: _Worker) -> None:
        while self._waiters:
            waiter = self._waiters.popleft()
            if not waiter.done():
                waiter.set_result(worker)
                return
        self._idle.append(worker)

    async def _acquire(self, timeout_s: float | None) -> _Worker | None:
        while self._idle:
            worker = self._idle.pop()
            if worker.process.returncode is None:
                return worker
            log.error("planning worker %d ended while idle: replaced", worker.number)
            self._replace_soon(worker)
        waiter: asyncio.Future[_Worker] = asyncio.get_running_loop().create_future()
        self._waiters.append(waiter)
        try:
            return await asyncio.wait_for(asyncio.shield(waiter), timeout_s)
        except (TimeoutError, asyncio.CancelledError) as ended:
            if waiter.done() and not waiter.cancelled():
                self._release(waiter.result())  # it arrived as the wait ended: give it back
            else:
                waiter.cancel()
            if isinstance(ended, TimeoutError):
                return None
            raise

    def typical_plan_s(self) -> float:
        """The median duration of the last plans [s] (1 s before any was measured)."""
        return statistics.median(self._durations) if self._durations else 1.0

    def retry_after_s(self) -> int:
        """Seconds until a slot is likely free: the plans ahead (running and waiting), shared
        by the workers, at the measured median duration each; 1 to 60."""
        rounds = max(1, math.ceil((self._in_flight - self.size + 1) / self.size))
        return max(1, min(60, math.ceil(rounds * self.typical_plan_s())))

    def full(self) -> bool:
        """Whether one more capped job would be refused (PoolBusy)."""
        return self._in_flight >= self.max_in_flight

    async def run(
        self,
        message_for: Callable[[float], dict[str, Any]],
        budget_s: float,
        on_event: Callable[[dict[str, Any]], None] | None = None,
        *,
        capped: bool = True,
        queue_counts: bool = True,
    ) -> Answer | Expired:
        """Run the job `message_for(budget left)` within `budget_s` seconds (see above);
        its progress events (and a `started` event per attempt) go to `on_event`. `capped`:
        refused beyond `max_in_flight`; `queue_counts`: the wait for a worker counts against
        the budget (else the budget starts when a worker takes the job)."""
        if self._closed:
            raise RuntimeError("the planning pool is closed")
        if capped and self.full():
            raise PoolBusy(self.retry_after_s(), self._in_flight)
        started = time.monotonic()
        deadline = started + budget_s if queue_counts else None
        self._in_flight += 1
        try:
            for attempt in (1, 2):
                outcome, deadline = await self._attempt(
                    message_for, started, budget_s, deadline, on_event, attempt
                )
                if outcome is not None:
                    return outcome
            raise AssertionError("unreachable")  # pragma: no cover
        finally:
            self._in_flight -= 1

    async def _attempt(
        self,
        message_for: Callable[[float], dict[str, Any]],
        started: float,
        budget_s: float,
        deadline: float | None,
        on_event: Callable[[dict[str, Any]], None] | None,
        attempt: int,
    ) -> tuple[Answer | Expired | None, float]:
        """One try of a job: its outcome (None when its worker was lost and it may be tried
        again) and its deadline."""
        asked = time.monotonic()
        worker = await self._acquire(None if deadline is None else deadline - asked)
        if deadline is None:
            deadline = time.monotonic() + budget_s
        left = deadline - time.monotonic()
        if worker is None or left <= 0.05:
            if worker is not None:
                self._release(worker)
            waited = worker is None or time.monotonic() - asked > 0.05
            elapsed = time.monotonic() - started
            return Expired(stopped=False, elapsed_s=elapsed, waited=waited), deadline
        line = self._job_line(message_for, left, worker)
        self._busy[worker.number] = deadline + self.kill_grace_s
        try:
            if on_event is not None:
                on_event({"type": "started", "worker": worker.number, "attempt": attempt})
            data = await worker.ask(line, left + self.kill_grace_s, on_event)
        except TimeoutError:
            log.warning("planning worker %d passed its deadline: stopped", worker.number)
            await self._replace(worker)
            return Expired(stopped=True, elapsed_s=time.monotonic() - started), deadline
        except WorkerCrashed as error:
            log.error("planning worker %d was lost mid-plan: %s", worker.number, error)
            await self._replace(worker)
            if attempt == 1 and deadline - time.monotonic() > 0.05:
                log.warning("the plan is tried again on another worker")
                return None, deadline
            raise WorkerCrashed(
                f"the planning process was lost twice while it planned ({error})",
                self.retry_after_s(),
            ) from None
        except asyncio.CancelledError:  # the request went away, or the job was cancelled
            self._replace_soon(worker)
            raise
        except BaseException as error:  # a broken answer, or anything else: never leak it
            log.error("planning worker %d failed: %r", worker.number, error)
            self._replace_soon(worker)
            if isinstance(error, Exception):
                raise WorkerCrashed(f"a planning worker failed ({error!r})") from None
            raise
        finally:
            self._busy.pop(worker.number, None)
        self._settle(worker, data, asked)
        return Answer(data=data, elapsed_s=time.monotonic() - started), deadline

    def _job_line(
        self, message_for: Callable[[float], dict[str, Any]], left: float, worker: _Worker
    ) -> bytes:
        """The job's message for `left` seconds, as the line a worker reads; when it cannot
        be written, nothing was sent and `worker` is released as it was."""
        try:
            return (json.dumps(message_for(left), allow_nan=False) + "\n").encode("utf-8")
        except BaseException as error:  # nothing was sent: the worker is as it was
            self._release(worker)
            if isinstance(error, Exception):
                raise JobNotSent(f"the job cannot be written for a worker: {error!r}") from None
            raise

    def _settle(self, worker: _Worker, data: dict[str, Any], asked: float) -> None:
        """After an answer: the worker back in the pool (replaced when it reached its memory
        cap), the job's duration recorded for the retry estimate."""
        if (data.get("error") or {}).get("type") == "memory":
            self._replace_soon(worker)  # at its cap: a fresh process takes its place
        else:
            self._release(worker)
        self._durations.append(time.monotonic() - asked)

    def _replace_soon(self, worker: _Worker) -> None:
        task = asyncio.get_running_loop().create_task(self._replace(worker))
        self._tasks.add(task)
        task.add_done_callback(self._tasks.discard)

    async def _replace(self, worker: _Worker) -> None:
        self._workers.discard(worker)
        await worker.kill()
        self.restarts += 1
        self._spawn_soon()
