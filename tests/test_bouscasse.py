"""Bouscasse et al. (2013) shallow-water sway, series 5, with particle shifting (marked slow, about 4.5 min).

The paper's scheme leaves the bores 0.06-0.08 T late and their crests 21-27 % low (README, verification
table); particle shifting (A = 2, beyond the paper) brings them to the experiment. The comparison is
``benchmarks/bouscasse_sway.py``'s: the gauge 0.05 m from the left wall over the experiment's window
t / T = 8.55-11, each bore's arrival (eta rising through 0.02 m) and crest, and the rms error over the
window (a time mean on the run's samples). Tolerances: arrivals within 0.05 T, crests within 15 %,
rms error below 13 % of the range. Measured with three time-step sequences and both starts:
0.006-0.039 T, -12 to +10 %, 10.4-10.7 %; without shifting 16.4 % (16.7 % from the tank-frame start),
15.1 % at half the spacing, 16.1 % with flat wall collisions, and 13.6 % with A = 1. The 13 % bar asks
for more than halving d0 gives; it replaces a bar of 20 % set when the rms was a mean over the
experiment's unevenly digitised points (which read 13.2-14.4 % shifted and 24.5 % unshifted).
"""
import sys

import numpy as np
import pytest

from solver import load_scene, run

from conftest import ROOT, SCENES

sys.path.insert(0, str(ROOT / "benchmarks"))
from bouscasse_sway import compare  # noqa: E402

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def shifted_sway():
    ds = run(load_scene(SCENES / "bouscasse_sway.yaml", ["numerics.shifting_coefficient=2", "output.snapshot_times=[]"]))
    assert ds.attrs["status"] == "completed", ds.attrs["status_reason"]
    return compare(ds)


def test_shifted_bores_arrive_with_the_experiments(shifted_sway):
    experiment, simulated, _ = shifted_sway
    late = np.array([s[0] - e[0] for s, e in zip(simulated, experiment)])
    assert np.all(np.abs(late) < 0.05), f"bore arrivals minus the experiment's (t / T): {late}"


def test_shifted_bore_crests_within_15_percent(shifted_sway):
    experiment, simulated, _ = shifted_sway
    ratio = np.array([s[1] / e[1] - 1.0 for s, e in zip(simulated, experiment)])
    assert np.all(np.abs(ratio) < 0.15), f"crest errors: {ratio}"


def test_shifted_gauge_rms_error_below_13_percent_of_the_range(shifted_sway):
    assert shifted_sway[2] < 0.13
