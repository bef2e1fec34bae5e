"""SPH operators on a regular lattice, the PPE matrix and the linear solvers.

On a complete lattice the kernel's discrete moments differ from the continuous ones by the lattice
sum error of the quintic spline; at h / d0 = 1.2 it is 6.2e-4 for the first moment (gradient, divergence) and, with
eta^2 = 1e-4 h^2, 7.0e-4 for the Laplacian (8.3e-3 with eta^2 = 1e-2 h^2). The tolerance is 1e-3.
"""
import os
import platform
import subprocess
import sys
from pathlib import Path

import numba
import numpy as np
import pytest
import scipy.sparse
import scipy.sparse.linalg

from solver import ppe
from solver.geometry import lattice_kernel_sum
from solver.jit import columns, unsigned
from solver.kernels import w
from solver.linsolve import SOLVERS, AmgPCG, _matvec, _vcycle, jacobi_pcg, make_solver, semidefinite_inverse, spectral_radius
from solver.neighbours import find_neighbours
from solver.operators import divergence, kernel_sum, pair_quantities, particle_shift, pressure_acceleration
from solver.particles import FLUID

D0, H = 0.01, 0.012



@pytest.fixture(scope="module")
def lattice():
    n = 30
    g = (np.arange(n) + 0.5) * D0
    x, y = [a.ravel() for a in np.meshgrid(g, g)]
    ptr, idx = find_neighbours(x, y, 3 * H, (0, n * D0, 0, n * D0))
    wij, gx, gy, lapf = pair_quantities(ptr, idx, x, y, H, 1e-4 * H * H, np.zeros(x.size, np.int8), np.nan, np.nan)
    interior = (np.abs(x - n * D0 / 2) < n * D0 / 2 - 4 * D0) & (np.abs(y - n * D0 / 2) < n * D0 / 2 - 4 * D0)
    return dict(x=x, y=y, ptr=ptr, idx=idx, wij=wij, gx=gx, gy=gy, lapf=lapf, interior=interior)


def test_number_density_equals_lattice_sum(lattice):
    sigma = kernel_sum(lattice["ptr"], lattice["wij"])
    sigma0 = lattice_kernel_sum(D0, H)
    assert sigma0 * D0 * D0 == pytest.approx(1.0, abs=1e-3)
    np.testing.assert_allclose(sigma[lattice["interior"]], sigma0, rtol=1e-12)


def test_gradient_of_linear_field(lattice):
    x, y = lattice["x"], lattice["y"]
    p = 3.0 * x - 2.0 * y + 5.0
    kind = np.full(x.size, FLUID, np.int8)
    ax, ay = np.empty(x.size), np.empty(x.size)
    pressure_acceleration(lattice["ptr"], lattice["idx"], lattice["gx"], lattice["gy"], x, y, kind, p, D0 * D0,
                          np.ones(x.size), False, np.zeros(x.size, bool), 0.05, ax, ay)
    i = lattice["interior"]
    np.testing.assert_allclose(-ax[i], 3.0, rtol=1e-3)
    np.testing.assert_allclose(-ay[i], -2.0, rtol=1e-3)


def test_corrected_gradient_is_exact_on_a_cut_support(lattice):
    """The lattice's top row is a flat free surface: the plain form sees about half of a hydrostatic
    gradient there, the renormalised form all of it (to round-off: it is exact for linear fields)."""
    x, y = lattice["x"], lattice["y"]
    top = np.isclose(y, y.max()) & (np.abs(x - x.mean()) < 10 * D0)
    p = 9810.0 * (y.max() - y)  # zero on the surface row, as the PPE's Dirichlet condition sets it
    kind = np.full(x.size, FLUID, np.int8)
    ax, ay = np.empty(x.size), np.empty(x.size)
    for corrected, expected, rtol in [(np.zeros(x.size, bool), 0.5, 0.1), (top, 1.0, 1e-9)]:
        pressure_acceleration(lattice["ptr"], lattice["idx"], lattice["gx"], lattice["gy"], x, y, kind, p, D0 * D0,
                              np.full(x.size, 1000.0), False, corrected, 0.05, ax, ay)
        np.testing.assert_allclose(ay[top] / 9.81, expected, rtol=rtol)
        np.testing.assert_allclose(ax[top], 0.0, atol=1e-9)


