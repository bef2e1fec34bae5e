"""The study's error measures on signals whose answer is known: the time mean against a digitised
curve, the phase-aligned rms, the claims' roughness and the validation criteria
(workflow/scripts/metrics.py, claims.py, validation_table.py)."""
import sys

import numpy as np
import pytest
import xarray as xr

from solver.validation import curve_on

from conftest import ROOT

sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
from claims import period_peaks, roughness  # noqa: E402
from metrics import errors  # noqa: E402
from validation_table import criterion_end, evaluate, is_judged, unmeasured_verdict  # noqa: E402

DT = 0.01


def test_curve_on_weighs_time_not_the_digitisers_points():
    """A step from 0 to 1 at t = 0.5, digitised with two points before it and nine after: a plain mean
    of the points is 9/11 = 0.82, the time mean 0.5. Outside the curve's span it is NaN, not clamped;
    a repeated time (a vertical jump) keeps its first value."""
    t_curve = np.r_[0.0, 0.5 - 1e-9, np.linspace(0.5, 1.0, 9)]
    v_curve = np.r_[0.0, 0.0, np.ones(9)]
    t = np.arange(-0.2, 1.2 + 1e-9, 0.001)
    v = curve_on(t_curve, v_curve, t)
    assert np.isnan(v[t < 0]).all() and np.isnan(v[t > 1.0 + 1e-12]).all()
    assert np.mean(v[np.isfinite(v)]) == pytest.approx(0.5, abs=0.002)
    assert curve_on([0.0, 1.0, 1.0, 2.0], [0.0, 1.0, 5.0, 5.0], [1.0])[0] == 1.0


def test_aligned_rms_finds_a_pure_delay():
    t = np.arange(0.0, 5.0, DT)
    r = np.sin(2 * np.pi * t)
    s = np.sin(2 * np.pi * (t - 0.03))  # s lags r by 0.03 s
    out = errors(t, s, r, max_shift=0.1, dt=DT)
    assert out["tau_best"] == pytest.approx(0.03, abs=1e-9)
    assert out["rms_aligned"] < 1e-9 < out["rms"]


def test_aligned_rms_does_not_win_by_dropping_a_transient():
    """s equals r except for a start transient within the first 0.05 s: no shift can do better than
    none on the common window, so tau_best is 0. (When each shift was scored on its own times, a shift
    of 0.05 s dropped the transient and scored 0.15 against the true 0.)"""
    t = np.arange(0.0, 2.0, DT)
    r = np.sin(2 * np.pi * 0.7 * t)
    s = r.copy()
    s[:5] += 5.0
    out = errors(t, s, r, max_shift=0.1, dt=DT)
    assert out["tau_best"] == pytest.approx(0.0, abs=1e-12)
    assert out["rms_aligned"] == pytest.approx(0.0, abs=1e-12)


def test_aligned_rms_window_keeps_a_sample_on_its_edge_despite_round_off():
    """The dam breaks' 5 ms samples from 0.005 s with max_shift 0.1 s: the window starts at
    0.005 + 0.1 = 0.10500000000000001, and the 0.105 s sample belongs in it (it was dropped, leaving an
    11-sample window where 12 are due). s = 0 and r = 0 except r(0.105) = 1: every shift scores
    sqrt(1/12) on the 12-sample window 0.105-0.16 s."""
    t = np.arange(1, 53) * 0.005  # 0.005 ... 0.26 s
    s = np.zeros_like(t)
    r = np.where(np.isclose(t, 0.105), 1.0, 0.0)
    out = errors(t, s, r, max_shift=0.1, dt=0.005)
    assert out["rms_aligned"] == pytest.approx(np.sqrt(1 / 12), rel=1e-12)
    assert out["tau_best"] == pytest.approx(0.0, abs=1e-12)  # every shift ties: the smallest wins, not -0.1 s


@pytest.mark.parametrize("omega", [6.85, 3.116])  # scenes A and B
def test_roughness_of_a_sine_is_its_moving_average_residual(omega):
    """For sin(w t) a centred average of n samples is D sin(w t), D = sin(n w dt / 2) / (n sin(w dt / 2)),
    so the roughness is (1 - D) / sqrt(2) exactly. An even n (10 for 0.1 s) would lag by half a sample
    and read 0.0276 instead of 0.0165 at 6.85 rad/s."""
    t = np.arange(0.0, 20.0, DT)
    n = 11
    damping = np.sin(n * omega * DT / 2) / (n * np.sin(omega * DT / 2))
    assert roughness(xr.DataArray(np.sin(omega * t)), 0.1, DT) == pytest.approx((1 - damping) / np.sqrt(2), rel=0.01)


