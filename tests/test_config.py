"""Scene files: defaults, overrides, and one test per kind of mistake (each names the key and value)."""
import re
import subprocess
import sys

import numpy as np
import pytest
import yaml

from solver.config import SceneError, load_scene

from conftest import ROOT, SCENES

ALL_SCENES = sorted(SCENES.glob("*.yaml"))


def base():
    with open(SCENES / "E_free_sloshing.yaml") as f:
        return yaml.safe_load(f)


@pytest.mark.parametrize("path", ALL_SCENES, ids=lambda p: p.stem)
def test_every_scene_file_validates(path):
    scene = load_scene(path)
    assert scene["numerics"]["d0"] > 0 and scene["end_time"] > 0


def test_defaults_are_filled_in():
    scene = load_scene(base())
    num = scene["numerics"]
    assert num["h_over_d0"] == 1.2 and num["pcg_tolerance"] == 1e-9 and num["wall_pressure"] == "neumann"
    assert scene["body"] is None and scene["baffle"] is None


def test_overrides_reach_nested_keys():
    scene = load_scene(SCENES / "C_floating_body.yaml", ["numerics.d0=0.005", "body.density_ratio=1.25",
                                                         "output.snapshot_times=[0.5, 1.0]"])
    assert scene["numerics"]["d0"] == 0.005 and scene["body"]["density_ratio"] == 1.25
    assert scene["output"]["snapshot_times"] == [0.5, 1.0]


def refused(raw, *words, overrides=()):
    with pytest.raises(SceneError) as err:
        load_scene(raw, overrides)
    for word in words:
        assert word in str(err.value), str(err.value)
    return str(err.value)


def test_unknown_key():
    raw = base()
    raw["numerics"] = {"d00": 0.01}
    refused(raw, "numerics", "d00")


def test_unknown_key_from_override():
    refused(base(), "numerics", "alfa", overrides=["numerics.alfa=0.1"])


def test_override_that_is_not_yaml():
    refused(base(), "numerics.d0", "[0.01", overrides=["numerics.d0=[0.01"])


def test_wrong_type():
    raw = base()
    raw["numerics"] = {"d0": "fine"}
    refused(raw, "numerics.d0", "'fine'")


@pytest.mark.parametrize("d0", [0.0, -0.01])
def test_zero_or_negative_d0(d0):
    refused(base(), "numerics.d0", str(d0), overrides=[f"numerics.d0={d0}"])


def test_negative_length():
    raw = base()
    raw["tank"]["length"] = -0.6
    refused(raw, "tank.length", "-0.6")


def test_unknown_enum_value():
    refused(base(), "numerics.wall_pressure", "robin", overrides=["numerics.wall_pressure=robin"])


def test_fill_above_tank():
    refused(base(), "fluid.fill_depth", "0.7", overrides=["fluid.fill_depth=0.7"])


def test_probe_outside_tank():
    raw = base()
    raw["probes"]["pressure"].append({"name": "Pout", "x": 0.7, "y": 0.1})
    refused(raw, "probes.pressure[1]", "Pout", "outside the tank")


def test_probe_names_are_unique_across_kinds():
    raw = base()
    raw["probes"]["front"] = [{"name": raw["probes"]["pressure"][0]["name"]}]
    refused(raw, "probes", raw["probes"]["pressure"][0]["name"], "unique")


def test_front_gauge_with_a_negative_floor_layer():
    raw = base()
    raw["probes"]["front"] = [{"name": "front", "floor_layer_d0": -1.0}]
    refused(raw, "floor_layer_d0", "-1.0")


def test_probe_inside_baffle():
    with open(SCENES / "D_baffle.yaml") as f:
        raw = yaml.safe_load(f)
    raw["probes"]["pressure"].append({"name": "Pin", "x": 0.3, "y": 0.05})
    refused(raw, "Pin", "inside the baffle")


def test_body_outside_water():
    refused(load_scene_raw("C_floating_body.yaml"), "body.center", "outside the water",
            overrides=["body.center=[0.3, 0.5]"])


def test_missing_required_key():
    raw = base()
    del raw["end_time"]
    refused(raw, "end_time")


def test_csv_excitation_with_non_monotonic_time(tmp_path):
    path = tmp_path / "motion.csv"
    path.write_text("# source: test\ntime_s,x_m\n0,0\n0.1,0.001\n0.05,0.002\n0.2,0.003\n0.3,0.0\n")
    raw = base()
    raw["excitation"] = {"type": "csv", "file": str(path)}
    refused(raw, "excitation.file", "not strictly increasing")


