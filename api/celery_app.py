"""The Celery side of the service: the app, its one task (`a2ml_tamp.plan`), and
`a2ml-tamp worker`.

    A2ML_TAMP_BROKER_URL=redis://127.0.0.1:6379/0 a2ml-tamp worker --concurrency 2

Celery does the queueing, with the settings that lose no job (the Celery docs' "Tasks"
and "Workers" guides): a job is acknowledged only when it ended (`task_acks_late`), a job
whose worker process died is put back (`task_reject_on_worker_lost`), a worker takes one job
at a time (`worker_prefetch_multiplier=1`), and the broker's visibility timeout (after which
Redis hands an unacknowledged job to another worker: the whole worker machine vanished) is
longer than the largest budget. Each job carries time limits from its own budget: a soft
one a little after it (the task answers `timeout`), a hard one 5 s later (Celery kills the
process). Records, events and results live in Redis for `result_ttl_s` (redis_jobs.py); the
task ends a job once, whatever was redelivered. A cancelled job's process is stopped with
SIGTERM (billiard raises SystemExit in the task), on which the task kills what it started
(the symbolic planner runs in a session of its own), as it does at the soft time limit.
"""

from __future__ import annotations

import logging
import os
import sys
import time
from typing import TYPE_CHECKING, Any

from celery import Celery, signals
from celery.exceptions import SoftTimeLimitExceeded

from a2ml_tamp.api.settings import Settings, get_settings

if TYPE_CHECKING:  # for the annotations; the functions import them where they run
    from a2ml_tamp.api.inputs import PlanJob
    from a2ml_tamp.api.jobs import JobRecord
    from a2ml_tamp.api.redis_jobs import SyncJobs

log = logging.getLogger("a2ml_tamp.api")

TASK_NAME = "a2ml_tamp.plan"
SOFT_LIMIT_MARGIN_S = 2.0
HARD_LIMIT_MARGIN_S = 5.0


def make_celery(settings: Settings) -> Celery:
    """The Celery app for `settings.broker_url` (module docstring)."""
    from a2ml_tamp.api.redis_jobs import QUEUE

    if not settings.broker_url:
        raise ValueError("the Celery engine needs A2ML_TAMP_BROKER_URL (redis://host:port/db)")
    celery = Celery("a2ml_tamp", broker=settings.broker_url, set_as_current=False)
    visibility = settings.redelivery_after_s
    celery.conf.update(
        task_default_queue=QUEUE,
        task_serializer="json",
        accept_content=["json"],
        task_ignore_result=True,  # the job's record holds its result (redis_jobs.py)
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        task_acks_on_failure_or_timeout=True,
        worker_prefetch_multiplier=1,
        worker_cancel_long_running_tasks_on_connection_loss=True,
        worker_proc_alive_timeout=120.0,  # a process imports the planning stack first
        worker_hijack_root_logger=False,
        # a process that grew to most of its address-space cap is replaced after its job
        worker_max_memory_per_child=(settings.worker_memory_mb * 1024 * 3) // 4 or None,
        broker_connection_retry_on_startup=True,
        broker_transport_options={
            "visibility_timeout": visibility,
            # look for jobs of vanished workers often enough to honour a short timeout
            "unacked_restore_interval": max(1.0, min(10.0, visibility / 10)),
            "unacked_restore_throttle": 1,
        },
    )
    celery.conf.a2ml_settings = settings
    celery.task(name=TASK_NAME, bind=True)(plan_task)
    return celery


def time_limits(budget_s: float, settings: Settings) -> tuple[float, float]:
    """(soft, hard) time limits of a job of `budget_s` seconds: the planner answers
    `timeout` at its budget by itself; the limits catch what does not (native code)."""
    soft = budget_s + settings.kill_grace_s + SOFT_LIMIT_MARGIN_S
    return soft, soft + HARD_LIMIT_MARGIN_S


def _store(settings: Settings) -> Any:
    from a2ml_tamp.api.redis_jobs import SyncJobs

    return SyncJobs(str(settings.broker_url), settings.result_ttl_s)


