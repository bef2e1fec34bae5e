"""Snakemake adapter: the paper's claims (METHOD.md section 6), each with the number measured and a
verdict: reproduced / not reproduced / not measurable (with the reason).

Measured on the selected wall condition's finest run unless stated; tolerances are in the table.
A claim about times the configured runs do not reach is 'not measurable' (the measured value of the
shorter run is still shown).
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr
import yaml

from solver.validation import curve_on

sys.path.insert(0, str(Path(__file__).resolve().parent))
import metrics as M  # noqa: E402
import plotting as P  # noqa: E402
import study  # noqa: E402
from tableio import write  # noqa: E402

NOT = "not measurable"


class Unmeasurable(Exception):
    pass


def need(datasets, *scenes):
    for s in scenes:
        if s not in datasets:
            raise Unmeasurable(f"scene {s} is not in run_scenes")
    return [datasets[s] for s in scenes]


def point(ds, config, bc=None, d0="finest", beta=None):
    p = P.selected_point(ds, config, beta=beta)
    if bc is not None:
        if "wall_pressure" not in ds.dims or bc not in ds["wall_pressure"].values:
            raise Unmeasurable(f"scene {ds.attrs['scene_name']} has no {bc} run")
        p["wall_pressure"] = bc
    if d0 == "coarsest" and "d0" in ds.dims:
        p["d0"] = float(ds["d0"].max())
    return p


def series(ds, probe, p, t_min=0.0):
    s = P.probe_series(ds, probe).sel(p)
    return s.where(ds["time"] >= t_min, drop=True)


def roughness(s, window, dt):
    """rms(s - moving average of s over ``window``) / max|s| over the defined part.

    The average runs over an odd number of samples, 2 round(window / 2 dt) + 1 (11 for 0.1 s at 0.01 s),
    centred on each sample: an even count would lag it by half a sample, and that lag alone reads a
    smooth sine as rough (0.0276 instead of 0.0165 at scene A's 6.85 rad/s)."""
    v = s.values[np.isfinite(s.values)]
    n = 2 * int(round(window / (2 * dt))) + 1
    if v.size < 3 * n:
        raise Unmeasurable("run too short for the smoothing window")
    smooth = np.convolve(v, np.ones(n) / n, mode="same")
    core = slice(n, v.size - n)
    return float(np.sqrt(np.mean((v[core] - smooth[core]) ** 2)) / np.max(np.abs(v[core])))


def period_peaks(s, period):
    """The largest sample of each whole excitation period of ``s`` (counted from its first defined
    sample): the recurring peaks of a sloshing pressure, one a cycle, so that an isolated one-sample
    spike moves one of them and not their median."""
    v, t = s.values, s["time"].values
    ok = np.isfinite(v)
    t0, t1 = t[ok].min(), t[ok].max()
    n = int(np.floor((t1 - t0) / period + 1e-9))
    cycle = np.floor((t - t0) / period + 1e-9)
    return np.array([np.nanmax(np.where((cycle == k) & ok, v, np.nan)) for k in range(n)])


def excitation_period(ds):
    return 2 * np.pi / yaml.safe_load(ds.attrs["scene"])["excitation"]["omega"]


def end_time(ds):
    return float(ds["time"].max())


def require_time(ds, config, t_needed):
    end = end_time(ds)
    if end < t_needed:
        scene = ds.attrs["scene_name"]
        raise Unmeasurable(f"scene {scene} runs to {end:g} s; the claim needs t >= {t_needed:g} s")


def status(ds, p):
    return str(ds["status"].sel(p).values)


def reached(ds, p):
    """Simulated time the run at ``p`` reached (s): the collected time base is longer for a run that stopped."""
    return float(ds["time_reached"].sel(p))


def stopped_note(ds, p):
    return "" if status(ds, p) == "completed" else f" (the run {status(ds, p)} at {reached(ds, p):.3g} s)"


def require_completed(ds, p, what):
    """A claim compares whole runs: one that stopped early is no result for it."""
    if status(ds, p) != "completed":
        raise Unmeasurable(f"the {what} run {status(ds, p)} at {reached(ds, p):.3g} s")


def claim1(d, config):
    (a,) = need(d, "A")
    w, dt = config["metrics"]["smoothing_window"], study.sample_interval(config, "A")
    c1, c2 = point(a, config, "neumann"), point(a, config, "dirichlet")
    require_completed(a, c1, "C1")
    require_completed(a, c2, "C2")
    s1, s2 = (series(a, "P1", p, 2 * w) for p in (c1, c2))
    r1, r2 = (roughness(s, w, dt) for s in (s1, s2))
    period = excitation_period(a)
    (n, k1), (_, k2) = ((len(pk), float(np.median(pk))) for pk in (period_peaks(s, period) for s in (s1, s2)))
    m1, m2 = (float(s.max()) for s in (s1, s2))
    ok = r2 > r1 and k2 < k1
    return (f"P1 roughness C1 {r1:.3g}, C2 {r2:.3g}; P1 peaks (median of {n} periods' largest) C1 {k1:.4g} Pa, "
            f"C2 {k2:.4g} Pa; largest sample C1 {m1:.4g} Pa, C2 {m2:.4g} Pa (d0 = {c1['d0']:g} m, t >= {2 * w:g} s)",
            ok, "roughness = rms(p - moving average over smoothing_window) / max|p|; peaks = the largest sample "
            "of each excitation period; reproduced if C2 is rougher and its median peak lower")


def claim2(d, config):
    (a,) = need(d, "A")
    spec = study.experiment_specs(config, "A").get("P1")
    if spec is None:
        raise Unmeasurable("no experiment for A/P1 (data/experiments/A_P1.csv)")
    te, ve = study.read_experiment(spec)
    out = []
    for p, name in ((point(a, config, "neumann", d0="coarsest"), "C1"), (point(a, config, "dirichlet"), "C2")):
        require_completed(a, p, name)
        s = series(a, "P1", p)
        t = s["time"].values
        values = np.where(t > 0, s.values, np.nan)  # the t = 0 sample precedes the first pressure solve
        out.append(M.errors(t, values, curve_on(te, ve, t), 0.0, study.sample_interval(config, "A"))["nrms"])
    return (f"nrms vs experiment: C1 d0 = {float(a['d0'].max()):g} m {out[0]:.3g}, C2 d0 = {float(a['d0'].min()):g} m "
            f"{out[1]:.3g}", out[0] < out[1], "reproduced if C1 at the coarsest d0 has the smaller nrms")


def claim3(d, config):
    (a,) = need(d, "A")
    for bc, name in (("neumann", "C1"), ("dirichlet", "C2")):
        require_completed(a, point(a, config, bc), name)
    k1, k2 = (float(series(a, "P2", point(a, config, bc)).max()) for bc in ("neumann", "dirichlet"))
    return f"peak P2 elevation C1 {k1:.4g} m, C2 {k2:.4g} m", k2 < k1, "reproduced if C2's peak is lower"


def claim4(d, config):
    (b,) = need(d, "B")
    text = []
    for bc in ("neumann", "dirichlet"):
        for d0 in b["d0"].values:
            p = {**point(b, config, bc), "d0": float(d0)}
            text.append(f"{study.BC_LABELS[bc]} d0 = {float(d0):g}: {status(b, p)} at {float(b['time_reached'].sel(p)):.3g} s")
    measured = "; ".join(text)
    ends = {(bc, float(v)): status(b, {**point(b, config, bc), "d0": float(v)})
            for bc in ("neumann", "dirichlet") for v in b["d0"].values}
    for (bc, d0), st in ends.items():
        if st not in ("completed", "diverged"):  # failed (an error, not the physics) or stopped (a step limit)
            raise Unmeasurable(f"the {study.BC_LABELS[bc]} run at d0 = {d0:g} {st}, neither completed nor "
                               f"diverged ({measured})")
    if any(st == "diverged" for (bc, _), st in ends.items() if bc == "neumann"):
        return measured, False, "a C1 run diverged"
    paper_end = config["scenes"]["B"].get("paper_end_time") or 85.0
    if end_time(b) < paper_end:
        raise Unmeasurable(f"runs end at {end_time(b):g} s < {paper_end:g} s ({measured})")
    w, dt = config["metrics"]["smoothing_window"], study.sample_interval(config, "B")
    c2_bad = any(st == "diverged" for (bc, _), st in ends.items() if bc == "dirichlet")
    r1 = roughness(series(b, "P119", point(b, config, "neumann"), 2 * w), w, dt)
    r2 = roughness(series(b, "P119", point(b, config, "dirichlet"), 2 * w), w, dt) if not c2_bad else np.nan
    return (f"{measured}; P119 roughness C1 {r1:.3g}, C2 {r2:.3g}", c2_bad or r2 > r1,
            "reproduced if every C1 run completes and C2 diverges or is rougher")


def claim5(d, config):
    e, c, dd = need(d, "E", "C", "D")
    for ds, p, what in ((e, point(e, config), "E"), (dd, point(dd, config), "D"), (c, point(c, config, beta=0.52), "C")):
        require_time(ds, config, 2.5)
        require_completed(ds, p, what)  # the peaks after 2 s must cover the same times in all three
    depth = yaml.safe_load(e.attrs["scene"])["fluid"]["fill_depth"]
    period = excitation_period(e)

    def amplitudes(ds, p, peak):
        return peak(series(ds, "P3", p, 2.0)), peak(series(ds, "P4", p, 2.0)) - depth

    def changes(peak):
        pe, ee = amplitudes(e, point(e, config), peak)
        pd_, ed = amplitudes(dd, point(dd, config), peak)
        pc, ec = amplitudes(c, point(c, config, beta=0.52), peak)
        return (1 - pd_ / pe, 1 - ed / ee), (pc / pe - 1, ec / ee - 1)

    red, body = changes(lambda s: float(np.median(period_peaks(s, period))))
    red_max, body_max = changes(lambda s: float(s.max()))
    ok = 0.05 <= red[0] <= 0.25 and 0.18 <= red[1] <= 0.38 and abs(body[0]) < 0.1 and abs(body[1]) < 0.1
    return (f"t >= 2 s, median period peaks: baffle lowers P3 by {100 * red[0]:.1f} %, P4 rise by "
            f"{100 * red[1]:.1f} %; body (beta 0.52) changes them by {100 * body[0]:+.1f} %, {100 * body[1]:+.1f} % "
            f"(by the largest sample: {100 * red_max[0]:.1f}, {100 * red_max[1]:.1f}; {100 * body_max[0]:+.1f}, "
            f"{100 * body_max[1]:+.1f} %)", ok,
            "peaks = the largest sample of each excitation period, P4's above the still level; reproduced if the "
            "baffle's reductions are 15 +- 10 % and 28 +- 10 % and the body's changes below 10 %")


CRITERION6 = ("touch-down (the lowest corner within 1.5 d0 of the floor) at 2 +- 0.5 s, dive at 3 +- 0.5 s, "
              "beta 0.52's centre above d - h throughout")


def lowest_point(y, angle, width, height):
    """Height of a tilted rectangle's lowest corner: y - (width/2) |sin a| - (height/2) |cos a|."""
    return y - 0.5 * width * np.abs(np.sin(angle)) - 0.5 * height * np.abs(np.cos(angle))


def claim6(d, config):
    (c,) = need(d, "C")
    scene = yaml.safe_load(c.attrs["scene"])
    depth, h, w = scene["fluid"]["fill_depth"], scene["body"]["height"], scene["body"]["width"]
    d0 = float(c["d0"].min())
    betas = [float(b) for b in c["density_ratio"].values]
    parts, verdicts = [], []
    t = c["time"].values
    if 1.25 in betas:
        p = point(c, config, beta=1.25)
        y, end = c["body_y"].sel(p).values, reached(c, p)
        a = c["body_angle"].sel(p).values
        hit = t[lowest_point(y, a, w, h) < 1.5 * d0]
        flat = t[(y - h / 2) < 1.5 * d0]
        t_hit = float(hit[0]) if hit.size else np.nan
        flat_note = f" (lies flat at {flat[0]:.3g} s)" if flat.size else ""
        parts.append((f"beta 1.25 touches the bottom at {t_hit:.3g} s{flat_note}" if hit.size else
                      f"beta 1.25 does not reach the bottom by {end:.3g} s") + stopped_note(c, p))
        verdicts.append((1.5 <= t_hit <= 2.5) if hit.size else (None if end < 2.5 else False))
    if 1.0 in betas:
        p = point(c, config, beta=1.0)
        y, end = c["body_y"].sel(p).values, reached(c, p)
        dive = t[y < depth - 2 * h]
        parts.append((f"beta 1.0 dives (centre > 2 body heights below the still level) at {dive[0]:.3g} s"
                      if dive.size else f"beta 1.0 does not dive by {end:.3g} s") + stopped_note(c, p))
        verdicts.append((2.5 <= dive[0] <= 3.5) if dive.size else (None if end < 3.5 else False))
    if 0.52 in betas:
        p = point(c, config, beta=0.52)
        y, end = c["body_y"].sel(p).values, reached(c, p)
        floats = bool(np.all(y[np.isfinite(y)] > depth - h))
        parts.append(f"beta 0.52 {'floats' if floats else 'submerges'} (min centre height {np.nanmin(y):.3g} m)"
                     + stopped_note(c, p))
        paper_end = config["scenes"]["C"].get("paper_end_time") or 10.0
        verdicts.append(False if not floats else (True if end >= paper_end else None))
    measured = "; ".join(parts)
    if not parts:
        raise Unmeasurable("none of the density ratios 0.52, 1.0, 1.25 is in the sweep")
    if any(v is False for v in verdicts):
        return measured, False, f"a body does not behave as the paper says ({CRITERION6})"
    if any(v is None for v in verdicts) or len(verdicts) < 3:
        raise Unmeasurable(f"a run stops before the time its part of the claim needs, or not every beta ran "
                           f"({measured})")
    return measured, True, CRITERION6


def claim7(d, config):
    (c,) = need(d, "C")
    betas = sorted(float(b) for b in c["density_ratio"].values)
    if len(betas) < 2:
        raise Unmeasurable("fewer than two density ratios")
    for b in betas:  # the means must cover the same times
        require_completed(c, point(c, config, beta=b), f"beta {b:g}")
    means = [float(series(c, "P4", point(c, config, beta=b)).mean()) for b in betas]
    text = ", ".join(f"beta {b:g}: {m:.5g} m" for b, m in zip(betas, means))
    return (f"mean P4 elevation over 0-{end_time(c):g} s: {text}", bool(np.all(np.diff(means) > 0)),
            "reproduced if the mean rises monotonically with beta")


CLAIMS = [
    (1, "C1 gives smooth wall pressure; C2 oscillates and under-predicts the P1 peaks, even at the finest d0.", claim1),
    (2, "C1 at the coarse d0 (0.01) already matches the experiment better than C2 at the finest (0.005).", claim2),
    (3, "Peak elevation at P2 is lower with C2.", claim3),
    (4, "In B, C1 stays stable to 85 s; C2 performs poorly or diverges.", claim4),
    (5, "The baffle lowers P3 pressure by about 15 % and P4 elevation by about 28 % after t = 2 s; a floating "
        "body (beta 0.52) changes them little.", claim5),
    (6, "beta 1.25 sinks and touches the bottom about 2 s; beta 1.0 dives about 3 s; beta 0.52 floats.", claim6),
    (7, "Mean elevation at P4 rises slightly with beta.", claim7),
]


def main(smk):
    datasets = {}
    for scene, path in zip(smk.params.scenes, smk.input.collected):
        with xr.open_dataset(path) as ds:
            datasets[scene] = ds.load()
    rows = []
    for number, text, func in CLAIMS:
        try:
            measured, ok, how = func(datasets, smk.config)
            verdict = "reproduced" if ok else "not reproduced"
        except Unmeasurable as why:
            measured, verdict, how = "", NOT, str(why)
        rows.append({"claim": number, "paper": text, "measured": measured, "verdict": verdict, "criterion_or_reason": how})
    frame = pd.DataFrame(rows)
    Path(smk.log[0]).write_text(frame.to_string(index=False) + "\n")
    write(frame, smk.output.csv, smk.output.md, "The paper's claims (METHOD.md section 6)",
          ["Measured on the finest resolution with the selected runs (config 'select'); C1 = neumann, C2 = dirichlet."])


if "snakemake" in globals():  # run by Snakemake's script directive; importable by the tests otherwise
    main(snakemake)  # noqa: F821
