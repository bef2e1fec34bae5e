"""Linear solvers for the pressure equation ``A p = b`` (A symmetric positive definite, CSR).

All solvers share one call, ``solver.solve(rowptr, cols, vals, b, x0) -> SolveResult`` and stop on the
relative residual ``||b - A x||_2 <= tol ||b||_2`` (``direct``: ``<= max(tol, 1e-8)``):

- ``jacobi_pcg``: the paper's conjugate gradients with diagonal (Jacobi) preconditioning, in numba,
  warm-started from the previous pressure (Saad 2003, Iterative Methods, algorithm 9.1).
- ``amg_pcg``: conjugate gradients preconditioned by one smoothed-aggregation AMG V-cycle (hierarchy
  from pyamg, with its spectral radius estimates and the coarse inverse in numba so that it is the
  same bits on every CPU; cycle and CG loop in numba), warm-started likewise.
- ``direct``: scipy's sparse LU (``splu``), for reference.
"""
import contextlib
from dataclasses import dataclass

import numba
import numpy as np
import scipy.sparse
import scipy.sparse.linalg

from .jit import columns, njit, ordered_dot, parallel_njit, unsigned


@dataclass
class SolveResult:
    x: np.ndarray
    iterations: int
    residual: float  # final relative residual ||b - A x|| / ||b||
    converged: bool


