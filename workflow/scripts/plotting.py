"""Shared plotting helpers: run selection in collected datasets, labels from long_name/units,
experiment overlays, and saving PNG + PDF."""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402
import yaml  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import study  # noqa: E402

BC_COLOURS = {"neumann": "tab:blue", "dirichlet": "tab:red", "hydrostatic": "tab:green"}
STYLES = ["-", "--", ":", "-."]


def axis_label(da):
    units = da.attrs.get("units")
    name = da.attrs.get("long_name", da.name)
    return f"{name} ({units})" if units and units != "1" else name


def probe_label(probe, series):
    """A short axis label for one probe's series: ``P1: pressure (Pa)`` (the long name is in the caption)."""
    units = series.attrs.get("units")
    return f"{probe}: {series.name} ({units})" if units and units != "1" else f"{probe}: {series.name}"


# (coordinate, variable) of each probe kind; a scene without surge-front gauges has no front_gauge
PROBE_KINDS = [("pressure_probe", "pressure"), ("gauge", "elevation"), ("front_gauge", "surge_front")]


def probe_series(ds, probe):
    """The variable holding ``probe`` (pressure probe, wave gauge or surge-front gauge), selected at it."""
    for coord, var in PROBE_KINDS:
        if coord in ds.coords and probe in ds[coord].values:
            return ds[var].sel({coord: probe})
    raise KeyError(f"scene {ds.attrs['scene_name']}: no probe or gauge named {probe!r} (it has {all_probes(ds)})")


def all_probes(ds):
    return [str(p) for coord, _ in PROBE_KINDS if coord in ds.coords for p in ds[coord].values]


def sweep_points(ds):
    """Every combination of the dataset's sweep dimensions as a dict for ``.sel``."""
    dims = ds.attrs["sweep_dimensions"].split()
    points = [{}]
    for dim in dims:
        points = [{**p, dim: v} for p in points for v in ds[dim].values]
    return points


def selected_point(ds, config, beta=None):
    """The selected run of a collected scene: config 'select' wall condition, finest d0, beta."""
    point = {}
    dims = ds.attrs["sweep_dimensions"].split()
    if "wall_pressure" in dims:
        point["wall_pressure"] = study.selected_bc(config, ds.attrs["scene_name"], ds["wall_pressure"].values)
    if "d0" in dims:
        point["d0"] = float(ds["d0"].min())
    if "density_ratio" in dims:
        want = config["select"]["beta"] if beta is None else beta
        values = ds["density_ratio"].values
        point["density_ratio"] = float(values[np.argmin(np.abs(values - want))])
    if "linear_solver" in dims:
        point["linear_solver"] = str(ds["linear_solver"].values[0])
    return point


def point_label(point, ds=None):
    parts = []
    for dim, value in point.items():
        if dim == "wall_pressure":
            parts.append(study.BC_LABELS.get(str(value), str(value)))
        elif dim == "d0":
            parts.append(f"d0 = {float(value):g} m")
        elif dim == "density_ratio":
            parts.append(f"beta = {float(value):g}")
        else:
            parts.append(str(value))
    if ds is not None:
        status = str(ds["status"].sel(point).values)
        if status != "completed":
            parts.append(f"[{status} at {float(ds['time_reached'].sel(point)):.2f} s]")
    return ", ".join(parts)


def point_style(point, ds):
    colour = BC_COLOURS.get(str(point.get("wall_pressure", "neumann")), "k")
    style = "-"
    if "d0" in point and "d0" in ds.dims:
        order = sorted(float(v) for v in ds["d0"].values)
        style = STYLES[order.index(float(point["d0"])) % len(STYLES)]
    return {"color": colour, "linestyle": style}


def overlay_experiment(ax, config, scene, probe):
    """Plot the experimental series if there is one; otherwise say so on the axes. Returns it or None."""
    spec = study.experiment_specs(config, scene).get(probe)
    if spec is None:
        ax.text(0.98, 0.95, "experiment not available", transform=ax.transAxes, ha="right", va="top",
                fontsize=8, color="0.4", bbox={"facecolor": "white", "edgecolor": "0.7", "alpha": 0.8})
        return None
    t, v = study.read_experiment(spec)
    ax.plot(t, v, "k.", markersize=3, label=spec["label"], zorder=5)
    return t, v


def scene_dict(ds):
    return yaml.safe_load(ds.attrs["scene"])