def test_divergence_of_linear_velocity(lattice):
    x, y = lattice["x"], lattice["y"]
    div = divergence(lattice["ptr"], lattice["idx"], lattice["gx"], lattice["gy"], 2.0 * x, -0.5 * y + x,
                     D0 * D0, np.ones(x.size))
    np.testing.assert_allclose(div[lattice["interior"]], 1.5, rtol=1e-3)


def test_laplacian_of_quadratic_field(lattice):
    x, y = lattice["x"], lattice["y"]
    p = x * x + 2.0 * y * y
    ptr, idx, lapf = lattice["ptr"], lattice["idx"], lattice["lapf"]
    lap = np.array([np.sum(2 * D0 * D0 * (p[i] - p[idx[ptr[i]:ptr[i + 1]]]) * lapf[ptr[i]:ptr[i + 1]])
                    for i in range(x.size)])
    np.testing.assert_allclose(lap[lattice["interior"]], 6.0, rtol=1e-3)


def _system(lattice, seed=0, depth=0.25, relative_density=None, rhs_type=ppe.SOURCE, p_fixed=None):
    x, y = lattice["x"], lattice["y"]
    role = np.full(x.size, ppe.UNKNOWN, np.int8)
    role[y > depth] = ppe.DIRICHLET
    rhs = np.full(x.size, rhs_type, np.int8)
    source = np.random.default_rng(seed).normal(size=x.size)
    return ppe.assemble(lattice["ptr"], lattice["idx"], lattice["lapf"], role, rhs, source, D0 * D0, x, y,
                        1000.0, np.array([0.0, -9.81]), relative_density, p_fixed)


def _spsolve(system):
    rowptr, cols, vals, b, _ = system
    return scipy.sparse.linalg.spsolve(scipy.sparse.csr_matrix((vals, cols, rowptr), shape=(b.size, b.size)).tocsc(), b)


def test_dirichlet_pressure_enters_the_right_hand_side(lattice):
    """A fixed pressure c on the Dirichlet particles (numerics.free_surface_depth_d0): zero right-hand
    sides give p = c everywhere (a constant is harmonic), and the PPE's solution shifts by exactly c."""
    c = 49.05
    fixed = np.where(lattice["y"] > 0.25, c, 0.0)
    np.testing.assert_allclose(_spsolve(_system(lattice, rhs_type=ppe.ZERO, p_fixed=fixed)), c, rtol=1e-10)
    shifted = _spsolve(_system(lattice, seed=5, p_fixed=fixed)) - _spsolve(_system(lattice, seed=5))
    np.testing.assert_allclose(shifted, c, rtol=1e-8)


@pytest.mark.parametrize("densities", ["water", "mixed"])
def test_ppe_matrix_is_symmetric_positive_definite(lattice, densities):
    """Also with every pair weighted by its mean density (numerics.ppe_body_density = own)."""
    mixed = np.random.default_rng(7).uniform(0.1, 3.0, lattice["x"].size) if densities == "mixed" else None
    rowptr, cols, vals, b, unknowns = _system(lattice, relative_density=mixed)
    a = scipy.sparse.csr_matrix((vals, cols, rowptr), shape=(b.size, b.size)).toarray()
    np.testing.assert_allclose(a, a.T, rtol=1e-12, atol=1e-12 * np.abs(a).max())
    assert np.linalg.eigvalsh(a).min() > 0


def test_ppe_pair_densities_of_water_change_nothing(lattice):
    """Relative densities of 1 give the paper's matrix bit for bit (2 / (1 + 1) is exactly 1)."""
    plain = _system(lattice)
    ones = _system(lattice, relative_density=np.ones(lattice["x"].size))
    for a, b in zip(plain, ones):
        assert np.array_equal(a, b)


