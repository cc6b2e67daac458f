"""The planning pool with stand-in workers (fake_worker.py): no failure leaks a worker, a
worker lost mid-plan is replaced and its plan tried once more, Retry-After follows the
measured durations."""

from __future__ import annotations

import asyncio
import sys
from collections.abc import Awaitable, Callable
from pathlib import Path
from typing import Any

import pytest

from a2ml_tamp.api.pool import Answer, JobNotSent, PlanningPool, WorkerCrashed

FAKE = (sys.executable, str(Path(__file__).with_name("fake_worker.py")))


def job(text: str) -> Callable[[float], dict[str, Any]]:
    return lambda budget: {"domain": {"text": "d"}, "problem": {"text": text}, "timeout_s": budget}


def with_pool(size: int, test: Callable[[PlanningPool], Awaitable[None]]) -> None:
    async def run() -> None:
        pool = PlanningPool(size, 8, kill_grace_s=0.5, command=FAKE)
        pool.start()
        try:
            for _ in range(200):
                if pool.status()["ready"] == size:
                    break
                await asyncio.sleep(0.05)
            await test(pool)
        finally:
            await pool.close()

    asyncio.run(run())


async def ready(pool: PlanningPool, count: int) -> None:
    for _ in range(200):
        if pool.status()["ready"] == count:
            return
        await asyncio.sleep(0.05)
    raise AssertionError(f"the pool has {pool.status()} ready, not {count}")


def test_a_job_that_cannot_be_written_gives_its_worker_back() -> None:
    def unwritable(budget: float) -> dict[str, Any]:
        raise RecursionError("maximum recursion depth exceeded")

    async def test(pool: PlanningPool) -> None:
        for _ in range(3):  # more than the pool's workers: none may leak
            with pytest.raises(JobNotSent):
                await pool.run(unwritable, 5.0)
        assert pool.status()["ready"] == 1 and pool.status()["in_flight"] == 0
        answer = await pool.run(job("fine"), 5.0)
        assert isinstance(answer, Answer) and answer.data["ok"]

    with_pool(1, test)


def test_a_worker_lost_mid_plan_is_replaced_and_the_plan_tried_again(tmp_path: Path) -> None:
    async def test(pool: PlanningPool) -> None:
        seen: list[dict[str, Any]] = []
        answer = await pool.run(job(f"crash-once:{tmp_path / 'marker'}"), 20.0, seen.append)
        assert isinstance(answer, Answer) and answer.data["ok"]
        assert [e["attempt"] for e in seen if e["type"] == "started"] == [1, 2]
        assert pool.status()["restarts"] == 1
        await ready(pool, 2)

    with_pool(2, test)


def test_a_worker_lost_twice_is_a_crash_with_retry_after() -> None:
    async def test(pool: PlanningPool) -> None:
        with pytest.raises(WorkerCrashed) as crashed:
            await pool.run(job("crash"), 20.0)
        assert crashed.value.retry_after_s >= 1
        assert pool.status()["restarts"] == 2 and pool.status()["in_flight"] == 0
        await ready(pool, 2)  # both replaced
        answer = await pool.run(job("fine"), 5.0)
        assert isinstance(answer, Answer)

    with_pool(2, test)


def test_a_cancelled_run_frees_its_slot_and_stops_its_worker() -> None:
    async def test(pool: PlanningPool) -> None:
        running = asyncio.ensure_future(pool.run(job("sleep:30"), 60.0))
        await asyncio.sleep(0.5)
        assert pool.status()["busy"] == 1
        running.cancel()
        with pytest.raises(asyncio.CancelledError):
            await running
        assert pool.status()["in_flight"] == 0
        await ready(pool, 1)
        assert pool.status()["restarts"] == 1  # the busy worker was stopped, not waited for

    with_pool(1, test)


@pytest.mark.slow  # plans until the durations are measured
def test_retry_after_follows_the_measured_plan_durations() -> None:
    async def test(pool: PlanningPool) -> None:
        for _ in range(3):
            await pool.run(job("fine"), 5.0)
        assert pool.typical_plan_s() < 0.5
        assert pool.retry_after_s() == 1  # 0.07 s jobs: not 4-31 s
        for _ in range(4):  # the median moves to the slow ones
            await pool.run(job("sleep:1.2"), 5.0)
        assert pool.typical_plan_s() >= 1.0
        first = pool.retry_after_s()
        blocked = [asyncio.ensure_future(pool.run(job("sleep:2"), 10.0)) for _ in range(3)]
        await asyncio.sleep(0.3)
        assert pool.retry_after_s() > first  # two plans ahead of the next one: twice as long
        await asyncio.gather(*blocked)

    with_pool(1, test)
