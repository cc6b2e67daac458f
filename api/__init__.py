"""The HTTP service of a2ml-tamp (installed as `a2ml_tamp.api`; the app is `main.app`).

Modules: main (the app), server (`a2ml-tamp serve`), routes_* (one router per resource),
schemas (request/response bodies), deps (dependencies), settings, inputs (what a request may
name), planning (request → result), pool (the planning processes) and worker (one of them),
process_tree (stopping one with all it started), timeout_result, plan_store, body_limit,
errors (every failure as JSON).
"""