@pytest.mark.parametrize("name", sorted(SOLVERS))
def test_solvers_agree_with_spsolve(lattice, name):
    system = _system(lattice, seed=3)
    rowptr, cols, vals, b, _ = system
    exact = _spsolve(system)
    result = make_solver(name, 1e-9, 5000).solve(rowptr, cols, vals, b, np.zeros_like(b))
    assert result.converged
    assert np.linalg.norm(result.x - exact) / np.linalg.norm(exact) < 1e-6
    a = scipy.sparse.csr_matrix((vals, cols, rowptr), shape=(b.size, b.size))
    true_residual = np.linalg.norm(b - a @ result.x) / np.linalg.norm(b)
    assert true_residual <= 1e-9 and result.residual == pytest.approx(true_residual, rel=1e-6)  # the true one


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("n_rows", [1, 6, 7])
def test_matvec_sums_each_row_in_order(n_rows, threads):
    """The product sums two rows side by side; each row's terms must still be added in the order they
    are stored, one at a time, so the bits are those of the plain row loop: rows of unequal length,
    empty rows and an odd last row, on one and on two threads."""
    rng = np.random.default_rng(n_rows)
    lengths = rng.integers(0, 9, n_rows)
    lengths[n_rows // 2] = 0
    rowptr = np.concatenate([[0], np.cumsum(lengths)])
    cols = rng.integers(0, n_rows, rowptr[-1])
    vals = rng.standard_normal(rowptr[-1]) * 10.0 ** rng.integers(-8, 9, rowptr[-1])
    x = rng.standard_normal(n_rows)
    in_order = np.zeros(n_rows)
    for r in range(n_rows):
        for k in range(rowptr[r], rowptr[r + 1]):
            in_order[r] += vals[k] * x[cols[k]]
    out = np.full(n_rows, np.nan)
    previous = numba.get_num_threads()
    numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    try:
        _matvec(unsigned(rowptr), columns(cols), vals, x, out)
    finally:
        numba.set_num_threads(previous)
    np.testing.assert_array_equal(out, in_order)


def test_pcg_reports_non_convergence(lattice):
    rowptr, cols, vals, b, _ = _system(lattice)
    result = make_solver("jacobi_pcg", 1e-9, 1).solve(rowptr, cols, vals, b, np.zeros_like(b))
    assert not result.converged and result.iterations == 1 and result.residual > 1e-9


def test_direct_reports_a_singular_matrix_as_not_converged():
    """splu raises on an exactly singular matrix; the solver returns a failed solve, which the run
    records as diverged, instead of letting the exception end it."""
    a = scipy.sparse.csr_matrix(np.array([[1.0, 1.0], [1.0, 1.0]]))
    result = make_solver("direct", 1e-9, 1).solve(a.indptr, a.indices, a.data, np.ones(2), np.zeros(2))
    assert not result.converged and not np.isfinite(result.residual)


@pytest.mark.parametrize("blocks", [1, 3])  # plain Gauss-Seidel; hybrid, Jacobi between three blocks
@pytest.mark.parametrize("depth", [0.25, 0.04])  # a hierarchy of several levels; one small enough for one
def test_amg_vcycle_is_symmetric_positive_definite(lattice, depth, blocks):
    rowptr, cols, vals, b, _ = _system(lattice, seed=3, depth=depth)
    solver = AmgPCG(1e-9, 5000, blocks=blocks)
    args = solver.cycle_arguments(rowptr, cols, vals, np.arange(b.size), b.size)
    xs, bs = args[-4], args[-3]

    def precondition(r):
        bs[0][:] = r
        _vcycle(*args)
        return xs[0].copy()

    rng = np.random.default_rng(1)
    for _ in range(3):
        u, v = rng.normal(size=(2, b.size))
        mu, mv = precondition(u), precondition(v)
        assert u @ mv == pytest.approx(v @ mu, rel=1e-12)
        assert u @ mu > 0
    exact = scipy.sparse.linalg.spsolve(scipy.sparse.csr_matrix((vals, cols, rowptr)).tocsc(), b)
    result = solver.solve(rowptr, cols, vals, b, np.zeros_like(b))
    assert result.converged and np.linalg.norm(result.x - exact) / np.linalg.norm(exact) < 1e-6


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="needs two numba threads")
def test_amg_pcg_does_not_depend_on_the_threads(lattice):
    """The hybrid smoother's blocks, not the threads that run them, fix the result: same bits on 1 and 2."""
    rowptr, cols, vals, b, _ = _system(lattice, seed=4)
    before = numba.get_num_threads()
    results = []
    try:
        for threads in (1, 2):
            numba.set_num_threads(threads)
            results.append(AmgPCG(1e-9, 5000, blocks=2).solve(rowptr, cols, vals, b, np.zeros_like(b)))
    finally:
        numba.set_num_threads(before)
    assert all(r.converged for r in results)
    np.testing.assert_array_equal(results[0].x, results[1].x)


