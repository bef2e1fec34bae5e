"""Scene files: loading, ``--set`` overrides, JSON-schema validation with defaults, and sanity checks.

A scene is a YAML file validated against ``schema/scene.schema.yaml``; every key missing from the file
takes the schema's documented default, and an unknown key, a wrong type or an impossible value is
refused with a :class:`SceneError` naming the key and the value.
"""
import copy
import warnings
from pathlib import Path

import jsonschema
import numpy as np
import yaml

SCHEMA_PATH = Path(__file__).with_name("schema") / "scene.schema.yaml"


class SceneError(ValueError):
    """A scene that cannot be run, with a message naming the offending key and value."""


def _with_defaults(validator_class):
    validate_properties = validator_class.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for key, subschema in properties.items():
                if "default" in subschema:
                    instance.setdefault(key, copy.deepcopy(subschema["default"]))
        yield from validate_properties(validator, properties, instance, schema)

    return jsonschema.validators.extend(validator_class, {"properties": set_defaults})


def load_schema():
    with open(SCHEMA_PATH) as f:
        return yaml.safe_load(f)


_Validator = _with_defaults(jsonschema.Draft202012Validator)


def _key(path):
    return ".".join(str(p) for p in path) or "<scene>"


def apply_override(scene, assignment):
    """Apply one ``KEY.PATH=VALUE`` override in place (VALUE parsed as YAML)."""
    if "=" not in assignment:
        raise SceneError(f"override {assignment!r} is not of the form key.path=value")
    path, text = assignment.split("=", 1)
    keys = path.strip().split(".")
    node = scene
    for depth, key in enumerate(keys[:-1]):
        if node.get(key) is None:
            node[key] = {}
        node = node[key]
        if not isinstance(node, dict):
            raise SceneError(f"override {path!r}: {'.'.join(keys[:depth + 1])} is not a section")
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError as err:
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        raise SceneError(f"override {path.strip()} = {text!r}: the value is not valid YAML ({problem})") from None
    if isinstance(value, str):  # YAML 1.1 reads 1e-6 (no dot) as a string
        try:
            value = float(value)
        except ValueError:
            pass
    node[keys[-1]] = value


def validate_scene(raw, base_dir=None):
    """Validate a scene mapping, fill in defaults, run the physical sanity checks; return a new dict."""
    if not isinstance(raw, dict):
        raise SceneError("a scene must be a mapping of keys to values")
    scene = copy.deepcopy(raw)
    errors = sorted(_Validator(load_schema()).iter_errors(scene), key=lambda e: list(e.absolute_path))
    if errors:
        lines = []
        for e in errors:
            if e.validator == "additionalProperties":
                lines.append(f"{_key(e.absolute_path)}: {e.message}")
            else:
                lines.append(f"{_key(e.absolute_path)} = {e.instance!r}: {e.message}")
        raise SceneError("invalid scene:\n  " + "\n  ".join(lines))
    _check_physics(scene, Path(base_dir) if base_dir else Path.cwd())
    _warn_of_lattice_rounding(scene)
    return scene


class SceneWarning(UserWarning):
    """A valid scene that will not run quite as written (a size the particle lattice rounds)."""


def lattice_size(size, d0):
    """The extent the lattice gives a tank side or a water depth of ``size``: ``d0`` times the number
    of cell centres ``(i + 1/2) d0`` strictly below it (:mod:`solver.geometry`'s rule), so a size on a
    half-integer multiple of ``d0`` rounds down."""
    i = np.arange(int(size / d0) + 2)
    return int(np.sum((i + 0.5) * d0 < size)) * d0


