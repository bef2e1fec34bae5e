"""Draw a scene's initial particles, probes, gauges (wave and surge-front) and body, to check a scene
before running it."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .geometry import build_particles  # noqa: E402
from .particles import BODY, FLUID, WALL  # noqa: E402


def draw_scene(scene, path):
    pa = build_particles(scene)
    length, height = scene["tank"]["length"], scene["tank"]["height"]
    span = length + 2 * 4 * scene["numerics"]["d0"]
    fig, ax = plt.subplots(figsize=(8, 8 * (height + 0.1) / (length + 0.1)), constrained_layout=True)
    size = (0.6 * scene["numerics"]["d0"] / span * 8 * 72) ** 2  # marker area (pt^2) of about 0.6 d0
    for kind, colour, label in ((FLUID, "tab:blue", "fluid"), (WALL, "0.5", "wall dummies"),
                                (BODY, "tab:orange", "body")):
        m = pa.kind == kind
        if m.any():
            ax.scatter(pa.x[m], pa.y[m], s=size, c=colour, label=f"{label} ({int(m.sum())})", linewidths=0)
    for probe in scene["probes"]["pressure"]:
        ax.plot(probe["x"], probe["y"], "r^", ms=8)
        ax.annotate(probe["name"], (probe["x"], probe["y"]), xytext=(5, 5), textcoords="offset points", color="r")
    for gauge in scene["probes"]["elevation"]:
        ax.axvline(gauge["x"], color="g", ls="--", lw=1)
        ax.annotate(gauge["name"], (gauge["x"], height), xytext=(3, -12), textcoords="offset points", color="g")
    d0 = scene["numerics"]["d0"]
    for front in scene["probes"]["front"]:  # the floor layer it searches for the water's front
        ax.fill_between([0.0, length], 0.0, front["floor_layer_d0"] * d0, color="m", alpha=0.25, lw=0)
        ax.annotate(f"{front['name']} (floor layer)", (length, front["floor_layer_d0"] * d0), xytext=(-5, 3),
                    textcoords="offset points", color="m", ha="right")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{scene['name']}: d0 = {scene['numerics']['d0']} m, {pa.n} particles")
    ax.legend(loc="upper right", fontsize="small", markerscale=4)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