@parallel_njit
def _matvec(rowptr, cols, vals, x, out):
    """``out = A x`` for CSR ``A``, two rows side by side, row pairs in parallel.

    A row's sum is one chain of dependent additions (36 terms on average in a pressure matrix), so
    summed alone it waits on the adder's latency; the two chains of a pair interleave. Each row keeps
    its own order of summation, so the result is the same bits as one row at a time (7,820 rows,
    285,292 entries, one thread: 237 -> 194 us; Jacobi-PCG's solve 70 -> 58 ms,
    docs/speed.md).
    """
    n = rowptr.size - 1
    for pair in numba.prange((n + 1) // 2):
        r = 2 * pair
        a, b = rowptr[r], rowptr[r + 1]
        e = rowptr[r + 2] if r + 1 < n else b  # an odd last row pairs with an empty one
        m = min(b - a, e - b)
        s0 = 0.0
        s1 = 0.0
        for j in range(m):
            s0 += vals[a + j] * x[cols[a + j]]
            s1 += vals[b + j] * x[cols[b + j]]
        for k in range(a + m, b):
            s0 += vals[k] * x[cols[k]]
        for k in range(b + m, e):
            s1 += vals[k] * x[cols[k]]
        out[r] = s0
        if r + 1 < n:
            out[r + 1] = s1


@njit
def jacobi_pcg(rowptr, cols, vals, b, x, tol, max_iter):
    """Jacobi-preconditioned CG, in place on ``x``; returns ``(iterations, relative residual)``.

    The diagonal is the first entry of each row (see :func:`solver.ppe.assemble`). The loop stops on the
    recurred residual; the true residual ``||b - A x|| / ||b||`` is then computed (one product more) and
    returned, and should round-off have let it drift above ``tol``, CG restarts from ``x``, as
    :func:`amg_pcg` does.
    """
    n = b.size
    bnorm = np.sqrt(ordered_dot(b, b))
    if bnorm == 0.0:
        x[:] = 0.0
        return 0, 0.0
    inv_diag = np.empty(n)
    for r in range(n):
        inv_diag[r] = 1.0 / vals[rowptr[r]]
    r_vec = np.empty(n)
    z = np.empty(n)
    d = np.empty(n)
    q = np.empty(n)
    it = 0
    while True:
        _matvec(rowptr, cols, vals, x, r_vec)
        for k in range(n):
            r_vec[k] = b[k] - r_vec[k]
        res = np.sqrt(ordered_dot(r_vec, r_vec)) / bnorm
        if res <= tol or it >= max_iter or not np.isfinite(res):
            return it, res
        for k in range(n):
            z[k] = r_vec[k] * inv_diag[k]
            d[k] = z[k]
        rz = ordered_dot(r_vec, z)
        while res > tol and it < max_iter:
            _matvec(rowptr, cols, vals, d, q)
            step = rz / ordered_dot(d, q)
            for k in range(n):
                x[k] += step * d[k]
                r_vec[k] -= step * q[k]
                z[k] = r_vec[k] * inv_diag[k]
            rz_new = ordered_dot(r_vec, z)
            beta = rz_new / rz
            rz = rz_new
            for k in range(n):
                d[k] = z[k] + beta * d[k]
            res = np.sqrt(ordered_dot(r_vec, r_vec)) / bnorm
            it += 1


class JacobiPCG:
    """The paper's solver: CG with diagonal scaling (numba)."""

    name = "jacobi_pcg"
    checkpointed = ()  # attributes a checkpoint must keep for a resumed run to match (solver.checkpoint)

    def __init__(self, tol, max_iter):
        self.tol, self.max_iter = tol, max_iter

    def solve(self, rowptr, cols, vals, b, x0):
        x = x0.copy()
        it, res = jacobi_pcg(unsigned(rowptr), columns(cols), vals, b, x, self.tol, self.max_iter)
        return SolveResult(x, int(it), float(res), bool(res <= self.tol))


def _csr(rowptr, cols, vals, n_cols=None):
    n = rowptr.size - 1
    return scipy.sparse.csr_matrix((vals, cols, rowptr), shape=(n, n if n_cols is None else n_cols))


def _relative_residual(matrix, x, b):
    bnorm = np.linalg.norm(b)
    return float(np.linalg.norm(b - matrix @ x) / bnorm) if bnorm > 0 else 0.0


@njit
def _diagonal(ptr, cols, vals, out):
    for r in range(ptr.size - 1):
        out[r] = 0.0
        for k in range(ptr[r], ptr[r + 1]):
            if cols[k] == r:
                out[r] = vals[k]
                break


def block_bounds(n, blocks):
    """``blocks + 1`` row bounds splitting ``n`` rows into contiguous blocks of nearly equal size."""
    return np.linspace(0, n, max(1, min(blocks, n)) + 1).round().astype(np.int64)


@njit
def block_crossing(ptr, cols, bounds):
    """For each row, whether any of its entries lies outside its own block's columns.

    Rows ``bounds[k]:bounds[k + 1]`` form block ``k``; the entries of a row need not be sorted.
    """
    crossing = np.zeros(ptr.size - 1, np.bool_)
    for blk in range(bounds.size - 1):
        lo, hi = bounds[blk], bounds[blk + 1]
        for r in range(lo, hi):
            for k in range(ptr[r], ptr[r + 1]):
                if cols[k] < lo or cols[k] >= hi:
                    crossing[r] = True
                    break
    return crossing


@parallel_njit
def _gauss_seidel(ptr, cols, vals, diag, x, b, x_start, bounds, crossing, forward):
    """One hybrid Gauss-Seidel sweep on ``A x = b`` in place: Gauss-Seidel inside each block of rows
    ``bounds[k]:bounds[k + 1]`` (rows in increasing order if ``forward``, else decreasing), Jacobi between
    blocks, which see each other's ``x`` as it was at the start of the sweep (``x_start``, overwritten;
    ``crossing`` from :func:`block_crossing`).

    The blocks run in parallel, one thread each (hypre's hybrid Gauss-Seidel; Henson & Yang 2002,
    Appl. Numer. Math. 41, 155-177, doi:10.1016/S0168-9274(01)00115-5). The backward sweep is the
    adjoint of the forward one with the same blocks; with one block this is plain Gauss-Seidel. The
    result depends on the blocks, never on the number of threads that runs them.
    """
    if bounds.size > 2:  # one block reads no other block's x
        x_start[:] = x
    for blk in numba.prange(bounds.size - 1):
        lo, hi = bounds[blk], bounds[blk + 1]
        for s in range(hi - lo):
            r = lo + s if forward else hi - 1 - s
            acc = b[r]
            if crossing[r]:
                for k in range(ptr[r], ptr[r + 1]):
                    c = cols[k]
                    acc -= vals[k] * (x[c] if lo <= c < hi else x_start[c])
            else:
                for k in range(ptr[r], ptr[r + 1]):
                    acc -= vals[k] * x[cols[k]]
            x[r] += acc / diag[r]


@parallel_njit
def _residual(ptr, cols, vals, x, b, out):
    for r in numba.prange(ptr.size - 1):
        s = b[r]
        for k in range(ptr[r], ptr[r + 1]):
            s -= vals[k] * x[cols[k]]
        out[r] = s


@parallel_njit
def _add_product(ptr, cols, vals, x, out):
    """``out += A x`` for CSR ``A``, rows in parallel."""
    for r in numba.prange(ptr.size - 1):
        s = 0.0
        for k in range(ptr[r], ptr[r + 1]):
            s += vals[k] * x[cols[k]]
        out[r] += s


@njit
def _vcycle(a_ptr, a_cols, a_vals, diag, bounds, crossing, p_ptr, p_cols, p_vals,
            r_ptr, r_cols, r_vals, coarse_inverse, xs, bs, rs, symmetric):
    """``xs[0] = M bs[0]``: one V-cycle from a zero start, level 0 the finest.

    Level ``l`` (vectors ``xs[l]``, ``bs[l]``, and ``rs[l]`` for the residual and the smoother's scratch)
    has the matrix ``A_l`` (CSR ``a_*[l]``, diagonal ``diag[l]``, smoother blocks ``bounds[l]`` and
    ``crossing[l]``), the prolongation ``P_l`` to it from level ``l + 1`` (CSR ``p_*[l]``) and the
    restriction ``R_l = P_l^T`` (CSR ``r_*[l]``). The coarsest level has no matrix
    here: it is solved with the dense ``coarse_inverse``. Going down, a forward (hybrid) Gauss-Seidel
    sweep (then a backward one if ``symmetric``); going up, the adjoint smoother: (a forward sweep if
    ``symmetric``, then) a backward one. With ``R = P^T``, adjoint smoothers and an exact symmetric
    coarse solve, ``M`` is symmetric positive definite, as CG needs (Briggs, Henson & McCormick 2000,
    A Multigrid Tutorial, 2nd ed., SIAM; Saad 2003, chapter 13). Every loop over rows runs in parallel
    and none sums across threads, so ``M`` depends on the blocks only, not on the threads.
    """
    last = len(xs) - 1
    for lvl in range(last):
        x, b, r = xs[lvl], bs[lvl], rs[lvl]
        ptr, cols, vals = a_ptr[lvl], a_cols[lvl], a_vals[lvl]
        x[:] = 0.0
        blocks = bounds[lvl], crossing[lvl]
        _gauss_seidel(ptr, cols, vals, diag[lvl], x, b, r, *blocks, True)
        if symmetric:
            _gauss_seidel(ptr, cols, vals, diag[lvl], x, b, r, *blocks, False)
        _residual(ptr, cols, vals, x, b, r)
        coarse = bs[lvl + 1]
        coarse[:] = 0.0
        _add_product(r_ptr[lvl], r_cols[lvl], r_vals[lvl], r, coarse)
    b, x = bs[last], xs[last]
    for i in range(x.size):
        s = 0.0
        for j in range(x.size):
            s += coarse_inverse[i, j] * b[j]
        x[i] = s
    for lvl in range(last - 1, -1, -1):
        x, b = xs[lvl], bs[lvl]
        _add_product(p_ptr[lvl], p_cols[lvl], p_vals[lvl], xs[lvl + 1], x)
        ptr, cols, vals = a_ptr[lvl], a_cols[lvl], a_vals[lvl]
        blocks = bounds[lvl], crossing[lvl]
        if symmetric:
            _gauss_seidel(ptr, cols, vals, diag[lvl], x, b, rs[lvl], *blocks, True)
        _gauss_seidel(ptr, cols, vals, diag[lvl], x, b, rs[lvl], *blocks, False)


@njit
def amg_pcg(a_ptr, a_cols, a_vals, diag, bounds, crossing, p_ptr, p_cols, p_vals,
            r_ptr, r_cols, r_vals, coarse_inverse, xs, bs, rs, symmetric, b, x, tol, max_iter):
    """CG preconditioned by :func:`_vcycle`, in place on ``x``; returns ``(iterations, relative residual)``.

    Saad 2003, algorithm 9.1, on the finest level's matrix; ``bs[0]`` and ``xs[0]`` carry the
    preconditioner's input and output. The loop stops on the recurred residual; the true residual
    ``||b - A x|| / ||b||`` is then computed and, should round-off have let it drift above ``tol``, CG
    restarts from ``x``.
    """
    ptr, cols, vals = a_ptr[0], a_cols[0], a_vals[0]
    n = b.size
    bnorm = np.sqrt(ordered_dot(b, b))
    if bnorm == 0.0:
        x[:] = 0.0
        return 0, 0.0
    r = bs[0]
    z = xs[0]
    d = np.empty(n)
    q = np.empty(n)
    it = 0
    while True:
        _matvec(ptr, cols, vals, x, q)
        for k in range(n):
            r[k] = b[k] - q[k]
        res = np.sqrt(ordered_dot(r, r)) / bnorm
        if res <= tol or it >= max_iter or not np.isfinite(res):
            return it, res
        _vcycle(a_ptr, a_cols, a_vals, diag, bounds, crossing, p_ptr, p_cols, p_vals,
                r_ptr, r_cols, r_vals, coarse_inverse, xs, bs, rs, symmetric)
        d[:] = z
        rz = ordered_dot(r, z)
        while res > tol and it < max_iter:
            _matvec(ptr, cols, vals, d, q)
            step = rz / ordered_dot(d, q)
            for k in range(n):
                x[k] += step * d[k]
                r[k] -= step * q[k]
            res = np.sqrt(ordered_dot(r, r)) / bnorm
            it += 1
            if res <= tol:
                break
            _vcycle(a_ptr, a_cols, a_vals, diag, bounds, crossing, p_ptr, p_cols, p_vals,
                    r_ptr, r_cols, r_vals, coarse_inverse, xs, bs, rs, symmetric)
            rz_new = ordered_dot(r, z)
            beta = rz_new / rz
            rz = rz_new
            for k in range(n):
                d[k] = z[k] + beta * d[k]


@njit
def _gather_rows(ptr, cols, vals, rows):
    """The CSR matrix of the given rows of a CSR matrix."""
    out_ptr = np.zeros(rows.size + 1, np.int64)
    for r in range(rows.size):
        out_ptr[r + 1] = out_ptr[r] + ptr[rows[r] + 1] - ptr[rows[r]]
    out_cols = np.empty(out_ptr[-1], cols.dtype)
    out_vals = np.empty(out_ptr[-1])
    for r in range(rows.size):
        start = ptr[rows[r]]
        for k in range(out_ptr[r + 1] - out_ptr[r]):
            out_cols[out_ptr[r] + k] = cols[start + k]
            out_vals[out_ptr[r] + k] = vals[start + k]
    return out_ptr, out_cols, out_vals


def _blocks(ptr, cols, blocks):
    """``(bounds, crossing)`` of the hybrid Gauss-Seidel smoother on ``blocks`` blocks."""
    bounds = block_bounds(ptr.size - 1, blocks)
    return bounds, block_crossing(ptr, cols, bounds)


def _plain_csr(matrix):
    """``(ptr, cols, vals)`` of a scipy sparse matrix (:func:`~solver.jit.unsigned` ``ptr``,
    :func:`~solver.jit.columns`), sorted, explicit zeros dropped."""
    matrix = scipy.sparse.csr_matrix(matrix)
    matrix.eliminate_zeros()
    matrix.sort_indices()
    return unsigned(matrix.indptr), columns(matrix.indices), np.ascontiguousarray(matrix.data, dtype=np.float64)


@njit
def _power_iteration(ptr, cols, vals, x, tol, max_iter):
    """Spectral radius of a CSR matrix ``M`` by power iteration, from ``x`` (overwritten).

    ``rho_k = ||M x_k||`` with ``x_{k+1} = M x_k / rho_k``, ``||x_0|| = 1``, until ``rho_k`` changes by
    at most ``tol`` relative (Saad 2011, Numerical Methods for Large Eigenvalue Problems, section 4.1).
    It converges to the dominant eigenvalue's modulus when that eigenvalue is simple, as for ``D^-1 A``
    with ``A`` symmetric positive (semi-)definite, and from below for a symmetric ``M``.
    """
    n = x.size
    y = np.empty(n)
    scale = np.sqrt(ordered_dot(x, x))
    for r in range(n):
        x[r] /= scale
    rho = 0.0
    for _ in range(max_iter):
        for r in range(n):
            s = 0.0
            for k in range(ptr[r], ptr[r + 1]):
                s += vals[k] * x[cols[k]]
            y[r] = s
        new = np.sqrt(ordered_dot(y, y))
        if new == 0.0:
            return 0.0
        for r in range(n):
            x[r] = y[r] / new
        if abs(new - rho) <= tol * new:
            return new
        rho = new
    return rho


def spectral_radius(matrix, tol=1e-4, max_iter=1000, **pyamg_options):
    """pyamg's ``approximate_spectral_radius`` without BLAS: :func:`_power_iteration` from a seeded start.

    pyamg's own estimate (restarted Arnoldi) runs its dot products and its small eigenproblem through
    OpenBLAS and LAPACK, whose kernels are chosen for the CPU, so its last bits, and with them the whole
    hierarchy, differed between machines. Here every operation is sequential numba code, the same
    bits everywhere. ``pyamg_options`` (its tolerance, restarts, ...) are accepted and ignored; a vector
    is never returned.
    """
    if pyamg_options.get("return_vector"):
        raise NotImplementedError("spectral_radius returns no eigenvector")
    m = scipy.sparse.csr_array(matrix)
    x = np.random.default_rng(0).random(m.shape[0])
    return _power_iteration(unsigned(m.indptr), columns(m.indices), np.asarray(m.data, dtype=np.float64), x,
                            tol, max_iter)


@contextlib.contextmanager
def _blas_free_pyamg():
    """Within the block, pyamg's smoothed-aggregation setup estimates spectral radii by
    :func:`spectral_radius` (the evolution strength's time step and the prolongation smoother's weight
    are its only uses there), so the hierarchy is the same bits on every CPU."""
    import pyamg.aggregation.smooth
    import pyamg.strength

    modules = (pyamg.strength, pyamg.aggregation.smooth)
    saved = [module.approximate_spectral_radius for module in modules]
    for module in modules:
        module.approximate_spectral_radius = spectral_radius
    try:
        yield
    finally:
        for module, original in zip(modules, saved):
            module.approximate_spectral_radius = original


@njit
def semidefinite_inverse(a):
    """A symmetric generalized inverse of a symmetric positive semi-definite dense matrix, in numba.

    ``A = L D L^T`` (unit lower ``L``, Golub & Van Loan 2013, Matrix Computations, section 4.1), a pivot
    ``d_j <= n eps max_i a_ii`` read as zero (its column of ``L`` and its ``1 / d_j`` set to 0), then
    ``G = L^-T D^+ L^-1``, computed for ``i <= j`` and mirrored, so that ``G`` is exactly symmetric. For a
    non-singular ``A`` it is ``A^-1``; for a singular one ``A G A = A`` (not the Moore-Penrose inverse).
    Unlike LAPACK's, its bits do not depend on the CPU.
    """
    n = a.shape[0]
    lower = np.eye(n)
    pivot = np.zeros(n)
    largest = 0.0
    for i in range(n):
        largest = max(largest, a[i, i])
    threshold = n * np.finfo(np.float64).eps * largest
    for j in range(n):
        s = a[j, j]
        for k in range(j):
            s -= lower[j, k] * lower[j, k] * pivot[k]
        if s <= threshold:
            continue  # a zero pivot: lower[:, j] stays e_j, pivot[j] = 0
        pivot[j] = s
        for i in range(j + 1, n):
            t = a[i, j]
            for k in range(j):
                t -= lower[i, k] * lower[j, k] * pivot[k]
            lower[i, j] = t / s
    inv_lower = np.eye(n)  # L^-1 by forward substitution, column by column
    for c in range(n):
        for i in range(c + 1, n):
            t = 0.0
            for k in range(c, i):
                t -= lower[i, k] * inv_lower[k, c]
            inv_lower[i, c] = t
    g = np.zeros((n, n))
    for i in range(n):
        for j in range(i, n):
            t = 0.0
            for k in range(j, n):
                if pivot[k] > 0.0:
                    t += inv_lower[k, i] * inv_lower[k, j] / pivot[k]
            g[i, j] = t
            g[j, i] = t
    return g


class AmgPCG:
    """CG preconditioned by a smoothed-aggregation AMG V-cycle, set up by pyamg, run in numba.

    pyamg's ``smoothed_aggregation_solver`` (Vanek, Mandel & Brezina 1996, Computing 56, 179-196;
    evolution strength of connection, Olson, Schroder & Tuminaro 2010, doi:10.1137/090758891, which
    halves the iterations against the default at d0 = 0.005) builds the prolongations and coarse
    matrices; the V-cycle (:func:`_vcycle`) and the CG loop (:func:`amg_pcg`) run in numba over plain
    arrays.

    The smoother is hybrid Gauss-Seidel (:func:`_gauss_seidel`) on ``blocks`` blocks of rows, by default
    one per numba thread, so one thread gets plain Gauss-Seidel and two threads smooth in parallel (the
    preconditioner, and so the solution within its tolerance, then differs at round-off between thread
    counts).

    The hierarchy is reused over ``reuse`` steps (or rebuilt the step after one that needed more
    than 1.5 times the iterations of its first solve). The pressure system changes from step to step, and
    its unknowns come and go (free surface, active walls): the finest level is always this step's
    matrix, and its prolongation is that of the setup with its rows looked up by particle (empty for
    particles that were not unknowns then, which get smoothing but no coarse correction); the coarse
    levels stay those of the setup. The preconditioner stays symmetric positive definite, so CG and
    its tolerance are unaffected; only the iteration count grows with the hierarchy's age.
    """

    name = "amg_pcg"
    setup_options = {"strength": "evolution", "max_coarse": 200}
    checkpointed = ("_hierarchy", "_age", "_fresh_iterations")  # the reused hierarchy, for an exact resume

    def __init__(self, tol, max_iter, reuse=50, symmetric=True, blocks=None):
        self.tol, self.max_iter, self.reuse, self.symmetric = tol, max_iter, reuse, symmetric
        self.blocks = numba.get_num_threads() if blocks is None else blocks
        self._hierarchy = None
        self._age = 0
        self._fresh_iterations = None

    def _setup(self, rowptr, cols, vals, unknowns, n_total):
        import pyamg

        with _blas_free_pyamg():
            ml = pyamg.smoothed_aggregation_solver(_csr(rowptr, cols, vals).copy(),  # a copy: pyamg writes to it
                                                   symmetry="symmetric", **self.setup_options)
        if len(ml.levels) == 1:  # small enough for the coarse solve: P = I, the cycle ends in it
            matrices, prolongations = [ml.levels[0].A] * 2, [scipy.sparse.identity(unknowns.size, format="csr")]
        else:
            matrices, prolongations = [lvl.A for lvl in ml.levels], [lvl.P for lvl in ml.levels[:-1]]
        # the finest prolongation with its rows indexed by particle, empty for those not unknown now
        p_ptr, p_cols, p_vals = _plain_csr(prolongations[0])
        counts = np.zeros(n_total, np.int64)
        counts[unknowns] = np.diff(p_ptr)
        by_particle = np.zeros(n_total + 1, np.int64)
        np.cumsum(counts, out=by_particle[1:])
        smoothed = [_plain_csr(a) for a in matrices[1:-1]]  # the coarse levels with a smoother
        diags = [np.empty(ptr.size - 1) for ptr, _, _ in smoothed]
        for (ptr, c, v), diag in zip(smoothed, diags):
            _diagonal(ptr, c, v, diag)
        self._hierarchy = dict(n_total=n_total, p0=(by_particle, p_cols, p_vals), a=smoothed, diag=diags,
                               blocks=[_blocks(ptr, c, self.blocks) for ptr, c, _ in smoothed],
                               p=[_plain_csr(p) for p in prolongations[1:]],
                               r=[_plain_csr(p.T) for p in prolongations[1:]], n_coarse=prolongations[0].shape[1],
                               sizes=[a.shape[0] for a in matrices[1:]],
                               coarse_inverse=semidefinite_inverse(matrices[-1].toarray()))
        self._age, self._fresh_iterations = 0, None

    def cycle_arguments(self, rowptr, cols, vals, unknowns, n_total):
        """The arguments of :func:`_vcycle` for this system; sets the hierarchy up first if it is due."""
        h = self._hierarchy
        if h is None or self._age >= self.reuse or h["n_total"] != n_total:
            self._setup(rowptr, cols, vals, unknowns, n_total)
            h = self._hierarchy
        rowptr, cols = unsigned(rowptr), columns(cols)
        diag = np.empty(unknowns.size)
        _diagonal(rowptr, cols, vals, diag)
        a = [(rowptr, cols, vals)] + h["a"]
        blocks = [_blocks(rowptr, cols, self.blocks)] + h["blocks"]
        p0_ptr, p0_cols, p0_vals = _gather_rows(*h["p0"], unknowns)
        p0 = unsigned(p0_ptr), columns(p0_cols), p0_vals
        p = [p0] + h["p"]
        r = [_plain_csr(_csr(*p0, h["n_coarse"]).T)] + h["r"]
        xs, bs, rs = (tuple(np.zeros(m) for m in [unknowns.size] + h["sizes"]) for _ in range(3))
        return (*(tuple(m[k] for m in a) for k in range(3)), tuple([diag] + h["diag"]),
                *(tuple(m[k] for m in blocks) for k in range(2)), *(tuple(m[k] for m in p) for k in range(3)),
                *(tuple(m[k] for m in r) for k in range(3)), h["coarse_inverse"], xs, bs, rs, self.symmetric)

    def solve(self, rowptr, cols, vals, b, x0, unknowns=None, n_total=None):
        """Solve; ``unknowns`` (the particle of each row, of ``n_total``) lets the hierarchy follow them."""
        if unknowns is None:
            unknowns, n_total = np.arange(b.size), b.size
        if np.linalg.norm(b) == 0.0:
            return SolveResult(np.zeros_like(b), 0, 0.0, True)
        x = x0.copy()
        it, res = amg_pcg(*self.cycle_arguments(rowptr, cols, vals, unknowns, n_total), b, x, self.tol,
                          self.max_iter)
        self._age += 1
        if self._fresh_iterations is None:
            self._fresh_iterations = it
        elif it > 1.5 * max(self._fresh_iterations, 4):
            self._age = self.reuse  # rebuild next step
        return SolveResult(x, int(it), float(res), bool(res <= self.tol))


class Direct:
    """Sparse LU factorisation (scipy ``splu``); ``max_iter`` has no meaning for it and is ignored.

    The solve counts as converged when its relative residual is at most ``max(tol, 1e-8)``.
    """

    name = "direct"
    checkpointed = ()

    def __init__(self, tol, max_iter):
        self.tol = tol

    def solve(self, rowptr, cols, vals, b, x0):
        matrix = _csr(rowptr, cols, vals).tocsc()
        try:
            x = scipy.sparse.linalg.splu(matrix).solve(b)
        except RuntimeError:  # "Factor is exactly singular": no solution, as a failed solve
            return SolveResult(x0.copy(), 1, float("inf"), False)
        res = _relative_residual(_csr(rowptr, cols, vals), x, b)
        return SolveResult(x, 1, res, bool(np.isfinite(res) and res <= max(self.tol, 1e-8)))


SOLVERS = {cls.name: cls for cls in (JacobiPCG, AmgPCG, Direct)}


def make_solver(name, tol, max_iter, amg_smoother_blocks=None):
    """The linear solver called ``name`` (one of :data:`SOLVERS`); ``amg_smoother_blocks`` for ``amg_pcg``."""
    if name == AmgPCG.name:
        return AmgPCG(tol, max_iter, blocks=amg_smoother_blocks)
    return SOLVERS[name](tol, max_iter)
