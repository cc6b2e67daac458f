"""Tests that need a system program (Chromium, redis-server): one rule for all of them.

On a developer's machine without the program, such a test SKIPS, saying what is missing and
the command that installs it; where the environment variable CI is set, a missing program is
a FAILURE (CI must run every test: .ci/run installs them).
"""

from __future__ import annotations

import os
import shutil

import pytest

INSTALL = {
    "chromium": "apt-get install -y chromium",
    "redis-server": "apt-get install -y redis-server",
}
ALTERNATIVES = {"chromium": ("chromium", "chromium-browser")}


def require_program(name: str) -> str:
    """The path of program `name`; else skip the test (fail it when $CI is set)."""
    for candidate in ALTERNATIVES.get(name, (name,)):
        path = shutil.which(candidate)
        if path is not None:
            return path
    reason = f"{name} is not installed; install it with `{INSTALL.get(name, name)}`"
    if os.environ.get("CI"):
        pytest.fail(f"{reason} (CI is set: this test must run)")
    pytest.skip(reason)