def plan_task(
    task: Any, job_id: str, job_data: dict[str, Any], deadline: float | None
) -> dict[str, Any]:
    """Run one plan job (see the module docstring); `deadline` (epoch seconds) bounds the
    queue and the plan together (POST /plan), None gives the plan its whole budget."""
    from a2ml_tamp.api.inputs import PlanJob
    from a2ml_tamp.api.timeout_result import timeout_result

    settings: Settings = task.app.conf.a2ml_settings
    store = _store(settings)
    record = store.get(job_id)
    if record is None or record.finished or store.is_done(job_id):
        return {"skipped": True}  # expired, cancelled, or ended by an earlier delivery
    worker = f"{task.request.hostname} pid {os.getpid()}"
    record = record.started(worker)
    store.put(record)
    store.emit(job_id, {"type": "started", "worker": worker, "attempt": record.attempts})
    job = PlanJob.from_data(job_data)
    started = time.time()
    budget = job.timeout_s if deadline is None else min(job.timeout_s, deadline - started)
    result: dict[str, Any] | None = None
    error: dict[str, Any] | None = None
    if budget <= 0.05:
        message = (
            f"the time budget of {job.timeout_s:g} s ran out while the plan waited in the "
            "queue for a worker"
        )
        result = timeout_result(job, message, time.time() - record.created_at)
    else:
        result, error = _run_plan(job, budget, store, job_id, started)
    ended = record.ended(result, error)
    _finish(store, ended, result, error, started)
    return {"status": ended.state}


def _run_plan(
    job: PlanJob, budget: float, store: SyncJobs, job_id: str, started: float
) -> tuple[dict[str, Any] | None, dict[str, Any] | None]:
    """The plan run within `budget` seconds, its events sent to the store: (result, None),
    or (None, the error body); the soft time limit gives a timeout result."""
    from a2ml_tamp.api.errors import job_error_body
    from a2ml_tamp.api.planning import worker_error
    from a2ml_tamp.api.timeout_result import timeout_result
    from a2ml_tamp.api.worker import run_job

    try:
        try:
            answer = run_job(
                job.message(budget),
                lambda event: store.emit(job_id, event),
                passthrough=(SoftTimeLimitExceeded,),
            )
        except BaseException:  # the soft limit, or SIGTERM (revoked: billiard's SystemExit)
            _kill_what_it_started()
            raise
    except SoftTimeLimitExceeded:
        message = (
            f"the time budget of {job.timeout_s:g} s ran out; the plan was stopped at the deadline"
        )
        answer = {"ok": True, "result": timeout_result(job, message, time.time() - started)}
    if answer["ok"]:
        return answer["result"], None
    return None, job_error_body(worker_error(answer.get("error") or {}))


def _finish(
    store: SyncJobs,
    ended: JobRecord,
    result: dict[str, Any] | None,
    error: dict[str, Any] | None,
    started: float,
) -> None:
    """The job's record and its last event stored; retried while the soft time limit
    strikes (finishing is idempotent)."""
    event = (
        {"type": "done", "status": (result or {}).get("status")}
        if error is None
        else {"type": "failed", "error": error.get("error")}
    )
    for _ in range(3):  # the soft time limit may strike here too; finishing is idempotent
        try:
            store.finish(ended, event, time.time() - started)
            break
        except SoftTimeLimitExceeded:
            continue


@signals.worker_init.connect
def _import_the_stack(**_: Any) -> None:
    """In the worker's main process, before it forks: the imports its processes share."""
    from a2ml_tamp.arm import load_arm, robot_names

    for name in robot_names():
        load_arm(name)
    import a2ml_tamp.api.timeout_result  # noqa: F401  (and the plan result writer)


@signals.worker_process_init.connect
def _warm_and_cap(**_: Any) -> None:
    """In each worker process: a tiny plan (the planner's own start), then the memory cap."""
    from a2ml_tamp.api.worker import limit_memory, warm_up

    warm_up()
    limit_memory(get_settings().worker_memory_mb)


def _kill_what_it_started() -> None:
    """Kill every process this one started (the symbolic planner runs in a session of its
    own, so no signal to this process reaches it); the next job starts a fresh planner."""
    from a2ml_tamp.api.process_tree import descendants, kill_tree

    for child in descendants(os.getpid()):
        kill_tree(child)


def run_worker(
    broker: str | None, concurrency: int, hostname: str | None, loglevel: str = "INFO"
) -> int:
    """`a2ml-tamp worker`: a Celery worker of `concurrency` planning processes."""
    try:
        settings = get_settings()
        if broker:
            os.environ["A2ML_TAMP_BROKER_URL"] = broker
            settings = settings.model_copy(update={"broker_url": broker})
        settings.check_engine()
        celery = make_celery(settings)
    except ValueError as error:
        sys.stderr.write(f"a2ml-tamp worker: {error}\n")
        return 2
    if not 1 <= concurrency <= 256:
        sys.stderr.write(f"a2ml-tamp worker: --concurrency must be 1..256, got {concurrency}\n")
        return 2
    name = hostname or "a2ml-tamp@%h"  # Celery writes the host's name for %h
    celery.worker_main(
        [
            "worker",
            "--pool=prefork",
            f"--concurrency={concurrency}",
            f"--hostname={name}",
            f"--loglevel={loglevel}",
            "--without-gossip",
            "--without-mingle",
        ]
    )
    return 0