def test_amg_hierarchy_reused_as_the_unknowns_change(lattice):
    """A hierarchy set up for one set of unknowns preconditions systems over fewer and more of them."""
    solver = make_solver("amg_pcg", 1e-9, 5000)
    hierarchies = []
    for step, depth in enumerate([0.25, 0.22, 0.28]):
        rowptr, cols, vals, b, unknowns = _system(lattice, seed=step, depth=depth)
        result = solver.solve(rowptr, cols, vals, b, np.zeros_like(b), unknowns=unknowns, n_total=lattice["x"].size)
        hierarchies.append(solver._hierarchy)
        a = scipy.sparse.csr_matrix((vals, cols, rowptr))
        true_residual = np.linalg.norm(b - a @ result.x) / np.linalg.norm(b)
        assert result.converged and true_residual <= 1e-9
        assert result.residual == pytest.approx(true_residual, rel=1e-6)
        exact = scipy.sparse.linalg.spsolve(a.tocsc(), b)
        assert np.linalg.norm(result.x - exact) / np.linalg.norm(exact) < 1e-6
    assert hierarchies[0] is hierarchies[1] is hierarchies[2]


def test_amg_pcg_reports_non_convergence(lattice):
    rowptr, cols, vals, b, _ = _system(lattice)
    result = make_solver("amg_pcg", 1e-9, 1).solve(rowptr, cols, vals, b, np.zeros_like(b))
    assert not result.converged and result.iterations == 1 and result.residual > 1e-9


def test_amg_pcg_is_reproducible(lattice):
    """Two fresh solvers give the same bits (pyamg's setup once drew unseeded random start vectors)."""
    rowptr, cols, vals, b, _ = _system(lattice, seed=5)
    first, second = (make_solver("amg_pcg", 1e-9, 5000).solve(rowptr, cols, vals, b, np.zeros_like(b))
                     for _ in range(2))
    np.testing.assert_array_equal(first.x, second.x)


def test_spectral_radius_of_the_scaled_pressure_matrix(lattice):
    """The BLAS-free estimate pyamg's setup is given (``D^-1 A``, as its evolution strength and its
    prolongation smoother take it) against ARPACK on the symmetric ``D^-1/2 A D^-1/2``."""
    rowptr, cols, vals, b, _ = _system(lattice, seed=6)
    a = scipy.sparse.csr_array((vals, cols, rowptr), shape=(b.size, b.size))
    d = a.diagonal()
    exact = scipy.sparse.linalg.eigsh(scipy.sparse.diags_array(d ** -0.5) @ a @ scipy.sparse.diags_array(d ** -0.5),
                                      k=1, which="LA", return_eigenvectors=False)[0]
    estimate = spectral_radius(scipy.sparse.diags_array(1.0 / d) @ a)
    assert estimate == pytest.approx(exact, rel=5e-3)  # 0.23 % low at the default tolerance 1e-4
    assert estimate <= exact * (1 + 1e-12)  # from below, as for a symmetric matrix (D is nearly uniform here)


def test_semidefinite_inverse_is_the_inverse_and_exactly_symmetric():
    rng = np.random.default_rng(7)
    q = rng.normal(size=(40, 40))
    spd = q @ q.T + 40 * np.eye(40)
    g = semidefinite_inverse(spd)
    np.testing.assert_array_equal(g, g.T)
    np.testing.assert_allclose(g @ spd, np.eye(40), atol=1e-12)
    # a singular one: the Laplacian of a path graph (the constants are its null space)
    lap = 2 * np.eye(30) - np.eye(30, k=1) - np.eye(30, k=-1)
    lap[0, 0] = lap[-1, -1] = 1.0
    g = semidefinite_inverse(lap)
    np.testing.assert_array_equal(g, g.T)
    np.testing.assert_allclose(lap @ g @ lap, lap, atol=1e-10)
    assert np.linalg.eigvalsh(g).min() > -1e-10


_BLAS_RUN = """
import hashlib, sys
from solver.config import load_scene
from solver.simulation import Simulation
sim = Simulation(load_scene(sys.argv[1], overrides=["numerics.d0=0.02", *sys.argv[2:]]))
for _ in range(20):
    sim.step(1.0)
from threadpoolctl import threadpool_info
print(",".join(sorted({i.get("architecture") or "?" for i in threadpool_info() if i["internal_api"] == "openblas"})))
print(hashlib.sha1(sim.particles.p.tobytes() + sim.particles.x.tobytes() + sim.particles.u.tobytes()).hexdigest())
"""


