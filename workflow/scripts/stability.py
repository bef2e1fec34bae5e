"""Stability diagnostics of one run, from its per-step records (importable without Snakemake).

Per run (a solver netCDF with the per-step variables along ``step``, coordinate ``step_time``):

- ``status``, ``status_reason``, ``time_reached_s`` (file attributes), ``end_time_s`` (requested);
- ``density_error_max``: the worst ``density_error_max`` of any step (max |rho/rho0 - 1| over interior fluid);
- ``volume_drift``: ``fluid_volume`` last / first - 1;
- ``pcg_iterations_median`` / ``_max`` over the steps;
- energy balance: ``energy_gain`` of the last step (J/m; mechanical energy - its start value - the
  tank's work), and ``energy_gain / tank_work`` and ``energy_gain / (M g d)``, with the tank's work
  ``tank_work / (M g d)``; M = n_fluid rho0 d0^2 per metre, g gravity, d the fill depth (the solver's
  energy scale, so ``energy_gain / Mgd`` is compared directly with numerics.max_energy_gain);
- the **first warning sign**: the first step time at which one of
    (a) ``density_error_max`` > factor x its median over the baseline window,
    (b) ``pcg_iterations``     > factor x its median over the baseline window,
    (c) ``energy_gain``        > energy_fraction x M g d,
  holds, (a) and (b) only after the window; the window is the first baseline_fraction of the steps the
  run made (at least 10 steps; all steps but the last if the run is shorter), so a run that fails
  early is judged against its own start.
  ``warning_sign`` names which (density / pcg / energy), ``warning_time_s`` when, and
  ``warning_lead_s`` = time reached - warning time for runs that did not complete. A warning in a
  completed run means the indicator crossed the threshold without the run failing (e.g. a resonant
  run whose density error legitimately grows).
"""
import numpy as np

DEFAULT_WARNING = {"baseline_fraction": 0.1, "factor": 3.0, "energy_fraction": 0.01}

COLUMNS = ["variant", "scene", "status", "status_reason", "end_time_s", "time_reached_s", "n_steps", "n_particles",
           "density_error_max", "volume_drift", "pcg_iterations_median", "pcg_iterations_max",
           "energy_gain_J_per_m", "tank_work_J_per_m", "energy_gain_over_tank_work", "energy_gain_over_Mgd",
           "tank_work_over_Mgd", "warning_sign", "warning_time_s", "warning_lead_s", "solver_wall_time_s",
           "job_wall_time_s", "description"]


def energy_scale(ds, scene):
    """M g d (J/m): fluid mass per metre (n_fluid rho0 d0^2) x gravity x fill depth."""
    d0 = scene["numerics"]["d0"]
    mass = float(ds.attrs["n_fluid"]) * scene["fluid"]["rho0"] * d0 * d0
    return mass * scene["gravity"] * scene["fluid"]["fill_depth"]


def first_warning(t, density, pcg, gain, mgd, warning=None):
    """``(sign, time)`` of the first warning sign (see the module docstring), ``("", nan)`` if none."""
    w = {**DEFAULT_WARNING, **(warning or {})}
    t, density, pcg, gain = (np.asarray(a, dtype=float) for a in (t, density, pcg, gain))
    if t.size == 0:
        return "", np.nan
    n_base = int(w["baseline_fraction"] * t.size)
    n_base = min(max(n_base, 10), max(t.size - 1, 1))
    after = np.arange(t.size) >= n_base
    candidates = []
    for sign, series in (("density", density), ("pcg", pcg)):
        base = np.nanmedian(series[:n_base])
        with np.errstate(invalid="ignore"):
            hit = after & ~(series <= w["factor"] * base)  # a NaN counts as a warning
        if hit.any():
            candidates.append((int(np.argmax(hit)), sign))
    with np.errstate(invalid="ignore"):
        hit = ~(gain <= w["energy_fraction"] * mgd)
    if hit.any():
        candidates.append((int(np.argmax(hit)), "energy"))
    if not candidates:
        return "", np.nan
    index, sign = min(candidates)
    return sign, float(t[index])


def run_metrics(ds, scene, warning=None):
    """The stability row of one run (a dict, keys as ``COLUMNS`` minus variant/scene/description/job time)."""
    n = ds.sizes.get("step", 0)
    t = ds["step_time"].values if n else np.zeros(0)

    def series(name):
        return ds[name].values.astype(float) if (n and name in ds) else np.zeros(0)

    density, pcg, volume = series("density_error_max"), series("pcg_iterations"), series("fluid_volume")
    gain, work = series("energy_gain"), series("tank_work")
    mgd = energy_scale(ds, scene) if int(ds.attrs.get("n_fluid", 0)) else np.nan

    def last(a):
        return float(a[-1]) if a.size else np.nan

    def reduce(f, a):
        return float(f(a)) if a.size else np.nan

    status = str(ds.attrs["status"])
    sign, when = first_warning(t, density, pcg, gain, mgd, warning)
    reached = float(ds.attrs["time_reached"])
    return {
        "status": status, "status_reason": str(ds.attrs.get("status_reason", "")),
        "end_time_s": float(scene["end_time"]), "time_reached_s": reached,
        "n_steps": int(ds.attrs.get("n_steps", 0)), "n_particles": int(ds.attrs.get("n_particles", 0)),
        "density_error_max": reduce(np.nanmax, density) if np.isfinite(density).any() else np.nan,
        "volume_drift": (volume[-1] / volume[0] - 1.0) if volume.size else np.nan,
        "pcg_iterations_median": reduce(np.median, pcg), "pcg_iterations_max": reduce(np.max, pcg),
        "energy_gain_J_per_m": last(gain), "tank_work_J_per_m": last(work),
        "energy_gain_over_tank_work": last(gain) / last(work) if work.size and last(work) != 0 else np.nan,
        "energy_gain_over_Mgd": last(gain) / mgd, "tank_work_over_Mgd": last(work) / mgd,
        "warning_sign": sign, "warning_time_s": when,
        "warning_lead_s": (reached - when) if (sign and status != "completed") else np.nan,
        "solver_wall_time_s": float(ds.attrs.get("wall_time_s", np.nan)),
    }