def test_validation_arrival_is_the_50_percent_rise_of_each_signal():
    """A run rising from 0 to 2 over [2.0, 2.2] against an experiment rising from 0 to 1 over [2.2, 2.4]:
    each is timed at half its own peak, 2.1 and 2.3, so the error is 2.1 / 2.3 - 1 = -8.7 %."""
    t = np.arange(0.0, 4.0 + 1e-9, 0.001)
    run = np.interp(t, [2.0, 2.2], [0.0, 2.0])
    te, ve = np.array([0.0, 2.2, 2.4, 4.0]), np.array([0.0, 0.0, 1.0, 1.0])
    t_run, t_exp, err = evaluate({"kind": "arrival", "window": [0.0, 4.0]}, t, run, te, ve)
    assert (t_run, t_exp) == (pytest.approx(2.1, abs=1e-6), pytest.approx(2.3, abs=1e-6))
    assert err == pytest.approx(2.1 / 2.3 - 1, abs=1e-6)


def test_validation_mean_front_and_rms_criteria():
    t = np.arange(0.0, 4.0 + 1e-9, 0.01)
    m_run, m_exp, err = evaluate({"kind": "mean", "window": [3.0, 4.0]}, t, np.full(t.size, 0.3),
                                 np.array([0.0, 4.0]), np.array([0.6, 0.6]))
    assert (m_run, m_exp, err) == (pytest.approx(0.3), pytest.approx(0.6), pytest.approx(-0.5))
    # front z = 1 + t against points (0, 1), (1, 2.2), (2, 2.5), (3, 5): errors 0, -9.1 %, +20 %; the
    # point at t = 3 lies beyond until = 2.5, so the worst is +20 % at t = 2, and the run must reach 2
    te, ve = np.array([0.0, 1.0, 2.0, 3.0]), np.array([1.0, 2.2, 2.5, 5.0])
    criterion = {"kind": "front", "until": 2.5}
    assert evaluate(criterion, t, 1.0 + t, te, ve) == (pytest.approx(3.0), pytest.approx(2.5), pytest.approx(0.2))
    assert criterion_end(criterion, te) == 2.0
    # a constant offset of 0.1 over an experiment spanning 2: rms / range = 0.05
    te, ve = np.array([1.0, 3.0]), np.array([-1.0, 1.0])
    value, _, err = evaluate({"kind": "rms_of_range"}, t, curve_on(te, ve, t) + 0.1, te, ve)
    assert value == err == pytest.approx(0.05)


def test_a_diverged_or_silent_run_misses_a_criterion_and_a_failed_one_is_unjudged():
    """Validation verdicts without an error: a run that diverged before the window's end misses the
    criterion, as does an arrival whose defined signal never presses in the window; a failed or
    stopped run, or an undefined signal, is not measurable; the denominator counts only the judged."""
    import pandas as pd
    arrival = {"kind": "arrival", "window": [2.0, 4.5], "tolerance": 0.1}
    t = np.arange(0.0, 6.0, 0.01)
    quiet, undefined = np.zeros_like(t), np.full_like(t, np.nan)
    assert unmeasured_verdict(arrival, "diverged", 3.0, 4.5, t, quiet) == "outside (diverged)"
    assert unmeasured_verdict(arrival, "completed", 6.0, 4.5, t, quiet) == "outside (no impact)"
    assert unmeasured_verdict(arrival, "completed", 6.0, 4.5, t, undefined) == "not measurable"
    for status in ("failed", "stopped"):
        assert unmeasured_verdict(arrival, status, 3.0, 4.5, t, quiet) == "not measurable"
    front = {"kind": "front", "until": 2.5, "tolerance": 0.1}
    assert unmeasured_verdict(front, "completed", 3.0, 2.4, t, undefined) == "not measurable"
    verdicts = pd.Series(["within", "outside", "outside (diverged)", "outside (no impact)", "not measurable",
                          "reported"])
    assert is_judged(verdicts).tolist() == [True, True, True, True, False, False]


def test_period_peaks_are_one_a_cycle_and_a_spike_moves_only_its_own():
    """Claim 1's P1 peaks: the largest sample of each whole excitation period. A sine of amplitude 1
    gives 1 in each of its 10 whole periods in 9.8 s; one 5x spike raises the largest sample to 5 but
    the median peak not at all."""
    period = 2 * np.pi / 6.85
    t = np.round(np.arange(0.2, 10.0 + 1e-9, DT), 2)
    s = xr.DataArray(np.sin(6.85 * t), coords={"time": t}, dims="time")
    peaks = period_peaks(s, period)
    assert peaks.size == int((10.0 - 0.2) / period) == 10 and np.allclose(peaks, 1.0, atol=2e-3)
    spiky = s.copy()
    spiky[400] = 5.0
    peaks = period_peaks(spiky, period)
    assert float(spiky.max()) == 5.0 and np.median(peaks) == pytest.approx(np.median(period_peaks(s, period)))
    assert np.sum(peaks > 1.5) == 1
