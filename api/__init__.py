"""The HTTP service of a2ml-tamp (installed as `a2ml_tamp.api`; the app is `main.app`).

Modules: main (the app), server (`a2ml-tamp serve`), http_protocol (JSON 400s), routes_* (one
router per resource), schemas (request/response bodies), deps (dependencies), settings,
inputs (what a request may name), json_depth, jobs (the job record and the engine interface),
engine_embedded (the in-process pool: pool, worker, process_tree) and engine_celery (Celery
workers: celery_app, redis_jobs), planning (a worker's answer to a job's end), timeout_result,
body_limit, errors (every failure as JSON).
"""
