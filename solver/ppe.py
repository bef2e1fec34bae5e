"""Assembly of the pressure Poisson equation (METHOD.md sections 1-3).

Stabilised ISPH (Asai et al. 2012, doi:10.1155/2012/139583; this paper's eq. 3):

.. math::
    \\langle \\nabla^2 p^{n+1} \\rangle_i = w_{div} \\frac{\\rho_0}{\\Delta t} \\langle \\nabla\\cdot u^* \\rangle_i
        + \\alpha \\frac{\\rho_0 - \\langle \\rho^n \\rangle_i}{\\Delta t^2},

with ``<lap p>_i = sum_j 2 V (p_i - p_j) lapf_ij``. Written as ``A p = b`` with ``A = -<lap>``:
``A_ii = sum_j c_ij``, ``A_ij = -c_ij`` for unknown ``j``, ``c_ij = -2 V lapf_ij >= 0``; a Dirichlet
neighbour ``j`` adds ``c_ij`` to the diagonal and ``c_ij p_j`` to the right-hand side (``p_j = 0`` in the
paper; ``p_fixed``). With equal volumes ``A`` is symmetric, and positive definite as soon as every
connected block touches a Dirichlet particle.

Each particle has a role: ``EXCLUDED`` (not in the equation at all: walls that no fluid or body
particle sees), ``DIRICHLET`` (a fixed pressure, 0 unless ``numerics.free_surface_depth_d0`` says otherwise:
free surface, and for C2 the kernel-deficient wall layers) or
``UNKNOWN``; and each unknown row a right-hand side type: ``SOURCE`` (the equation above),
``ZERO`` (C1 Neumann: same Laplacian, zero right-hand side, stated in the paper) or ``HYDROSTATIC``
(``sum_j c_ij (p_i - p_j) = sum_j c_ij rho0 g_eff . (r_i - r_j)``: the exact wall condition
``dp/dn = rho0 g_eff . n``, an option beyond the paper).

A body lighter or heavier than water (``numerics.ppe_body_density = own``, beyond the paper) makes
the left side ``rho0 <div((1/rho) grad p)>_i``, each pair weighted with its mean density:
``c_ij -> c_ij 2 / (s_i + s_j)``, ``s = rho / rho0`` (the inter-particle density of multiphase ISPH),
which keeps ``A`` symmetric. The paper's form (``water``) is ``s = 1``: every pair weighs as water,
while the corrector moves a body particle by ``-(1/rho_s) grad p``.
"""
import numba
import numpy as np

from .jit import parallel_njit

EXCLUDED, DIRICHLET, UNKNOWN = 0, 1, 2
SOURCE, ZERO, HYDROSTATIC = 0, 1, 2


@parallel_njit
def _row_counts(ptr, idx, lapf, role, counts):
    for i in numba.prange(role.size):
        if role[i] != UNKNOWN:
            counts[i] = 0
            continue
        c = 1
        for k in range(ptr[i], ptr[i + 1]):
            j = idx[k]
            if j != i and role[j] == UNKNOWN and lapf[k] != 0.0:
                c += 1
        counts[i] = c


@parallel_njit
def _fill(ptr, idx, lapf, role, row_of, rowptr, volume, x, y, rhs_type, source, rho0, gx_eff, gy_eff,
          relative_density, p_fixed, cols, vals, b):
    for i in numba.prange(role.size):
        if role[i] != UNKNOWN:
            continue
        r = row_of[i]
        start = rowptr[r]
        pos = start + 1
        diag = 0.0
        hydro = 0.0
        fixed = 0.0
        for k in range(ptr[i], ptr[i + 1]):
            j = idx[k]
            if j == i or role[j] == EXCLUDED or lapf[k] == 0.0:
                continue
            c = -2.0 * volume * lapf[k]
            if relative_density.size:
                c *= 2.0 / (relative_density[i] + relative_density[j])
            diag += c
            if role[j] == UNKNOWN:
                cols[pos] = row_of[j]
                vals[pos] = -c
                pos += 1
            else:
                fixed += c * p_fixed[j]
            hydro += c * rho0 * (gx_eff * (x[i] - x[j]) + gy_eff * (y[i] - y[j]))
        cols[start] = r
        vals[start] = diag
        if rhs_type[i] == SOURCE:
            b[r] = source[i] + fixed
        elif rhs_type[i] == ZERO:
            b[r] = fixed
        else:
            b[r] = hydro + fixed


def assemble(ptr, idx, lapf, role, rhs_type, source, volume, x, y, rho0, g_eff, relative_density=None, p_fixed=None):
    """Assemble ``A p = b`` over the unknown particles.

    ``relative_density`` ``rho_i / rho0`` of every particle weights the pairs (see the module); None:
    every particle as water, the paper's form. ``p_fixed``: the pressure of every Dirichlet particle
    (None: 0, the paper's). Returns ``(rowptr, cols, vals, b, unknowns)``: a CSR matrix (diagonal first
    in each row) and the particle index of each row.
    """
    unknowns = np.flatnonzero(role == UNKNOWN)
    row_of = np.full(role.size, -1, np.int64)
    row_of[unknowns] = np.arange(unknowns.size)
    counts = np.empty(role.size, np.int64)
    _row_counts(ptr, idx, lapf, role, counts)
    rowptr = np.zeros(unknowns.size + 1, np.int64)
    np.cumsum(counts[unknowns], out=rowptr[1:])
    cols = np.empty(rowptr[-1], np.uint32)  # solver.jit.columns
    vals = np.empty(rowptr[-1])
    b = np.empty(unknowns.size)
    _fill(ptr, idx, lapf, role, row_of, rowptr, volume, x, y, rhs_type, source, rho0,
          float(g_eff[0]), float(g_eff[1]),
          np.empty(0) if relative_density is None else relative_density,
          np.zeros(role.size) if p_fixed is None else p_fixed, cols, vals, b)
    return rowptr, cols, vals, b, unknowns


def source_term(div_ustar, rho_over_rho0, rho0, dt, alpha, divergence_weight):
    """``b_i = -(w_div rho0 <div u*>_i / dt + alpha rho0 (1 - rho_i/rho0) / dt^2)`` (right side of A = -lap)."""
    return -(divergence_weight * rho0 * div_ustar / dt + alpha * rho0 * (1.0 - rho_over_rho0) / dt**2)
