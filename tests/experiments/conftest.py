"""The experiments run once per session; their tests share the results."""

from __future__ import annotations

import pytest

from experiments import fig9


@pytest.fixture(scope="session")
def fig9_coman() -> fig9.Fig9Result:
    return fig9.run("coman_right_arm")


@pytest.fixture(scope="session")
def fig9_centauro() -> fig9.Fig9Result:
    return fig9.run("centauro_right_arm")