@pytest.mark.parametrize("header", ["time_s,x_m\n", ""])
def test_a_motion_file_keeps_its_first_row_with_or_without_a_header(tmp_path, header):
    from solver.excitation import read_motion_csv

    path = tmp_path / "motion.csv"
    path.write_text(f"# comment\n{header}0,0.0\n0.1,0.001\n0.2,0.003\n")
    np.testing.assert_array_equal(read_motion_csv(path), [[0, 0.0], [0.1, 0.001], [0.2, 0.003]])


def test_sine_without_amplitude():
    refused(base(), "excitation", "non-zero amplitude", overrides=["excitation.amplitude=0"])


def test_cli_validate_reports_the_key():
    out = subprocess.run([sys.executable, "-m", "solver", "validate", str(SCENES / "E_free_sloshing.yaml"),
                          "--set", "numerics.d0=-1"], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 2 and "numerics.d0" in out.stderr and "-1" in out.stderr


def load_scene_raw(name):
    with open(SCENES / name) as f:
        return yaml.safe_load(f)


def test_readme_documents_every_scene_key():
    from solver.config import load_schema

    readme = (ROOT / "README.md").read_text()

    def keys(props, prefix=""):
        for k, v in props.items():
            yield prefix + k
            yield from keys(v.get("properties", {}), prefix + k + ".")

    missing = [k for k in keys(load_schema()["properties"]) if f"`{k}`" not in readme]
    assert not missing, f"README's scene reference lacks {missing}"


def test_readme_scene_reference_is_the_generated_table():
    """The README's table is `python -m solver reference`'s output as it stands (rerun it and paste
    after editing the schema); a bare | in a description would split its cell, so it is escaped."""
    from solver.config import reference_table

    table = reference_table()
    assert table in (ROOT / "README.md").read_text()
    assert all(len(re.sub(r"\\\|", "", row).split("|")) == 5 for row in table.splitlines())


def _github_anchor(heading):
    """GitHub's id for a Markdown heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def test_documentation_links_resolve():
    """Every relative link in README.md and docs/*.md names a file that exists and, after '#', one of
    its headings, so moving a section cannot leave a dangling link."""
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    broken = []
    for page in pages:
        for target in re.findall(r"\]\(([^)\s]+)\)", page.read_text()):
            if re.match(r"[a-z]+://", target):
                continue
            path, _, anchor = target.partition("#")
            dest = (page.parent / path).resolve() if path else page
            if not dest.exists():
                broken.append(f"{page.name}: {target} (no such file)")
            elif anchor and dest.suffix == ".md":
                headings = re.findall(r"^#+ (.+)$", dest.read_text(), flags=re.M)
                if anchor not in {_github_anchor(h) for h in headings}:
                    broken.append(f"{page.name}: {target} (no such heading)")
    assert not broken, broken


def test_readme_code_map_names_what_exists():
    """Every ``module.py``: ``name`` in the README's "Where the code is" table is defined in that
    module of the solver package, and every ``Simulation.name`` in ``Simulation``, so a rename cannot
    leave the map pointing at nothing."""
    import importlib

    from solver.simulation import Simulation

    readme = (ROOT / "README.md").read_text()
    section = readme.split("### Where the code is", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in section.splitlines() if line.startswith("| ") and "---" not in line][1:]
    missing, named = [], 0
    for row in rows:
        cell = row.split("|")[2]
        for part in cell.split(";"):
            found = re.match(r"\s*`(\w+)\.py`: (.*)", part)
            names = re.findall(r"`(\w+)`", found.group(2)) if found else []
            module = importlib.import_module(f"solver.{found.group(1)}") if found else None
            missing += [f"{found.group(1)}.{n}" for n in names if not hasattr(module, n)]
            named += len(names)
        for attr in re.findall(r"`Simulation\.(\w+)`", cell):
            missing += [] if hasattr(Simulation, attr) else [f"Simulation.{attr}"]
            named += 1
    assert named >= 20, f"the code map names only {named} functions: is the table still there?"
    assert not missing, f"the README's code map names what does not exist: {missing}"


def test_baffle_over_an_odd_number_of_columns():
    raw = yaml.safe_load(open(SCENES / "D_baffle.yaml"))
    raw["baffle"] = {"x": 0.305, "height": 0.15, "thickness": 0.03}
    refused(raw, "baffle.thickness", "3 lattice columns", "even number")


def test_baffle_thicker_than_its_dummy_stacks():
    raw = yaml.safe_load(open(SCENES / "D_baffle.yaml"))
    raw["baffle"] = {"x": 0.3, "height": 0.15, "thickness": 0.1}
    refused(raw, "baffle.thickness", "10 lattice columns", "dummy columns")


@pytest.mark.parametrize("length, height, fill, columns, rows", [
    (0.6, 0.6, 0.3, 30, 15), (0.61, 0.6, 0.3, 30, 15), (0.45, 0.6, 0.2, 22, 10), (0.47, 0.6, 0.29, 23, 14),
    (0.6, 0.61, 0.61, 30, 30)])
def test_no_water_particle_sits_on_a_wall_whatever_the_tank_size(length, height, fill, columns, rows):
    """A tank side on a half-integer multiple of d0 (0.61 m at d0 = 0.02) puts a lattice line on the wall
    face: the wall owns it, so that side becomes round-down(L / d0) d0 and no water particle coincides
    with (or comes closer than d0 to) a dummy."""
    from scipy.spatial import cKDTree
    from solver.geometry import build_particles
    from solver.particles import FLUID, WALL
    scene = load_scene(SCENES / "hydrostatic.yaml", ["numerics.d0=0.02", f"tank.length={length}",
                                                     f"tank.height={height}", f"fluid.fill_depth={fill}"])
    pa = build_particles(scene)
    water = np.c_[pa.x[pa.kind == FLUID], pa.y[pa.kind == FLUID]]
    wall = np.c_[pa.x[pa.kind == WALL], pa.y[pa.kind == WALL]]
    gap, _ = cKDTree(wall).query(water)
    assert gap.min() > 0.02 * (1 - 1e-9)
    assert water.shape[0] == columns * rows


def test_a_size_the_lattice_rounds_is_named_in_a_warning():
    """A tank side or a depth that is not a multiple of d0 runs as the lattice makes it; the scene
    loads, with a warning naming the key, the size asked for and the size the run has."""
    import warnings
    from solver.config import SceneWarning
    with pytest.warns(SceneWarning, match=r"tank.length = 0.61 m .* the run has 0.6 m"):
        load_scene(SCENES / "hydrostatic.yaml", ["numerics.d0=0.02", "tank.length=0.61"])
    with pytest.warns(SceneWarning, match=r"fluid.fill_depth = 0.295 m .* the run has 0.29 m"):
        load_scene(SCENES / "hydrostatic.yaml", ["numerics.d0=0.01", "fluid.fill_depth=0.295"])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_scene(SCENES / "A_high_fill.yaml", ["numerics.d0=0.005"])


def test_body_of_one_particle_across():
    raw = yaml.safe_load(open(SCENES / "C_floating_body.yaml"))
    refused(raw, "body", "two particles", overrides=["numerics.d0=0.025"])


def test_csv_excitation_limits_the_time_step_by_its_acceleration(tmp_path):
    """A tank motion read from a CSV (a sampled A sin wt) has the acceleration bound of the formula, so
    the time step's force limit sees it (it saw none: amplitude and omega are 0 for a CSV)."""
    from solver.excitation import Excitation

    t = np.linspace(0.0, 2.0, 2001)
    path = tmp_path / "motion.csv"
    np.savetxt(path, np.c_[t, 0.01 * np.sin(7.4 * t)], delimiter=",", header="time_s,x_m", comments="")
    csv = Excitation({"type": "csv", "file": str(path), "amplitude": 0.0, "omega": 0.0})
    sine = Excitation({"type": "sine", "amplitude": 0.01, "omega": 7.4})
    assert csv.max_acceleration == pytest.approx(sine.max_acceleration, rel=1e-2)  # natural spline ends
    assert sine.max_acceleration == pytest.approx(0.01 * 7.4**2)


@pytest.mark.parametrize("path", ALL_SCENES, ids=lambda p: p.stem)
def test_show_draws_every_scene(tmp_path, path):
    """``python -m solver show`` draws each scene's layout at its own d0."""
    png = tmp_path / f"{path.stem}.png"
    out = subprocess.run([sys.executable, "-m", "solver", "show", str(path), "-o", str(png)], cwd=ROOT,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
