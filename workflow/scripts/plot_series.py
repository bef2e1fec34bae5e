"""Snakemake adapter: time-history figures from collected scene datasets.

Kinds (config 'figures'): time_history (every wall condition and resolution of one scene, the paper's
figures 4 and 6), comparison (the selected run of several scenes, figure 8), density_ratio (each beta,
figure 10), body (trajectory, height and angle), hydrostatic (probes against the exact pressure).
Every probe panel overlays the experiment when data holds one and says "experiment not available"
otherwise (the hydrostatic figure shows the exact solution instead).
"""
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

sys.path.insert(0, str(Path(__file__).resolve().parent))
import plotting as P  # noqa: E402


def probes_of(spec, ds):
    return spec["probes"] or P.all_probes(ds)


def time_history(spec, datasets, config):
    scene = spec["scenes"][0]
    ds = datasets[scene]
    probes = probes_of(spec, ds)
    fig, axes = plt.subplots(len(probes), 1, figsize=(8, 2.8 * len(probes)), sharex=True, squeeze=False,
                             layout="constrained")
    points = P.sweep_points(ds)
    if "density_ratio" in ds.dims:
        beta = P.selected_point(ds, config)["density_ratio"]
        points = [p for p in points if p["density_ratio"] == beta]
    for ax, probe in zip(axes[:, 0], probes):
        series = P.probe_series(ds, probe)
        for point in points:
            ax.plot(ds["time"], series.sel(point), lw=1.0, label=P.point_label(point, ds), **P.point_style(point, ds))
        P.overlay_experiment(ax, config, scene, probe)
        ax.set_ylabel(P.probe_label(probe, series), fontsize=8)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # beside the data, never over it
    axes[-1, 0].set_xlabel(P.axis_label(ds["time"]))
    fig.suptitle(f"scene {scene}", fontsize=10)
    return fig


def comparison(spec, datasets, config):
    probes = spec["probes"] or P.all_probes(datasets[spec["scenes"][0]])
    fig, axes = plt.subplots(len(probes), 1, figsize=(8, 2.8 * len(probes)), sharex=True, squeeze=False,
                             layout="constrained")
    for ax, probe in zip(axes[:, 0], probes):
        for k, scene in enumerate(spec["scenes"]):
            ds = datasets[scene]
            point = P.selected_point(ds, config)
            series = P.probe_series(ds, probe)
            ax.plot(ds["time"], series.sel(point), lw=1.0, color=f"C{k}",
                    label=f"scene {scene}: {P.point_label(point, ds)}")
        P.overlay_experiment(ax, config, spec["scenes"][0], probe)
        ax.set_ylabel(P.probe_label(probe, series), fontsize=8)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # beside the data, never over it
    axes[-1, 0].set_xlabel("simulated time (s)")
    return fig


def density_ratio(spec, datasets, config):
    scene = spec["scenes"][0]
    ds = datasets[scene]
    probes = probes_of(spec, ds)
    fig, axes = plt.subplots(len(probes), 1, figsize=(8, 2.8 * len(probes)), sharex=True, squeeze=False,
                             layout="constrained")
    for ax, probe in zip(axes[:, 0], probes):
        series = P.probe_series(ds, probe)
        for k, beta in enumerate(ds["density_ratio"].values):
            point = P.selected_point(ds, config, beta=float(beta))
            ax.plot(ds["time"], series.sel(point), lw=1.0, color=f"C{k}", label=P.point_label(point, ds))
        P.overlay_experiment(ax, config, scene, probe)
        ax.set_ylabel(P.probe_label(probe, series), fontsize=8)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # beside the data, never over it
    axes[-1, 0].set_xlabel("simulated time (s)")
    return fig


def body(spec, datasets, config):
    scene = spec["scenes"][0]
    ds = datasets[scene]
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.4))
    betas = ds["density_ratio"].values if "density_ratio" in ds.dims else [None]
    geometry = P.scene_dict(ds)
    for k, beta in enumerate(betas):
        point = P.selected_point(ds, config, beta=None if beta is None else float(beta))
        sel = ds.sel(point)
        label = P.point_label(point, ds)
        axes[0].plot(sel["body_x"], sel["body_y"], color=f"C{k}", lw=1, label=label)
        axes[1].plot(ds["time"], sel["body_y"], color=f"C{k}", lw=1, label=label)
        axes[2].plot(ds["time"], np.degrees(sel["body_angle"]), color=f"C{k}", lw=1, label=label)
    axes[0].set_xlabel(P.axis_label(ds["body_x"]))
    axes[0].set_ylabel(P.axis_label(ds["body_y"]))
    axes[0].set_xlim(0, geometry["tank"]["length"])
    axes[0].set_ylim(0, geometry["tank"]["height"])
    axes[0].set_aspect("equal")
    axes[1].axhline(geometry["fluid"]["fill_depth"], color="0.5", lw=0.8, ls=":", label="still water level")
    axes[1].axhline(geometry["body"]["height"] / 2, color="0.3", lw=0.8, ls="--", label="resting on the bottom")
    axes[1].set_xlabel("simulated time (s)")
    axes[1].set_ylabel(P.axis_label(ds["body_y"]))
    axes[2].set_xlabel("simulated time (s)")
    axes[2].set_ylabel("body angle (degree)")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    return fig


def hydrostatic(spec, datasets, config):
    scene = spec["scenes"][0]
    ds = datasets[scene]
    geometry = P.scene_dict(ds)
    rho0, g, depth = geometry["fluid"]["rho0"], geometry["gravity"], geometry["fluid"]["fill_depth"]
    probes = probes_of(spec, ds)
    fig, axes = plt.subplots(len(probes), 1, figsize=(8, 2.5 * len(probes)), sharex=True, squeeze=False)
    for ax, probe in zip(axes[:, 0], probes):
        series = P.probe_series(ds, probe)
        for point in P.sweep_points(ds):
            ax.plot(ds["time"], series.sel(point), lw=1.0, label=P.point_label(point, ds), **P.point_style(point, ds))
        if probe in ds["pressure_probe"].values:
            exact = rho0 * g * (depth - float(ds["probe_y"].sel(pressure_probe=probe)))
        else:
            exact = depth
        ax.axhline(exact, color="k", lw=1.2, ls="-.", label="exact")
        ax.set_ylabel(P.probe_label(probe, series), fontsize=8)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # beside the data, never over it
    axes[-1, 0].set_xlabel("simulated time (s)")
    fig.suptitle(f"scene {scene}: exact p = rho0 g (d - y), d = {depth} m", fontsize=10)
    return fig


KINDS = {"time_history": time_history, "comparison": comparison, "density_ratio": density_ratio,
         "body": body, "hydrostatic": hydrostatic}


def main(smk):
    spec = smk.params.spec
    datasets = {}
    for scene, path in zip(spec["scenes"], smk.input.collected):
        with xr.open_dataset(path) as ds:
            datasets[scene] = ds.load()
    fig = KINDS[spec["kind"]](spec, datasets, smk.config)
    P.save(fig, [smk.output.png, smk.output.pdf])


main(snakemake)  # noqa: F821
