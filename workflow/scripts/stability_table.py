"""Snakemake adapter: the stability table (CSV + Markdown), one row per variant (stability.py defines
the columns and the first warning sign)."""
import sys
from pathlib import Path

import pandas as pd
import xarray as xr

sys.path.insert(0, str(Path(__file__).resolve().parent))
import stability as S  # noqa: E402
import study  # noqa: E402
from tableio import write  # noqa: E402


def main(smk):
    config = smk.config
    stab = config["stability"]
    rows = []
    for variant, nc, bench in zip(smk.params.variants, smk.input.runs, smk.input.benchmarks):
        spec = stab["variants"][variant]
        scene = study.resolve_scene(config, spec["scene"], {}, variant)
        with xr.open_dataset(nc) as ds:
            row = S.run_metrics(ds.load(), scene, stab["warning"])
            job = study.job_wall_time(study.read_benchmark(bench), ds.attrs["wall_time_s"])
        overrides = ", ".join(f"{k}={v}" for k, v in (spec.get("set") or {}).items())
        shared = smk.params.shared.get(variant)
        rows.append({"variant": variant, "scene": spec["scene"], **row, "job_wall_time_s": job,
                     "description": (spec.get("description") or "") + (f" [{overrides}]" if overrides else "")
                     + (f" (the study's run {shared})" if shared else "")})
    frame = pd.DataFrame(rows, columns=S.COLUMNS)
    w = stab["warning"]
    notes = [
        f"Variants of the paper's scenes at d0 = {stab['d0']} m (config `stability`). Status: completed, or "
        "diverged with the solver's reason at the time reached. Worst density error: max over steps of "
        "max |rho/rho0 - 1| (interior fluid). Volume drift: fluid volume last / first - 1. Energy: "
        "energy_gain = mechanical energy - start value - tank work (J/m), also over the tank work and over "
        "M g d (fluid mass x g x fill depth).",
        f"First warning sign: the first step time where density_error_max or pcg_iterations exceeds "
        f"{w['factor']} x its median over the first {w['baseline_fraction']:.0%} of the run's steps (at least 10; "
        f"checked after that window), or energy_gain exceeds {w['energy_fraction']} x M g d; `warning_sign` says which, "
        "`warning_lead_s` how long before the divergence it came.",
    ]
    write(frame, smk.output.csv, smk.output.md, "Stability study", notes)
    bad = frame[frame["status"] != "completed"]
    Path(smk.log[0]).write_text(f"{len(frame)} variants, {len(bad)} not completed: {list(bad['variant'])}\n")


main(snakemake)  # noqa: F821
