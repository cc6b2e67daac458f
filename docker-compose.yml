# The a2ml-tamp HTTP service: `docker compose up --build`, then http://localhost:8000/docs.
# Bounds and pool sizes are A2ML_TAMP_* variables (api/settings.py).
services:
  a2ml-tamp:
    build: .
    image: a2ml-tamp:latest
    init: true # PID 1 reaps what a stopped planning worker leaves behind
    ports:
      - "127.0.0.1:8000:8000" # this host only; "8000:8000" to serve the network (no auth!)
    command: ["a2ml-tamp", "serve", "--host", "0.0.0.0", "--port", "8000", "--workers", "2"]
    environment:
      A2ML_TAMP_MAX_CONCURRENT_PLANS: "8" # running or waiting; beyond: 503 + Retry-After
      A2ML_TAMP_MAX_TIMEOUT_S: "300" # the largest budget a request may ask [s]
      A2ML_TAMP_MAX_BODY_BYTES: "1000000" # beyond: 413
    healthcheck:
      test:
        - CMD
        - python
        - -c
        - "import json, sys, urllib.request; sys.exit(json.load(urllib.request.urlopen('http://127.0.0.1:8000/health', timeout=4))['status'] != 'ok')"
      interval: 30s
      timeout: 5s
      start_period: 60s
      retries: 3
    stop_grace_period: 15s # in-flight plans finish (10 s), then the workers are stopped
    restart: unless-stopped