def _warn_of_lattice_rounding(scene):
    """Warn, naming the key, when the lattice changes a tank side, the water depth or the column width."""
    d0 = scene["numerics"]["d0"]
    sizes = [("tank.length", scene["tank"]["length"]), ("tank.height", scene["tank"]["height"]),
             ("fluid.fill_depth", scene["fluid"]["fill_depth"])]
    if scene["fluid"]["column_width"] is not None:
        sizes.append(("fluid.column_width", scene["fluid"]["column_width"]))
    for key, size in sizes:
        made = lattice_size(size, d0)
        if abs(made - size) > 1e-6 * size:
            warnings.warn(f"{key} = {size} m is not a multiple of numerics.d0 = {d0} m: the particles sit on "
                          f"a lattice of spacing d0, so the run has {made:.6g} m", SceneWarning, stacklevel=3)


def load_scene(source, overrides=()):
    """Load a scene from a YAML path or a mapping, apply ``overrides`` and validate it."""
    base_dir = None
    if isinstance(source, (str, Path)):
        path = Path(source)
        if not path.is_file():
            raise SceneError(f"scene file {str(path)!r} does not exist")
        with open(path) as f:
            try:
                raw = yaml.safe_load(f)
            except yaml.YAMLError as err:
                raise SceneError(f"scene file {str(path)!r} is not valid YAML: {err}") from err
        base_dir = path.parent
    else:
        raw = copy.deepcopy(source)
    if not isinstance(raw, dict):
        raise SceneError("a scene must be a mapping of keys to values")
    for assignment in overrides:
        apply_override(raw, assignment)
    return validate_scene(raw, base_dir)