def _cpu_flags():
    try:
        with open("/proc/cpuinfo") as f:
            return next((line.split(":")[1].split() for line in f if line.startswith("flags")), [])
    except OSError:
        return []


@pytest.mark.skipif(platform.machine() != "x86_64" or "avx" not in _cpu_flags(),
                    reason="OpenBLAS's x86-64 kernels are chosen by OPENBLAS_CORETYPE")
@pytest.mark.parametrize("scene_file, overrides", [("dambreak_lobovsky.yaml", ["numerics.linear_solver=amg_pcg"]),
                                                   ("C_floating_body.yaml", ["body.density_ratio=1.0"])],
                         ids=["amg_pcg", "rigid_body"])
def test_a_run_gives_the_same_bits_with_every_blas_kernel(scene_file, overrides):
    """OpenBLAS picks its kernels for the CPU; forcing two of them (SSE and AVX) stands in for two
    machines. These 20 steps gave different bits before pyamg's spectral radius estimates and the coarse
    inverse were taken out of BLAS and LAPACK (solver.linsolve.spectral_radius, semidefinite_inverse),
    and, for a scene with a body, before the body's momenta were summed in numba instead of by
    ``np.dot`` (solver.jit.ordered_dot); the step makes no other BLAS call that feeds back into the flow."""
    scene = Path(__file__).resolve().parents[1] / "config" / "scenes" / scene_file
    digests = set()
    for kernel in ("Nehalem", "Sandybridge"):
        env = dict(os.environ, OPENBLAS_CORETYPE=kernel, NUMBA_NUM_THREADS="1")
        out = subprocess.run([sys.executable, "-c", _BLAS_RUN, str(scene), *overrides], env=env, capture_output=True,
                             text=True, check=True)
        kernels, digest = out.stdout.split()[-2:]
        assert kernels == kernel, f"OPENBLAS_CORETYPE={kernel} was not taken: OpenBLAS runs {kernels}"
        digests.add(digest)
    assert len(digests) == 1


def test_index_dtypes_do_not_change_a_bit(lattice):
    """The kernels get unsigned views of the index arrays for speed (solver.jit); signed int64 ones,
    as a user might pass, must give the same numbers to the last bit."""
    x, y, ptr, idx = lattice["x"], lattice["y"], lattice["ptr"], lattice["idx"]
    args = (x, y, H, 1e-4 * H * H, np.zeros(x.size, np.int8), np.nan, np.nan)
    fast = pair_quantities(unsigned(ptr), idx, *args)
    plain = pair_quantities(ptr, idx.astype(np.int64), *args)
    for a, b in zip(fast, plain):
        assert np.array_equal(a, b)
    rowptr, cols, vals, b, _ = _system(lattice, seed=3)
    solved = make_solver("jacobi_pcg", 1e-9, 5000).solve(rowptr, cols, vals, b, np.zeros_like(b)).x
    signed = np.zeros_like(b)
    jacobi_pcg(rowptr.astype(np.int64), cols.astype(np.int64), vals, b, signed, 1e-9, 5000)
    assert np.array_equal(solved, signed)


def test_public_index_arrays_are_numpy_safe(lattice):
    """``ptr`` stays int64 (NumPy makes ``np.arange`` of two uint64 a float array); neighbour and
    column indices are uint32, which mixes with Python and int64 integers as integers."""
    rowptr, cols, *_ = _system(lattice)
    assert lattice["ptr"].dtype == np.int64 and rowptr.dtype == np.int64
    assert lattice["idx"].dtype == np.uint32 and cols.dtype == np.uint32
    k = np.arange(lattice["ptr"][5], lattice["ptr"][6])
    assert k.dtype.kind == "i" and lattice["idx"][k].dtype == np.uint32


def _shift(lattice, x, y, u, v, near_surface, kind=None, coefficient=2.0, dt=1e-3):
    """Particle shifting on the lattice's neighbour lists, with pair quantities of (x, y)."""
    ptr, idx = lattice["ptr"], lattice["idx"]
    kind = np.full(x.size, FLUID, np.int8) if kind is None else kind
    wij, gx, gy, _ = pair_quantities(ptr, idx, x, y, H, 1e-4 * H * H, np.zeros(x.size, np.int8), np.nan, np.nan)
    out = [np.empty(x.size) for _ in range(4)]
    particle_shift(unsigned(ptr), idx, wij, gx, gy, kind, near_surface, u, v, D0 * D0, w(D0, H), coefficient, H, dt,
                   *out)
    return out


