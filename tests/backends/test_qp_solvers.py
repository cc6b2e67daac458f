"""The QP backends behind eq. 7: every one gives the same minimiser, names are checked."""

from __future__ import annotations

import numpy as np
import pytest
import qpsolvers

from a2ml_tamp.backends.qp.kernel import (
    check_solver_name,
    installed_solvers,
    known_solvers,
    qp_backend,
)
from a2ml_tamp.errors import DependencyError, UnknownNameError

FAST = ("proxqp", "daqp", "osqp")


def _problems(count: int, seed: int = 0):
    """Random strictly convex QPs for which x = 0 is feasible (as in the control loop): a
    box around 0 and rows C x ≥ l with l ≤ 0."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        J = rng.normal(size=(7, 7))
        P = J.T @ J + 1e-6 * np.eye(7)
        c = 5.0 * rng.normal(size=7)
        lower, upper = -rng.uniform(0.1, 2.0, 7), rng.uniform(0.1, 2.0, 7)
        k = int(rng.integers(0, 12))
        C = rng.normal(size=(k, 7))
        l = -rng.uniform(0.0, 1.0, k)
        yield P, c, lower, upper, C, l


def _reference(P, c, lower, upper, C, l):
    rows = C.shape[0] > 0
    return qpsolvers.solve_qp(
        P,
        c,
        -C if rows else None,
        -l if rows else None,
        lb=lower,
        ub=upper,
        solver="proxqp",
        eps_abs=1e-12,
        eps_rel=0.0,
    )


@pytest.mark.parametrize("name", FAST)
def test_the_persistent_backends_find_the_same_minimiser(name):
    backend = qp_backend(name, 7, 12)
    for P, c, lower, upper, C, l in _problems(80):
        backend.box[0], backend.box[1] = lower, upper
        x = backend.solve(P, c, C if C.shape[0] else None, l if C.shape[0] else None)
        assert x is not None
        np.testing.assert_allclose(x, _reference(P, c, lower, upper, C, l), atol=1e-6)
        assert np.all(x >= lower - 1e-7) and np.all(x <= upper + 1e-7)
        if C.shape[0]:
            assert np.all(C @ x >= l - 1e-6)
    assert backend.failures == 0


def test_the_qpsolvers_path_solves_the_same_problem():
    """Any other installed solver goes through qpsolvers.solve_problem at the solver's own
    default settings; daqp (exact, an active-set method) shows the path is right. (proxqp
    and osqp at qpsolvers' defaults miss some of these optima by up to a few percent of the
    cost: why the persistent paths set tolerances of their own.)"""
    backend = qp_backend("daqp", 7, 12, persistent=False)
    for P, c, lower, upper, C, l in _problems(40):
        backend.box[0], backend.box[1] = lower, upper
        x = backend.solve(P, c, C if C.shape[0] else None, l if C.shape[0] else None)
        np.testing.assert_allclose(x, _reference(P, c, lower, upper, C, l), atol=1e-6)


def test_names_come_from_qpsolvers():
    assert set(FAST) <= set(installed_solvers())
    assert set(installed_solvers()) <= set(known_solvers())
    assert check_solver_name("daqp") == "daqp"
    with pytest.raises(UnknownNameError) as error:
        check_solver_name("no-such-solver")
    assert all(name in str(error.value) for name in installed_solvers())
    missing = sorted(set(known_solvers()) - set(installed_solvers()))
    if missing:
        with pytest.raises(DependencyError, match="installed: "):
            qp_backend(missing[0])
