# The a2ml-tamp HTTP service: `docker build -t a2ml-tamp . && docker run --init -p 8000:8000 a2ml-tamp`
# (or `docker compose up`, which also runs Redis and Celery workers). POST /plan, POST /jobs,
# GET /docs; settings by A2ML_TAMP_* variables (api/settings.py), e.g.
# -e A2ML_TAMP_MAX_TIMEOUT_S=120. The same image runs `a2ml-tamp worker` (compose.yml).
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1

# Only what the package is built from (the shipped robots, domains and problems install as
# package data; see pyproject.toml); .dockerignore keeps .venv and .git out of the context.
# Every dependency at the version constraints.txt pins (docker/freeze_constraints.py), so an
# image built later is the same image.
WORKDIR /build
COPY pyproject.toml README.md constraints.txt ./
COPY a2ml_tamp ./a2ml_tamp
COPY api ./api
COPY robots ./robots
COPY domains ./domains
COPY problems ./problems
RUN pip install --constraint constraints.txt '.[cluster]' && rm -rf /build

# Run as a user of its own, from a folder that is not the source tree.
RUN useradd --create-home --uid 10001 planner
USER planner
WORKDIR /home/planner

EXPOSE 8000
# Healthy while /health says "ok": the server answers and a planning worker is up (they warm
# up in the start period; a worker being replaced after a stopped plan is a passing blip).
HEALTHCHECK --interval=30s --timeout=5s --start-period=60s --retries=3 \
    CMD ["python", "-c", "import json, sys, urllib.request; sys.exit(json.load(urllib.request.urlopen('http://127.0.0.1:8000/health', timeout=4))['status'] != 'ok')"]

# --workers: planning processes (one uvicorn event loop above them); 0.0.0.0 inside the
# container only, published as the compose file or `docker run -p` says.
CMD ["a2ml-tamp", "serve", "--host", "0.0.0.0", "--port", "8000", "--workers", "2"]
