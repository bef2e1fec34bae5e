"""CF-style netCDF output of one run (CF conventions 1.10; OpenDrift-like writer).

Dimensions: ``time`` (probe samples, shared by every probe), ``step`` (per-step diagnostics),
``pressure_probe``, ``gauge``, ``front_gauge`` (only with surge-front gauges), and ``snapshot`` x
``particle`` for the optional particle snapshots.
Sweep parameters are scalar coordinates; the resolved scene is stored whole in the ``scene``
attribute (YAML), with provenance in ``source``, ``history`` and the library versions.
"""
import datetime
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

from .jit import jit_attributes


def git_commit():
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=here, capture_output=True,
                             text=True, timeout=5)
        commit = out.stdout.strip() or "unknown"
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=here,
                               capture_output=True, text=True, timeout=5).stdout.strip()
        return commit + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def library_versions():
    import netCDF4
    import numba
    import scipy

    return {"numpy_version": np.__version__, "scipy_version": scipy.__version__,
            "numba_version": numba.__version__, "xarray_version": xr.__version__,
            "netcdf4_version": netCDF4.__version__}


def sweep_coordinates(scene):
    """Scalar coordinates naming the run's place in the study (density ratio only with a body)."""
    num = scene["numerics"]
    coords = {
        "d0": ((), num["d0"], {"units": "m", "long_name": "initial particle spacing"}),
        "wall_pressure": ((), num["wall_pressure"], {"long_name": "wall pressure condition"}),
        "linear_solver": ((), num["linear_solver"], {"long_name": "pressure solver"}),
    }
    if scene["body"] is not None:
        coords["density_ratio"] = ((), scene["body"]["density_ratio"],
                                   {"units": "1", "long_name": "body to fluid density ratio"})
    return coords


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(ds, path):
    """Write ``ds`` to ``path`` through a temporary file in the same folder and an atomic rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        ds.to_netcdf(tmp, engine="netcdf4")
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp's 0600 would keep the result from the group and others
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def base_attributes(scene, title):
    from . import __version__

    now = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    return {
        "Conventions": "CF-1.10",
        "title": title,
        "source": f"solver {__version__} (git {git_commit()}), stabilised ISPH",
        "history": f"{now} created by python -m solver run",
        "references": scene["references"],
        "scene_name": scene["name"],
        "scene": yaml.safe_dump(scene, sort_keys=False),
        **library_versions(),
        **jit_attributes(),
    }