def test_shifting_leaves_a_regular_lattice_alone_and_moves_a_displaced_particle_back(lattice):
    x, y = lattice["x"].copy(), lattice["y"].copy()
    u, v = np.ones(x.size), np.zeros(x.size)
    none = np.zeros(x.size, bool)
    dx, dy, _, _ = _shift(lattice, x, y, u, v, none)
    i = lattice["interior"]
    assert np.abs(dx[i]).max() < 1e-15 and np.abs(dy[i]).max() < 1e-15
    k = np.flatnonzero(i)[len(np.flatnonzero(i)) // 2]
    x[k] += 0.2 * D0
    y[k] -= 0.1 * D0
    dx, dy, _, _ = _shift(lattice, x, y, u, v, none)
    assert dx[k] < 0 < dy[k]  # back towards its lattice site
    assert np.hypot(dx[k], dy[k]) < np.hypot(0.2, 0.1) * D0  # and not beyond it


def test_shifting_moves_the_free_surface_along_itself(lattice):
    """On the lattice's top rows (near_surface) the shift has no component along the normal sum grad W,
    but it has one along the surface; below them it has both."""
    x, y = lattice["x"].copy(), lattice["y"].copy()
    rng = np.random.default_rng(1)
    x += rng.uniform(-0.1, 0.1, x.size) * D0
    y += rng.uniform(-0.1, 0.1, x.size) * D0
    top = y > y.max() - 1.5 * D0
    u, v = 2.0 + 3.0 * x, 1.0 - 0.5 * y
    dx, dy, du, dv = _shift(lattice, x, y, u, v, top)
    wij, gx, gy, _ = pair_quantities(lattice["ptr"], lattice["idx"], x, y, H, 1e-4 * H * H,
                                     np.zeros(x.size, np.int8), np.nan, np.nan)
    ptr, idx = lattice["ptr"], lattice["idx"]
    cx = np.array([np.sum(gx[a:b] * (idx[a:b] != i)) for i, (a, b) in enumerate(zip(ptr[:-1], ptr[1:]))])
    cy = np.array([np.sum(gy[a:b] * (idx[a:b] != i)) for i, (a, b) in enumerate(zip(ptr[:-1], ptr[1:]))])
    normal = (dx * cx + dy * cy) / np.hypot(cx, cy)  # along the surface normal sum_j grad W
    assert np.abs(normal[top]).max() < 1e-12 * D0
    assert np.abs(dx[top]).max() > 1e-4 * D0  # it does move along the surface
    assert np.abs(normal[~top]).max() > 1e-3 * D0  # the others move along it too


def test_shifting_carries_a_linear_velocity_field(lattice):
    """du = dr . grad u: exact for a linear field up to the gradient's error, small on a lattice
    disturbed by 1e-3 d0 (the plain SPH gradient is not first-order consistent on disorder)."""
    rng = np.random.default_rng(2)
    x = lattice["x"] + rng.uniform(-1e-3, 1e-3, lattice["x"].size) * D0
    y = lattice["y"] + rng.uniform(-1e-3, 1e-3, lattice["x"].size) * D0
    u, v = 2.0 + 3.0 * x, 1.0 - 0.5 * y
    dx, dy, du, dv = _shift(lattice, x, y, u, v, np.zeros(x.size, bool))
    i = lattice["interior"]
    assert np.abs(dx[i]).max() > 0
    np.testing.assert_allclose(du[i], 3.0 * dx[i] + 0.0 * dy[i], rtol=0.02, atol=1e-3 * np.abs(dx[i]).max())
    np.testing.assert_allclose(dv[i], -0.5 * dy[i], rtol=0.02, atol=1e-3 * np.abs(dy[i]).max())


def test_walls_do_not_shift(lattice):
    x, y = lattice["x"], lattice["y"]
    kind = np.where(x < 3 * D0, 1, FLUID).astype(np.int8)
    dx, dy, du, dv = _shift(lattice, x + 0.01 * D0 * np.sin(40 * y), y, np.ones(x.size), np.ones(x.size),
                            np.zeros(x.size, bool), kind)
    wall = kind != FLUID
    assert not np.any(dx[wall]) and not np.any(dy[wall]) and not np.any(du[wall]) and not np.any(dv[wall])
    assert np.abs(dx[~wall]).max() > 0
