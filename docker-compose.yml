# The a2ml-tamp service at scale: `docker compose up --build --scale worker=4`, then
# http://localhost:8000/docs. Redis holds the queue, the jobs and their results (append-only,
# on a volume: a restart loses nothing); the API is stateless (as many replicas as wanted);
# each worker container plans one job per process. Bounds are A2ML_TAMP_* variables
# (api/settings.py). Only this host reaches the API ("127.0.0.1:"); there is no auth.
x-a2ml-tamp: &a2ml-tamp
  build: .
  image: a2ml-tamp:latest
  init: true # PID 1 reaps what a stopped planning process leaves behind
  restart: unless-stopped
  depends_on:
    redis:
      condition: service_healthy
  environment: &environment
    A2ML_TAMP_BROKER_URL: "redis://redis:6379/0"
    A2ML_TAMP_MAX_TIMEOUT_S: "300" # the largest budget a request may ask [s]
    A2ML_TAMP_RESULT_TTL_S: "604800" # jobs and results kept a week
    A2ML_TAMP_WORKER_MEMORY_MB: "4096" # address space per planning process
    A2ML_TAMP_MAX_BODY_BYTES: "1000000" # beyond: 413

services:
  redis:
    image: redis:7-alpine
    command: ["redis-server", "--appendonly", "yes", "--appendfsync", "everysec"]
    volumes:
      - redis-data:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 10s
      timeout: 3s
      retries: 5
    restart: unless-stopped

  api:
    <<: *a2ml-tamp
    command: ["a2ml-tamp", "serve", "--host", "0.0.0.0", "--port", "8000"]
    deploy:
      replicas: 1 # stateless: raise it behind a load balancer (then publish no fixed port)
    ports:
      - "127.0.0.1:8000:8000" # this host only; "8000:8000" to serve the network (no auth!)
    healthcheck:
      # "ok" while the API answers and Redis does. Compose itself does not restart an
      # unhealthy container, so a failing check ends it (kill 1: its init) and
      # `restart: unless-stopped` starts it afresh.
      test:
        - CMD-SHELL
        - "python -c \"import json, sys, urllib.request; sys.exit(json.load(urllib.request.urlopen('http://127.0.0.1:8000/health', timeout=4))['status'] != 'ok')\" || (kill 1; exit 1)"
      interval: 30s
      timeout: 5s
      start_period: 30s
      retries: 3
    stop_grace_period: 15s

  worker:
    <<: *a2ml-tamp
    # one planning process per core of the container; `--scale worker=4` for four of them
    command: ["a2ml-tamp", "worker", "--concurrency", "2"]
    healthcheck:
      # the worker answers Celery's ping (remote control); if not, it is ended and restarted
      test:
        - CMD-SHELL
        - "celery --broker \"$$A2ML_TAMP_BROKER_URL\" inspect ping --timeout 10 --destination \"a2ml-tamp@$$(hostname)\" | grep -q pong || (kill 1; exit 1)"
      interval: 60s
      timeout: 20s
      start_period: 120s
      retries: 3
    # a job is acknowledged when it ends: one cut short by a stop is redelivered, not lost
    stop_grace_period: 5m

volumes:
  redis-data:
