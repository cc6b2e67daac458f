"""The QP of eq. 7 in footnote 5's standard form, solved by a solver chosen by name.

    minimise ½ xᵀ P x + cᵀ x   subject to   lb ≤ x ≤ ub,   C x ≥ l

(P = Jᵀ WᵀW J plus a small damping, c = −Jᵀ WᵀW Vᵗ; the box holds f_min(Q), f_max(Q), the
rows C x ≥ l the collision dampers). qpsolvers decides which names exist and which are
installed (`qpsolvers.available_solvers`); an unknown name or a solver qpsolvers knows but
cannot import is refused with the list of installed ones.

A control loop solves one small QP every few milliseconds, and `qpsolvers.solve_qp` spends
≈ 40 µs per call building its Problem and the backend's arguments around a solver call of
≈ 10 µs (osqp even sets itself up again on every call, ≈ 1.4 ms). So the three solvers the
project ships get a persistent object that keeps its buffers and, where the solver offers
it, its workspace and warm start:

- ``daqp``: `daqp.solve` on preallocated bound and sense arrays (dual active set, exact);
- ``proxqp``: one `proxsuite.proxqp.dense.QP` updated in place, warm-started from the
  previous result (rows padded to a capacity that grows when more rows come), eps_abs 1e-9;
  a warm start that ends in a false verdict of infeasibility is retried from scratch;
- ``osqp``: one `osqp.OSQP` set up once with a dense sparsity pattern and updated in place,
  warm-started, at tolerances 1e-8 (its defaults, 1e-3, are far too loose here).

Any other installed qpsolvers backend goes through `qpsolvers.solve_problem` at that
solver's default settings (`qp_backend(..., persistent=False)` forces this path for any
name). `solve` returns None when the solver reports no solution. daqp reads its arrays as
C-contiguous memory: the matrices given to `solve` must be C-contiguous.
"""

from __future__ import annotations

import abc
import ctypes
import math
from typing import Any

import numpy as np
import qpsolvers
import qpsolvers.solvers

from a2ml_tamp.errors import DependencyError, UnknownNameError

INFINITY = 1e20
MAX_ITERATIONS = 1000  # ProxQP iterations (outer and inner) before a step counts as failed
"""What stands for an infinite bound in the solvers' arrays."""


def known_solvers() -> list[str]:
    """Every solver name qpsolvers knows, installed or not."""
    suffix = "_solve_problem"
    return sorted(
        name[: -len(suffix)]
        for name in dir(qpsolvers.solvers)
        if name.endswith(suffix) and not name.startswith("_")
    )


def installed_solvers() -> list[str]:
    """The solver names qpsolvers can run here."""
    return sorted(qpsolvers.available_solvers)


def check_solver_name(name: str) -> str:
    """`name` if qpsolvers can run it; UnknownNameError / DependencyError (listing the
    installed solvers) otherwise."""
    installed = installed_solvers()
    if name in installed:
        return name
    if isinstance(name, str) and name in known_solvers():
        raise DependencyError(
            f"QP solver {name!r} is known to qpsolvers but not installed here (install it, "
            f"e.g. pip install 'qpsolvers[{name}]'); installed: {', '.join(installed)}"
        )
    raise UnknownNameError("QP solver", str(name), installed)


class QpKernel(abc.ABC):
    """A persistent solver of the standard-form QP for `n` variables (see the module
    docstring). Not thread-safe: one per control loop.

    The caller writes the box [lb; ub] into `box` (2, n) before each `solve` (it is the
    solver's own storage where the solver has one, so nothing is copied); `max_rows` is the
    most rows C x ≥ l a solve will ever pass.
    """

    name: str = ""

    def __init__(self, n: int, max_rows: int) -> None:
        self.n = n
        self.max_rows = max_rows
        self.failures = 0
        self.box = np.zeros((2, n))

    @abc.abstractmethod
    def solve(
        self, P: np.ndarray, c: np.ndarray, C: np.ndarray | None = None, l: np.ndarray | None = None
    ) -> np.ndarray | None:
        """The minimiser x (n,) of ½ xᵀPx + cᵀx within `box` and C x ≥ l (an array the next
        solve may overwrite), or None when the solver reports failure. P (n×n) and c (n,)
        C-contiguous; C (k×n), l (k,) may be None or have k = 0 rows (k ≤ max_rows)."""


def qp_backend(name: str, n: int = 7, max_rows: int = 0, *, persistent: bool = True) -> QpKernel:
    """A solver by qpsolvers name ('proxqp', 'daqp', 'osqp', or any other installed
    qpsolvers backend): the persistent fast path where there is one, else (or with
    `persistent` False) `qpsolvers.solve_problem`."""
    check_solver_name(name)
    if not persistent:
        return _Generic(name, n, max_rows)
    if name == "daqp":
        return _Daqp(n, max_rows)
    if name == "proxqp":
        return _Proxqp(n, max_rows)
    if name == "osqp":
        return _Osqp(n, max_rows)
    return _Generic(name, n, max_rows)


def _rows(C: np.ndarray | None) -> int:
    return 0 if C is None else int(C.shape[0])


class _Daqp(QpKernel):
    """daqp.solve: the first n bounds are the box, the next k the rows' (two-sided) bounds."""

    name = "daqp"

    def __init__(self, n: int, max_rows: int) -> None:
        super().__init__(n, max_rows)
        import daqp

        self._solve = daqp.solve
        self._bounds = np.empty((2, n + max_rows))  # [lower; upper]
        self._bounds[1, n:] = INFINITY
        self.box = self._bounds[:, :n]
        self._sense = np.zeros(n + max_rows, dtype=ctypes.c_int)
        self._no_rows = np.zeros((0, n))
        self._views = [
            (self._bounds[1, : n + k], self._bounds[0, : n + k], self._sense[: n + k])
            for k in range(max_rows + 1)
        ]

    def solve(
        self, P: np.ndarray, c: np.ndarray, C: np.ndarray | None = None, l: np.ndarray | None = None
    ) -> np.ndarray | None:
        k = 0 if C is None else C.shape[0]
        upper, lower, sense = self._views[k]
        if C is not None and k:
            lower[self.n :] = l
            C = C if C.flags.c_contiguous else np.ascontiguousarray(C)
        else:
            C = self._no_rows
        if not (P.flags.c_contiguous and c.flags.c_contiguous):  # daqp would misread them
            P, c = np.ascontiguousarray(P), np.ascontiguousarray(c)
        x, _, exitflag, _ = self._solve(P, c, C, upper, lower, sense)
        if exitflag <= 0:
            self.failures += 1
            return None
        return x


class _Proxqp(QpKernel):
    """One proxsuite dense QP with box constraints, updated in place and warm-started; the
    rows are padded (zero rows, infinite bounds) to a capacity that grows when needed."""

    name = "proxqp"

    def __init__(self, n: int, max_rows: int) -> None:
        super().__init__(n, max_rows)
        from proxsuite import proxqp

        self._proxqp = proxqp
        self._solved = proxqp.QPSolverOutput.PROXQP_SOLVED
        self._lower, self._upper = self.box[0], self.box[1]
        self._qp = self._new(0)

    def _new(self, capacity: int) -> Any:
        proxqp = self._proxqp
        qp = proxqp.dense.QP(self.n, 0, capacity, True)
        qp.settings.eps_abs = 1e-9
        qp.settings.eps_rel = 0.0
        qp.settings.verbose = False
        # a 7-variable QP converges in tens of iterations; an infeasible one (dampers no
        # step's velocity change can meet) must be given up quickly, not after 10⁴
        qp.settings.max_iter = MAX_ITERATIONS
        qp.settings.max_iter_in = MAX_ITERATIONS
        qp.settings.initial_guess = proxqp.InitialGuess.WARM_START_WITH_PREVIOUS_RESULT
        self._capacity = capacity
        self._C = np.zeros((capacity, self.n))
        self._l = np.full(capacity, -INFINITY)
        self._u = np.full(capacity, INFINITY)
        self._used = 0
        self._ready = False
        return qp

    def solve(
        self, P: np.ndarray, c: np.ndarray, C: np.ndarray | None = None, l: np.ndarray | None = None
    ) -> np.ndarray | None:
        k = 0 if C is None else C.shape[0]
        if k > self._capacity:
            self._qp = self._new(min(max(8, 2 * self._capacity, k), max(self.max_rows, k)))
        qp = self._qp
        if self._capacity:
            if k:
                self._C[:k] = C
                self._l[:k] = l
            if self._used > k:
                self._C[k : self._used] = 0.0
                self._l[k : self._used] = -INFINITY
            self._used = k
            rows: tuple[np.ndarray | None, ...] = (self._C, self._l, self._u)
        else:
            rows = (None, None, None)
        if self._ready:
            qp.update(P, c, None, None, *rows, self._lower, self._upper)
        else:
            qp.init(P, c, None, None, *rows, self._lower, self._upper)
            self._ready = True
            self._info, self._x = qp.results.info, qp.results.x  # live views of the results
        qp.solve()
        if self._info.status != self._solved:
            # a warm start from a very different problem can end in a false verdict of
            # infeasibility: load the problem again and solve it from scratch
            settings = qp.settings
            settings.initial_guess = self._proxqp.InitialGuess.NO_INITIAL_GUESS
            qp.update(P, c, None, None, *rows, self._lower, self._upper)
            qp.solve()
            settings.initial_guess = self._proxqp.InitialGuess.WARM_START_WITH_PREVIOUS_RESULT
            if self._info.status != self._solved:
                self.failures += 1
                return None
        return self._x


class _Osqp(QpKernel):
    """OSQP on a fixed dense pattern: P's upper triangle, A = [I; C padded to max_rows],
    set up once, updated in place, warm-started, at tolerances 1e-8 (no polishing)."""

    name = "osqp"

    def __init__(self, n: int, max_rows: int) -> None:
        super().__init__(n, max_rows)
        import osqp
        import scipy.sparse as sparse

        self._osqp = osqp
        self._sparse = sparse
        upper = np.triu_indices(n)
        order = np.lexsort((upper[0], upper[1]))  # CSC order: column by column
        self._p_rows, self._p_cols = upper[0][order], upper[1][order]
        self._p_indptr = np.concatenate(([0], np.cumsum(np.bincount(self._p_cols, minlength=n))))
        rows = n + max_rows
        self._A = np.zeros((rows, n))
        self._A[:n] = np.eye(n)
        self._lower = np.full(rows, -math.inf)
        self._upper = np.full(rows, math.inf)
        self._solver: Any = None  # an osqp.OSQP (no stubs) once set up
        self._used = 0

    def _setup(self, P: np.ndarray, c: np.ndarray) -> None:
        n, sparse = self.n, self._sparse
        rows = self._A.shape[0]
        # every entry of the patterns is stored, zeros included, so that updates keep them
        p_matrix = sparse.csc_matrix(
            (P[self._p_rows, self._p_cols], self._p_rows, self._p_indptr), shape=(n, n)
        )
        a_matrix = sparse.csc_matrix(
            (self._A.T.reshape(-1), np.tile(np.arange(rows), n), np.arange(0, rows * n + 1, rows)),
            shape=(rows, n),
        )
        solver = self._osqp.OSQP()
        solver.setup(
            P=p_matrix,
            q=c,
            A=a_matrix,
            l=self._lower,
            u=self._upper,
            eps_abs=1e-8,
            eps_rel=1e-8,
            polishing=False,
            warm_starting=True,
            verbose=False,
            max_iter=20000,
        )
        self._solver = solver

    def solve(
        self, P: np.ndarray, c: np.ndarray, C: np.ndarray | None = None, l: np.ndarray | None = None
    ) -> np.ndarray | None:
        n, k = self.n, _rows(C)
        if k:
            self._A[n : n + k] = C
            self._lower[n : n + k] = l
        if self._used > k:
            self._A[n + k : n + self._used] = 0.0
            self._lower[n + k : n + self._used] = -math.inf
        self._used = k
        self._lower[:n], self._upper[:n] = self.box
        if self._solver is None:
            self._setup(P, c)
        solver = self._solver
        solver.update(
            q=c,
            l=self._lower,
            u=self._upper,
            Px=P[self._p_rows, self._p_cols],
            Ax=self._A.T.reshape(-1),
        )
        result = solver.solve(raise_error=False)
        if result.info.status_val != self._osqp.SolverStatus.OSQP_SOLVED:
            self.failures += 1
            return None
        return result.x


class _Generic(QpKernel):
    """Any other qpsolvers backend, through `qpsolvers.solve_problem`."""

    def __init__(self, name: str, n: int, max_rows: int) -> None:
        super().__init__(n, max_rows)
        self.name = name

    def solve(
        self, P: np.ndarray, c: np.ndarray, C: np.ndarray | None = None, l: np.ndarray | None = None
    ) -> np.ndarray | None:
        k = _rows(C)
        G, h = (-np.asarray(C), -np.asarray(l)) if k else (None, None)
        problem = qpsolvers.Problem(P, c, G, h, lb=self.box[0].copy(), ub=self.box[1].copy())
        solution = qpsolvers.solve_problem(problem, solver=self.name)
        if not solution.found or solution.x is None:
            self.failures += 1
            return None
        return np.asarray(solution.x, dtype=float)
