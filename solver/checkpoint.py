"""Checkpoints: the complete state of a run, written atomically, so a killed run resumes exactly.

A checkpoint holds the particle arrays, the time and step count, the rigid body, the linear solver's
reused state (``amg_pcg``'s hierarchy and its age), the timers and everything recorded so far,
together with the resolved scene it belongs to. Resuming from it
replays the very same steps as an uninterrupted run (every kernel is deterministic), so the result
matches it to the last bit. A checkpoint of another scene (say, the same file after an edit) or of
other solver code (any change to a file of the package since it was written) is never used: it is
removed with a warning and the run starts afresh, so that no run mixes two versions of the solver.
"""
import functools
import hashlib
import os
import pickle
import tempfile
import warnings
from pathlib import Path

import yaml

FORMAT = 2  # 2: with the linear solver's state


def scene_key(scene):
    return yaml.safe_dump(scene, sort_keys=True)


def source_hash(package):
    """SHA-256 (hex) of a package's source and schema files (``*.py``, ``*.yaml``: path and content).

    The study's ``solver_fingerprint`` (workflow/scripts/study.py) is its first 16 digits: it loads this
    module by path, without importing the package, so that a run file's rerun trigger and its
    checkpoint agree on what counts as other solver code. This module needs only the standard library
    and PyYAML.
    """
    digest = hashlib.sha256()
    for path in sorted(p for p in Path(package).rglob("*") if p.suffix in (".py", ".yaml")
                       and "__pycache__" not in p.parts):
        digest.update(path.relative_to(package).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


@functools.lru_cache(maxsize=1)
def code_key():
    """:func:`source_hash` of the solver package as this process loaded it."""
    return source_hash(Path(__file__).resolve().parent)


def save(path, sim, rec, wall_time):
    """Write the state of ``sim`` and ``rec`` to ``path`` through a temporary file and a rename."""
    pa = sim.particles
    state = {
        "format": FORMAT, "scene": scene_key(sim.scene), "code": code_key(), "wall_time": wall_time,
        "t": sim.t, "n_steps": sim.n_steps, "tank_work": sim.tank_work, "energy0": sim.energy0, "timers": dict(sim.timers), "last": dict(sim.last),
        "particles": {k: getattr(pa, k).copy() for k in ("x", "y", "u", "v", "p")},
        "linear_solver": {k: getattr(sim.solver, k) for k in sim.solver.checkpointed},
        "body": None if sim.body is None else {k: getattr(sim.body, k) for k in
                                               ("center", "angle", "velocity", "omega", "caught_contacts")},
        "recorder": {k: getattr(rec, k) for k in ("times", "pressure", "completeness", "elevation", "front", "body",
                                                  "step_time", "steps", "snapshots")},
    }
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            pickle.dump(state, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def restore(path, sim, rec):
    """Load ``path`` into ``sim`` and ``rec``; returns the wall time already spent, or None if absent."""
    path = Path(path)
    if not path.is_file():
        return None
    with open(path, "rb") as f:
        state = pickle.load(f)
    if state.get("format") != FORMAT or state["scene"] != scene_key(sim.scene):
        warnings.warn(f"checkpoint {path} belongs to another scene or format: removed, starting afresh")
        path.unlink()
        return None
    if state.get("code") != code_key():
        warnings.warn(f"checkpoint {path} was written by other solver code: removed, starting afresh")
        path.unlink()
        return None
    for k, v in state["particles"].items():
        getattr(sim.particles, k)[:] = v
    sim.t, sim.n_steps = state["t"], state["n_steps"]
    sim.tank_work, sim.energy0 = state["tank_work"], state["energy0"]
    sim.timers.update(state["timers"])
    sim.last = state["last"]
    for k, v in state["linear_solver"].items():
        setattr(sim.solver, k, v)
    if state["body"] is not None:
        for k, v in state["body"].items():
            setattr(sim.body, k, v)
    for k, v in state["recorder"].items():
        setattr(rec, k, v)
    return state["wall_time"]
