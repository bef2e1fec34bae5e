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


def pytest_collection_modifyitems(items):
    """The files with slow tests first, the quick files last (a stable sort: each file's order stays).
    ``make test``'s pytest-xdist (``--dist loadfile --no-loadscope-reorder``) hands out whole files in
    this order, so the two workers end on quick files and finish close together. xdist's own order,
    the files with the most tests first, left the long runs of few tests to the end."""
    slow_files = {item.path for item in items if item.get_closest_marker("slow")}
    items.sort(key=lambda item: item.path not in slow_files)


def dam_break_run(scene_file, d0, end_time, *overrides):
    """A completed run of a dam-break scene with the paper's jacobi_pcg.

    The paper's solver, and the one these tests' recorded arrivals were measured with. (Until
    2026-12-19 amg_pcg's runs were not the same bits on every CPU: on an AMD EPYC with AVX2 the one-block
    amg_pcg run of the Lobovsky test at d0 = 0.005 put sensor 1 at 2.729 (+12.1 %) where the machine of
    the earlier measurements had 2.565, while jacobi_pcg gave the same three arrivals to the digit on
    both, 2.572 / 2.652 / 2.890, at the same cost, 149 s. The cause, shown on one machine by forcing
    OpenBLAS's kernels: pyamg's spectral radius estimates ran in OpenBLAS; see test_operators.py's
    test_a_run_gives_the_same_bits_with_every_blas_kernel.)"""
    from solver import load_scene, run

    scene = load_scene(SCENES / scene_file,
                       [f"numerics.d0={d0}", f"end_time={end_time:.4f}", "output.snapshot_times=[]",
                        "numerics.linear_solver=jacobi_pcg", *overrides])
    ds = run(scene)
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    return ds
