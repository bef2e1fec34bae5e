import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
SCENES = ROOT / "config" / "scenes"


def pytest_configure(config):
    """Under pytest-xdist (``-n 2``, what ``make test`` runs) each worker's numba kernels use one thread,
    so that the two workers fill the two cores instead of four threads contending for them. The thread
    ceiling (``NUMBA_NUM_THREADS``) is left alone, so the tests that compare 1 and 2 threads still run;
    their two OpenMP threads wait passively at barriers, because beside the other worker a spinning
    thread waits out a scheduler slice at each one (docs/speed.md)."""
    if os.environ.get("PYTEST_XDIST_WORKER"):
        os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")  # read when numba starts its threads, below
        import numba

        numba.set_num_threads(1)
