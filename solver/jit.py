"""Numba JIT options, kept in one place and written into every output.

``fastmath`` stays off so that validation runs are reproducible and IEEE-exact;
``cache=True`` lets a second process reuse the compiled machine code.
Set ``NUMBA_DISABLE_JIT=1`` to run every kernel as plain Python (the unit tests pass that way too).
"""
import ctypes
import ctypes.util

import numba
import numpy as np
from threadpoolctl import threadpool_info, threadpool_limits

JIT_OPTIONS = {"cache": True, "fastmath": False, "nogil": True}

# A cached function that calls a parallel one does not start numba's threading layer when it is
# loaded from the cache (numba issue #8578): called before any parallel function has run in the
# process, it segfaults (jacobi_pcg called first, tests/test_jit.py). Starting the layer on import
# makes every order safe.
numba.get_num_threads()


def njit(*args, **kwargs):
    """``numba.njit`` with the project's options (keyword arguments override them)."""
    options = {**JIT_OPTIONS, **kwargs}
    if args and callable(args[0]):
        return numba.njit(**options)(args[0])
    return numba.njit(*args, **options)


@njit
def ordered_dot(a, b):
    """``sum_k a_k b_k`` summed in index order, so the same bits on every CPU. ``np.dot`` of two vectors
    calls BLAS, whose kernel (and so its summation order) OpenBLAS picks for the CPU: the rigid body's
    momenta taken with it made scene C another run on every machine
    (tests/test_operators.py, test_a_run_gives_the_same_bits_with_every_blas_kernel)."""
    s = 0.0
    for k in range(a.size):
        s += a[k] * b[k]
    return s


def parallel_njit(func):
    """``njit`` with ``parallel=True`` for loops written with ``numba.prange``."""
    return numba.njit(**{**JIT_OPTIONS, "parallel": True})(func)


def unsigned(index):
    """A zero-copy ``uint64`` view of a non-negative ``int64`` index array (a CSR ``ptr``, a cell list).

    numba must allow for negative indices on signed integers (Python's wraparound: a shift, a mask
    and an add per access); through unsigned ones the CSR loops skip that and run about twice as fast,
    to the same bits (matrix-vector product, 305,633 entries, one thread: 0.38-0.46 ms with int64
    indices, 0.22 ms with uint64, 0.19 ms with uint32 columns, :func:`columns`). The neighbour lists'
    and pressure matrices' row offsets reach the kernels as such views.
    """
    return np.ascontiguousarray(index, dtype=np.int64).view(np.uint64)


def columns(index):
    """A column or neighbour index array as ``uint32`` (a copy unless it is one already).

    Unsigned for the reason of :func:`unsigned`, and half the bytes of ``int64``, so a pressure matrix
    streams 12 bytes an entry instead of 16 (Jacobi-PCG at d0 = 0.005 on one thread: solve 60 -> 49-53
    ms a step). The pressure matrix and the neighbour lists are built as such; up to 4.29e9 particles.
    """
    return np.ascontiguousarray(index, dtype=np.uint32)


def one_blas_thread():
    """A context in which BLAS (OpenBLAS under NumPy and SciPy) runs on one thread; every run is made in it.

    The solver's own loops are numba's (``numba_threads``). What goes to BLAS is a few dot products and
    norms a step and pyamg's set-up: OpenBLAS threads a dot product or norm of more than 10,000
    entries, and its worker then spins for a while after the call. Beside another job that steals a
    core from the run: scene B at d0 = 0.005 with ``amg_pcg`` (12,944 particles, one numba thread,
    100 steps from t = 11.9 s) takes 140 ms a step beside a one-thread run against 49 ms with BLAS on
    one thread (50 against 48 ms on an idle machine). ``jacobi_pcg`` makes no BLAS call of that size
    below 10,000 water particles. threadpoolctl sets the limit at run time, whichever module loaded BLAS.
    """
    return threadpool_limits(limits=1, user_api="blas")


_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3  # glibc's malloc.h
_freed_memory_kept = False


def keep_freed_memory():
    """Have glibc's ``malloc`` keep the memory a step frees for the next step (process-wide, once).

    Each step allocates its neighbour list, pair quantities and pressure matrix afresh (about 14 MB at
    d0 = 0.005). By default glibc maps an allocation that large from the system and unmaps it when
    freed (or trims the heap top), so every step touches new pages, and each first touch faults
    (several microseconds each on this project's virtual machine): ``pair_quantities`` on scene E at
    d0 = 0.005 (292,260 pairs, one thread) takes 12.6-14.0 ms writing into fresh arrays, 4.7-5.3 ms
    into reused ones, and 4.9 ms with the two thresholds below raised (both are needed: either alone
    changes nothing). The results are the same bits; the memory stays with the process instead of
    going back to the system between steps (docs/speed.md). Returns whether it took effect (False
    where the C library is not glibc).
    """
    global _freed_memory_kept
    if not _freed_memory_kept:
        try:
            libc = ctypes.CDLL(ctypes.util.find_library("c"))
            mallopt = libc.mallopt
        except (OSError, AttributeError, TypeError):
            return False
        _freed_memory_kept = bool(mallopt(_M_TRIM_THRESHOLD, 2**31 - 1) and mallopt(_M_MMAP_THRESHOLD, 32 << 20))
    return _freed_memory_kept


def blas_threads():
    """The largest thread count of the BLAS libraries loaded now (0 if none is)."""
    return max((pool["num_threads"] for pool in threadpool_info() if pool["user_api"] == "blas"), default=0)


def jit_attributes():
    """The JIT settings as flat netCDF attributes."""
    return {
        "numba_version": numba.__version__,
        "numba_fastmath": str(JIT_OPTIONS["fastmath"]),
        "numba_disable_jit": str(bool(numba.config.DISABLE_JIT)),
        "numba_threads": int(numba.get_num_threads()),
        "blas_threads": int(blas_threads()),
        "malloc_keeps_freed_memory": str(_freed_memory_kept),
    }
