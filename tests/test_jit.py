"""Numba's on-disk cache: the compiled code that a later process loads must run in any order."""
import os
import subprocess
import sys

from conftest import ROOT

CALLS = """
import sys
import numpy as np
import scipy.sparse
from solver.jit import columns, unsigned
from solver.linsolve import _matvec, jacobi_pcg
n = 400
a = scipy.sparse.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(n, n), format="csr")
csr = unsigned(a.indptr), columns(a.indices), a.data
for call in sys.argv[1:]:
    if call == "matvec":
        _matvec(*csr, np.ones(n), np.empty(n))
    else:
        jacobi_pcg(*csr, np.ones(n), np.zeros(n), 1e-9, 2000)
"""


def test_cached_solver_called_first_in_a_process(tmp_path):
    """The sequence that segfaulted (numba issue #8578): one process caches the parallel ``_matvec``,
    a second loads it and caches ``jacobi_pcg`` over it, a third calls the cached ``jacobi_pcg``
    before any parallel function has run (exit code -11 before ``solver.jit`` started the threads)."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path), "NUMBA_NUM_THREADS": "1",
           "PYTHONPATH": str(ROOT)}
    for calls in (["matvec"], ["matvec", "pcg"], ["pcg"]):
        done = subprocess.run([sys.executable, "-c", CALLS, *calls], env=env, capture_output=True, text=True)
        assert done.returncode == 0, (calls, done.returncode, done.stderr[-2000:])