def draw_particles(ax, ds, k, norm, size=None):
    kind = ds["particle_kind"].values
    x, y, p = (ds[f"particle_{v}"].isel(snapshot=k).values for v in ("x", "y", "p"))
    wall = kind == 1
    size = size or max(0.5, 60.0 * float(ds["d0"]) ** 2 / 0.01 ** 2 * 0.05)
    ax.scatter(x[wall], y[wall], s=size, c="0.75", marker="s", linewidths=0)
    moving = ~wall
    art = ax.scatter(x[moving], y[moving], s=size, c=p[moving], cmap="viridis", norm=norm, linewidths=0)
    body = kind == 2
    if body.any():
        ax.scatter(x[body], y[body], s=size, facecolors="none", edgecolors="k", linewidths=0.3)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return art


def run_label(ds):
    parts = [study.BC_LABELS.get(str(ds["wall_pressure"].values), "")]
    parts.append(f"d0 = {float(ds['d0']):g} m")
    if "density_ratio" in ds.coords:
        parts.append(f"beta = {float(ds['density_ratio']):g}")
    if ds.attrs["status"] != "completed":
        parts.append(f"[{ds.attrs['status']} at {float(ds.attrs['time_reached']):.2f} s]")
    return f"{ds.attrs.get('scene_name', '')}\n" + ", ".join(parts)


def cost_panels(rows, value, group_by, ylabel, outputs, title=None, tolerance=None):
    """Error against cost: one panel per ``group_by`` key, ``rows[value]`` against the job wall time,
    marker by wall condition, colour by d0, hollow when the run did not complete, a grey line from the
    coarse run to the fine one of the same settings, and a dashed line at ``rows[tolerance]`` if given.
    ``title(key, group)`` names a panel (default: the key's parts)."""
    usable = rows[np.isfinite(rows[value].astype(float))] if len(rows) else rows
    panels = usable.groupby(group_by, sort=False) if len(usable) else []
    n = max(len(panels), 1)
    cols = min(3, n)
    nrows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.2 * nrows), squeeze=False)
    d0s = sorted(rows["d0"].dropna().unique()) if len(rows) else []
    markers = {"neumann": "o", "dirichlet": "s", "hydrostatic": "^"}
    for ax, (key, group) in zip(axes.ravel(), panels):
        key = key if isinstance(key, tuple) else (key,)
        settings = [group["bc"]] + ([group["beta"].fillna(-1.0)] if "beta" in group else [])
        for _, path in group.groupby(settings):
            path = path.sort_values("d0", ascending=False)
            if len(path) > 1:
                ax.plot(path["job_wall_time_s"], path[value], color="0.75", lw=0.8, zorder=1)
        for _, r in group.iterrows():
            colour = f"C{d0s.index(r['d0']) if r['d0'] in d0s else 0}"
            face = colour if r["status"] == "completed" else "none"
            ax.scatter(r["job_wall_time_s"], r[value], marker=markers.get(r["bc"], "x"), edgecolors=colour,
                       facecolors=face, zorder=2)
        if tolerance is not None and np.isfinite(group[tolerance].astype(float)).any():
            ax.axhline(float(group[tolerance].max()), color="k", ls="--", lw=0.8, zorder=0)
        ax.set_title(title(key, group) if title else ", ".join(str(k) for k in key), fontsize=8)
        ax.set_xlabel("job wall time (s)")
        ax.set_ylabel(ylabel)
        walls = group["job_wall_time_s"].to_numpy(float)
        if (walls > 0).all() and walls.max() > 10 * walls.min():
            ax.set_xscale("log")
            ax.xaxis.set_minor_formatter(NullFormatter())  # the minor labels of a short decade overlap
        errs = group[value].to_numpy(float)
        if (errs > 0).all() and errs.max() > 10 * errs.min():
            ax.set_yscale("log")
            ax.yaxis.set_minor_formatter(NullFormatter())
    for ax in axes.ravel()[len(panels):]:
        ax.axis("off")
    if len(panels) == 0:
        axes[0, 0].text(0.5, 0.5, "no run with a finite error", ha="center", va="center")
    present = set(usable["bc"]) if len(usable) else set()
    handles = [plt.Line2D([], [], ls="", marker=m, color="k", label=study.BC_LABELS.get(b, b))
               for b, m in markers.items() if b in present]
    handles += [plt.Line2D([], [], ls="", marker="o", color=f"C{k}", label=f"d0 = {d:g} m") for k, d in enumerate(d0s)]
    handles += [plt.Line2D([], [], ls="", marker="o", mfc="none", color="k", label="not completed"),
                plt.Line2D([], [], color="0.75", lw=0.8, label="same settings, d0 refined")]
    if tolerance is not None:
        handles.append(plt.Line2D([], [], color="k", ls="--", lw=0.8, label="tolerance"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=7, bbox_to_anchor=(0.5, -0.02))
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    save(fig, outputs)


def save(fig, outputs):
    """Save to every output path (PNG and PDF)."""
    for path in outputs:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(fig)
