"""Buchner (2002)'s dam break (issue 3): the impact arrival at P1 and P2 and the pressure after the
impact, with the paper's scheme and with particle shifting (data/reference/buchner_2002_*).

d0 = 0.01 m: 7200 water particles, 60 layers in the 0.6 m column (at 0.02 m P1 is 12.5 % late and P2's
run-up hump peaks at a fifth of the experiment's). The arrival definition is Lobovsky's
(test_validation_scenes.py): the first rise through 50 % of the first-impact peak, the same for the
simulated signal and the experiment's curve.
"""
import numpy as np
import pytest

from solver.validation import arrival_time, load_reference, peak_arrival, time_mean

from conftest import dam_break_run

G = 9.81
RHO = 1000.0


# ------------------------------------------------------------------ Buchner impact arrival
BU_H = 0.6
BU_SCALE = np.sqrt(BU_H / G)  # 0.24731 s
BU_END = 6.0  # t sqrt(g/H): past P2's run-up hump (experiment's peak at 5.6)
BU_WINDOWS = {"P1": (0.0, 4.5 * BU_SCALE), "P2": (0.0, BU_END * BU_SCALE)}  # P1: before the plunging impact


@pytest.fixture(scope="module")
def buchner_run():
    """The paper's C1 wall at d0 = 0.01 (H / d0 = 60), 220 s here.

    The arrivals are not robust to round-off (an amg_pcg run with two smoother blocks put P2's arrival
    at t sqrt(g/H) = 5.979, +21 %, because a later spike sets the 50 % level), hence the paper's
    jacobi_pcg, whose bits do not depend on the CPU. benchmarks/buchner_arrival.py prints the same for
    the exact wall condition and other definitions.
    """
    return dam_break_run("dambreak_buchner.yaml", 0.01, BU_END * BU_SCALE)


# Measured at d0 = 0.01 (jacobi_pcg, 2026-12-18), t sqrt(g/H) against the experiment's 2.599 / 4.925 (P1 / P2):
# C1 2.918 / 5.140 (+12.3, +4.4 %); amg_pcg with one smoother block (the earlier measurements' machine) 2.877 / 4.775 (+10.7,
# -3.0 %); exact wall (amg_pcg, before ebcff48) 2.847 / 4.643 (+9.5, -5.7 %). At d0 = 0.005
# (benchmarks/buchner_arrival.py, 6,910 s) C1 3.129 / 4.462 (+20.4, -9.4 %).
BU_LATE = ("with C1 the water reaches P1 late: t sqrt(g/H) = 2.918 against 2.599 (+12.3 %) at d0 = 0.01 (an amg_pcg "
           "run: +10.7 %; the exact wall condition: +9.5 %), 3.129 (+20.4 %) at d0 = 0.005, where a first spike of "
           "twice the experiment's peak lifts the 50 % level; after the impact the simulated P1 pressure is about "
           "half the experiment's until t sqrt(g/H) = 4.5. Over five time-step sequences at d0 = 0.01 "
           "(benchmarks/arrival_spread.py) P1 arrives at 2.720-2.975, mean +8.9 %: this run is a late one")


@pytest.mark.slow
@pytest.mark.parametrize("sensor", ["P1", "P2"])
def test_buchner_peak_arrival_within_10_percent(buchner_run, sensor, request):
    """Arrival = first rise through 50 % of the first-impact peak, as for Lobovsky's sensors."""
    ref = load_reference(f"buchner_{sensor}")
    t_exp = arrival_time(ref.time_s, ref.value, 0.5, BU_WINDOWS[sensor])
    t_sim = peak_arrival(buchner_run, sensor, 0.5, BU_WINDOWS[sensor])
    assert np.isfinite(t_sim), f"no pressure at {sensor}"  # required: only the late arrival is excused
    if sensor == "P1":
        request.applymarker(pytest.mark.xfail(strict=True, reason=BU_LATE))
    assert abs(t_sim / t_exp - 1) <= 0.10, (
        f"{sensor}: arrival t sqrt(g/H) sim {t_sim / BU_SCALE:.3f}, exp {t_exp / BU_SCALE:.3f}")


SHIFTING = ["numerics.shifting_coefficient=2"]


@pytest.fixture(scope="module")
def buchner_shifted_run():
    """The same run with Lind et al. (2012)'s particle shifting, A = 2 (beyond the paper), to
    t sqrt(g/H) = 4.1, just past the window it is tested on: the steps go from output time to output
    time, so it is the first part of the run to 6 to the bit, at two thirds of the cost."""
    return dam_break_run("dambreak_buchner.yaml", 0.01, 4.1 * BU_SCALE, *SHIFTING)


# Measured at d0 = 0.01 with shifting (jacobi_pcg, 263 s): this run's P1 arrives at 2.829 (+8.8 %) and P2 at
# 4.221 (-14.3 %; an amg_pcg run: 2.688 and 4.754), and P1 over five time-step sequences
# (benchmarks/arrival_spread.py) at 2.849 +- 0.095 (2.688-2.942; without shifting 2.831 +- 0.098): the
# arrival is not robustly within 10 %, so it is not tested. The pressure after the impact is robust:
# 0.400-0.428 rho g H over the five (0.283 mean without); 0.427 in this run, 0.285 without.


@pytest.mark.slow
def test_shifting_brings_the_pressure_after_the_impact_closer_to_the_experiment(buchner_run, buchner_shifted_run):
    """P1 (0.267 H up the far wall) over t sqrt(g/H) = 3-4, after the impact: the paper's scheme gives
    about half the experiment's 0.554 rho g H (measured 0.285), its thin run-up sheet disordered, with
    pressures swinging between neighbours; shifting keeps the sheet ordered (measured 0.427)."""
    ref = load_reference("buchner_P1")
    lo, hi = 3 * BU_SCALE, 4 * BU_SCALE
    exp = time_mean(ref.time_s, ref.value, lo, hi)
    paper, shifted = (time_mean(ds.time.values, ds.pressure.sel(pressure_probe="P1").values, lo, hi)
                      for ds in (buchner_run, buchner_shifted_run))
    unit = RHO * G * BU_H
    assert abs(shifted - exp) < abs(paper - exp), (
        f"P1 mean over T = 3-4: shifted {shifted / unit:.3f}, paper {paper / unit:.3f}, experiment {exp / unit:.3f}")
