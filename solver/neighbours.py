"""Cell-linked-list neighbour search (Hockney & Eastwood 1988; PySPH's ``LinkedListNNPS``).

Particles are binned into square cells of side ``radius`` covering a fixed box; the neighbours of
particle ``i`` are the particles ``j`` (``i`` itself included) with ``|r_i - r_j| < radius`` found in
the 3 x 3 cells around it. The result is a compressed-row list (``ptr``, ``idx``): the neighbours of
``i`` are ``idx[ptr[i]:ptr[i+1]]``, in increasing cell then storage order, so the list, and every sum
over it, is the same whatever the thread count.

Particles marked ``fixed`` (the wall dummies) whose neighbours are all fixed too get an empty list:
no equation reads such a dummy's own row (it is out of the pressure equation and moves with nothing),
while every row that does list it, a fluid particle's or a wet dummy's, is complete. Above a tank's
water line and along a shallow tank's dry walls that is a third of all pairs (Bouscasse's sway).
"""
import numpy as np
import numba

from .jit import njit, parallel_njit, unsigned


@njit
def bin_particles(x, y, box, cell_size):
    """Counting sort of particles into cells.

    Returns ``(ncx, ncy, cell_of, cell_start, cell_particles)``: particle ``cell_particles[k]`` for
    ``cell_start[c] <= k < cell_start[c+1]`` lies in cell ``c = cx + ncx * cy``. ``box`` is
    ``(xmin, xmax, ymin, ymax)``; particles outside it are clamped into the edge cells.
    """
    ncx = max(1, int(np.ceil((box[1] - box[0]) / cell_size)))
    ncy = max(1, int(np.ceil((box[3] - box[2]) / cell_size)))
    n = x.size
    cell_of = np.empty(n, np.int64)
    counts = np.zeros(ncx * ncy + 1, np.int64)
    for i in range(n):
        cx = min(max(int((x[i] - box[0]) / cell_size), 0), ncx - 1)
        cy = min(max(int((y[i] - box[2]) / cell_size), 0), ncy - 1)
        c = cx + ncx * cy
        cell_of[i] = c
        counts[c + 1] += 1
    cell_start = np.cumsum(counts)
    fill = cell_start[:-1].copy()
    cell_particles = np.empty(n, np.int64)
    for i in range(n):
        c = cell_of[i]
        cell_particles[fill[c]] = i
        fill[c] += 1
    return ncx, ncy, cell_of, cell_start, cell_particles


@parallel_njit
def _scan(x, y, radius, moves, ncx, ncy, cell_of, cell_start, cell_particles, ptr, idx, counts, fill):
    """Count the neighbours of every particle (``fill`` false; 0 for a particle that does not ``moves``
    (``uint8``) and has no neighbour that does) or write them at ``idx[ptr[i]:]``."""
    r2 = radius * radius
    for i in numba.prange(x.size):
        k = ptr[i] if fill else 0
        end = ptr[i + 1] if fill else 0
        if fill and k == end:
            continue
        c = cell_of[i]
        cx = c % ncx
        cy = c // ncx
        mobile = 0
        for jy in range(max(cy - 1, 0), min(cy + 2, ncy)):
            for jx in range(max(cx - 1, 0), min(cx + 2, ncx)):
                cj = jx + ncx * jy
                for s in range(cell_start[cj], cell_start[cj + 1]):
                    j = cell_particles[s]
                    dx = x[i] - x[j]
                    dy = y[i] - y[j]
                    # branch-free: write every candidate at k and keep it by advancing k only if it is
                    # a neighbour (a third of the candidates, so a branch on it mispredicts often)
                    if fill and k < end:
                        idx[k] = j
                    inside = dx * dx + dy * dy < r2
                    k += inside
                    if not fill:
                        mobile += inside & moves[j]
        if not fill:
            counts[i] = k if mobile or moves[i] else 0


def find_neighbours(x, y, radius, box, fixed=None):
    """Neighbour lists of all particles within ``radius`` (self included), as ``(ptr, idx)``; empty for a
    ``fixed`` particle (boolean mask; default none) that has no neighbour which is not ``fixed``.

    ``idx`` is ``uint32`` (:func:`solver.jit.columns`); hand the pair kernels ``unsigned(ptr)``
    (:func:`solver.jit.unsigned`), as the simulation does, and they index without numba's
    negative-index wraparound (the same bits, fewer instructions and bytes per pair). ``ptr`` itself
    stays ``int64``, which NumPy arithmetic expects (``np.arange`` of two ``uint64`` is float).
    """
    moves = np.ones(x.size, np.uint8) if fixed is None else (~np.asarray(fixed)).astype(np.uint8)
    ncx, ncy, cell_of, cell_start, cell_particles = bin_particles(x, y, np.asarray(box, np.float64), radius)
    counts = np.empty(x.size, np.int64)
    ptr = np.zeros(x.size + 1, np.int64)
    grid = (ncx, ncy, cell_of, unsigned(cell_start), unsigned(cell_particles))
    _scan(x, y, radius, moves, *grid, ptr, np.empty(0, np.uint32), counts, False)
    np.cumsum(counts, out=ptr[1:])
    idx = np.empty(ptr[-1], np.uint32)  # solver.jit.columns
    _scan(x, y, radius, moves, *grid, ptr, idx, counts, True)
    return ptr, idx


def brute_force_neighbours(x, y, radius):
    """Reference O(N^2) search, for tests: list of sorted neighbour index arrays."""
    d2 = (x[:, None] - x[None, :]) ** 2 + (y[:, None] - y[None, :]) ** 2
    return [np.flatnonzero(row < radius * radius) for row in d2]
