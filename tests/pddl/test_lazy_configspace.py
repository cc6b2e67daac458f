"""The ConfigSpace stand-in: reading PDDL skips scipy.stats, configuration spaces still work.

Each check runs in a fresh interpreter: whether a module is imported is process state.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest


def _run(code: str) -> str:
    """Run `code` in a fresh Python and return its stdout (fails the test on an error)."""
    done = subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


@pytest.mark.slow
def test_reading_pddl_does_not_import_scipy_stats() -> None:
    out = _run(
        """
        import sys
        from pathlib import Path
        from a2ml_tamp.pddl.reader import read_problem
        domain = Path("domains/push_box/domain.pddl").read_text()
        problem = Path("problems/push_box/one_box.pddl").read_text()
        read_problem(domain, problem, "one_box.pddl")
        print("scipy.stats" in sys.modules, "ConfigSpace.configuration_space" in sys.modules)
        """
    )
    assert out == "False False"


@pytest.mark.slow
@pytest.mark.parametrize(
    "use",
    [
        # what unified-planning itself does with it
        "space = Engine.get_configuration_space(); print(isinstance(space, ConfigurationSpace))",
        # a user's own use after the reader: attribute, submodule import, find_spec
        "import ConfigSpace; print(isinstance(ConfigSpace.Float('x', (0.0, 1.0)), "
        "ConfigSpace.hyperparameters.Hyperparameter))",
        "import ConfigSpace.hyperparameters as h; print(h.UniformFloatHyperparameter.__name__ "
        "== 'UniformFloatHyperparameter')",
        "import importlib.util; print(importlib.util.find_spec('ConfigSpace') is not None)",
    ],
)
def test_configuration_spaces_still_work(use: str) -> None:
    out = _run(
        f"""
        from pathlib import Path
        from a2ml_tamp.pddl.reader import read_problem
        domain = Path("domains/push_box/domain.pddl").read_text()
        problem = Path("problems/push_box/one_box.pddl").read_text()
        read_problem(domain, problem, "one_box.pddl")
        from ConfigSpace import ConfigurationSpace
        from unified_planning.engines.engine import Engine
        {use}
        """
    )
    assert out == "True"
