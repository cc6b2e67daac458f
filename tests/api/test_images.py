"""The image and the compose file, checked by reading (Docker does not run in the tests; the
processes they start are the ones the cluster tests run): what goes into the build context,
the pinned dependencies, and the services' persistence, scaling, health and publishing."""

from __future__ import annotations

import re
from importlib import metadata
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]


def test_the_build_context_leaves_out_the_venv_and_git() -> None:
    ignored = (ROOT / ".dockerignore").read_text().split()
    assert {".git", ".venv", "tests"} <= set(ignored)
    copied = re.findall(r"^COPY (.+?) \S+$", (ROOT / "Dockerfile").read_text(), re.MULTILINE)
    for sources in copied:
        for source in sources.split():
            assert source not in ignored, source


def test_the_image_installs_pinned_versions_of_what_runs() -> None:
    dockerfile = (ROOT / "Dockerfile").read_text()
    assert "--constraint constraints.txt '.[cluster]'" in dockerfile
    pins = dict(
        line.split("==")
        for line in (ROOT / "constraints.txt").read_text().splitlines()
        if "==" in line
    )
    for runtime in ("fastapi", "fastapi-offline", "uvicorn", "celery", "redis", "pin", "numpy"):
        assert runtime in pins, runtime
    for tool in ("pytest", "ruff", "hypothesis", "schemathesis"):
        assert tool not in pins, tool  # the dev extra stays out of the image
    assert pins["celery"] == metadata.version("celery")  # frozen from this environment


def test_the_compose_file_persists_scales_checks_and_publishes_locally() -> None:
    compose = yaml.safe_load((ROOT / "docker-compose.yml").read_text())
    services = compose["services"]
    assert set(services) == {"redis", "api", "worker"}
    redis = services["redis"]
    assert "--appendonly" in redis["command"] and "yes" in redis["command"]
    assert any(volume.endswith(":/data") for volume in redis["volumes"])
    assert "redis-data" in compose["volumes"]
    for name in ("api", "worker"):
        service = services[name]
        assert service["environment"]["A2ML_TAMP_BROKER_URL"] == "redis://redis:6379/0"
        assert service["depends_on"]["redis"]["condition"] == "service_healthy"
        assert service["restart"] == "unless-stopped" and service["init"] is True
        assert "kill 1" in service["healthcheck"]["test"][1]  # unhealthy: ended, restarted
    assert services["worker"]["command"][:2] == ["a2ml-tamp", "worker"]
    assert "ports" not in services["worker"]  # scaled freely: `--scale worker=4`
    assert all(port.startswith("127.0.0.1:") for port in services["api"]["ports"])
    assert "--destination" in services["worker"]["healthcheck"]["test"][1]