def _check_physics(scene, base_dir):
    length, height = scene["tank"]["length"], scene["tank"]["height"]
    fluid, num = scene["fluid"], scene["numerics"]
    d0 = num["d0"]

    def refuse(key, value, why):
        raise SceneError(f"{key} = {value!r}: {why}")

    if fluid["fill_depth"] > height:
        refuse("fluid.fill_depth", fluid["fill_depth"], f"above the tank height {height} m")
    if fluid["column_width"] is not None and fluid["column_width"] > length:
        refuse("fluid.column_width", fluid["column_width"], f"wider than the tank length {length} m")
    if abs(fluid["initial_surface_amplitude"]) >= min(fluid["fill_depth"], height - fluid["fill_depth"] + 1e-12):
        refuse("fluid.initial_surface_amplitude", fluid["initial_surface_amplitude"],
               "the tilted surface would leave the water or the tank")
    for key, size in (("tank.length", length), ("tank.height", height), ("fluid.fill_depth", fluid["fill_depth"])):
        if size < 2 * d0:
            refuse(key, size, f"smaller than two particle spacings (numerics.d0 = {d0})")

    exc = scene["excitation"]
    if exc["type"] in ("sine", "one_minus_cos") and (exc["amplitude"] == 0 or exc["omega"] == 0):
        refuse("excitation", exc, f"type {exc['type']} needs a non-zero amplitude and omega")
    if exc["type"] == "csv":
        if not exc["file"]:
            refuse("excitation.file", exc["file"], "type csv needs a file")
        path = Path(exc["file"])
        path = path if path.is_absolute() else base_dir / path
        if not path.is_file():
            refuse("excitation.file", exc["file"], f"no such file ({path})")
        from .excitation import read_motion_csv

        try:
            data = read_motion_csv(path)
        except ValueError as err:
            refuse("excitation.file", exc["file"], f"not a CSV of numbers time_s, x_m after one header line ({err})")
        if data.shape[1] < 2 or data.shape[0] < 4:
            refuse("excitation.file", exc["file"], "needs at least 4 rows of time_s, x_m")
        if np.any(np.diff(data[:, 0]) <= 0):
            bad = int(np.flatnonzero(np.diff(data[:, 0]) <= 0)[0]) + 1
            refuse("excitation.file", exc["file"], f"time is not strictly increasing at data row {bad + 1}")
        exc["file"] = str(path.resolve())

    baffle = scene["baffle"]
    if baffle is not None:
        if not (baffle["thickness"] / 2 < baffle["x"] < length - baffle["thickness"] / 2):
            refuse("baffle.x", baffle["x"], f"the baffle must stand inside the tank (0, {length})")
        if baffle["thickness"] < d0:
            refuse("baffle.thickness", baffle["thickness"], f"thinner than one particle spacing (numerics.d0 = {d0})")
        if baffle["height"] >= height:
            refuse("baffle.height", baffle["height"], f"reaches the tank roof ({height} m)")
        from .geometry import baffle_faces, dummy_layers

        left, right, _ = baffle_faces(baffle, d0)
        columns = round((right - left) / d0)
        if columns % 2:  # the mid-plane would run through a column, which both faces' stacks would then own
            refuse("baffle.thickness", baffle["thickness"], f"covers {columns} lattice columns at baffle.x = "
                   f"{baffle['x']} and numerics.d0 = {d0}; it must cover an even number (move it or change it)")
        if columns > 2 * dummy_layers(scene):
            refuse("baffle.thickness", baffle["thickness"], f"covers {columns} lattice columns, more than the two "
                   f"faces' {dummy_layers(scene)} dummy columns each fill (numerics.d0 = {d0})")

    body = scene["body"]
    if body is not None:
        xc, yc = body["center"]
        w2, h2 = body["width"] / 2, body["height"] / 2
        if xc - w2 < 0 or xc + w2 > length or yc - h2 < 0 or yc + h2 > height:
            refuse("body.center", body["center"], "the body does not fit inside the tank")
        if yc - h2 > fluid["fill_depth"]:
            refuse("body.center", body["center"], f"the body is outside the water (its bottom is above the "
                                                  f"fill depth {fluid['fill_depth']} m)")
        if body["width"] < 1.5 * d0 or body["height"] < 1.5 * d0:
            refuse("body", [body["width"], body["height"]], f"needs at least two particles across and up "
                                                            f"(numerics.d0 = {d0}) to turn")
        if baffle is not None and (abs(xc - baffle["x"]) < w2 + baffle["thickness"] / 2
                                   and yc - h2 < baffle["height"]):
            refuse("body.center", body["center"], "the body overlaps the baffle")

    names = [p["name"] for kind in ("pressure", "elevation", "front") for p in scene["probes"][kind]]
    if len(set(names)) != len(names):
        refuse("probes", names, "probe names must be unique across pressure, elevation and front")
    for kind in ("pressure", "elevation"):
        for k, probe in enumerate(scene["probes"][kind]):
            x, y = probe["x"], probe.get("y", 0.0)
            if not (0.0 <= x <= length and 0.0 <= y <= height):
                refuse(f"probes.{kind}[{k}] ({probe['name']})", [x, y] if kind == "pressure" else x,
                       f"outside the tank [0, {length}] x [0, {height}]")
            if baffle is not None and abs(x - baffle["x"]) < baffle["thickness"] / 2 and y < baffle["height"]:
                refuse(f"probes.{kind}[{k}] ({probe['name']})", [x, y], "inside the baffle")
    for t in scene["output"]["snapshot_times"]:
        if t > scene["end_time"]:
            refuse("output.snapshot_times", t, f"after end_time {scene['end_time']}")


def reference_table():
    """The scene reference as a Markdown table (key, default, meaning), generated from the schema."""
    required = {"name", "end_time", "length", "height", "fill_depth", "width", "density_ratio", "center", "x", "y"}
    lines = ["| key | default | meaning |", "|---|---|---|"]

    def walk(props, prefix):
        for key, spec in props.items():
            kind = spec.get("type")
            text = " ".join(spec.get("description", "").split()).replace("|", "\\|")  # a bare | splits a cell
            if kind == "object" or (isinstance(kind, list) and "object" in kind):
                lines.append(f"| `{prefix}{key}` | {'null' if isinstance(kind, list) else ''} | {text} |")
                walk(spec.get("properties", {}), f"{prefix}{key}.")
                continue
            default = spec.get("default", "*required*" if key in required else "")
            default = "null" if default is None else default  # as a scene file writes it
            if "enum" in spec:
                default = f"{default} (one of {', '.join(map(str, spec['enum']))})"
            lines.append(f"| `{prefix}{key}` | {default} | {text} |")

    walk(load_schema()["properties"], "")
    return "\n".join(lines)
