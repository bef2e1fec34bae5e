"""Run a scene to its end time and gather what it produced into one ``xarray.Dataset``."""
import contextlib
import os
import signal
import sys
import time as wallclock

import numpy as np
import xarray as xr

from . import checkpoint as checkpoints
from .jit import keep_freed_memory, one_blas_thread
from .output import base_attributes, sweep_coordinates, write_atomic
from .particles import KIND_NAMES
from .simulation import STEP_DIAGNOSTICS, Diverged, Simulation


def output_times(scene):
    """Probe sample times and snapshot times, merged and sorted: the step lands on each one.

    A snapshot time within :data:`SAME_TIME` of a sample time (2.8 and ``28 * 0.1 =
    2.8000000000000003``) is taken at that sample, not as a second target a round-off later.
    """
    end = scene["end_time"]
    interval = scene["output"]["sample_interval"]
    samples = np.arange(0.0, end + 0.5 * interval, interval)
    samples = samples[samples <= end * (1 + 1e-12)]
    if samples[-1] < end * (1 - 1e-12):
        samples = np.append(samples, end)
    snaps = np.asarray(scene["output"]["snapshot_times"], float)
    extra = snaps[~np.array([_at(samples, t) for t in snaps], bool)]
    return samples, np.unique(np.concatenate([samples, extra]))


SAME_TIME = 1e-9  # s: output times closer than this are one time
#: the body's output variables ``body_<key>``: units and long name
BODY_VARIABLES = {"x": ("m", "body centre x"), "y": ("m", "body centre y"), "angle": ("rad", "body angle"),
                  "u": ("m s-1", "body velocity x"), "v": ("m s-1", "body velocity y"),
                  "omega": ("rad s-1", "body angular velocity"),
                  "caught_contacts": ("1", "corrections of fluid particles caught between the body and a wall since the "
                                           "start (numerics.caught_particle = wall; 0 with free)")}
LOG_REFRESH_S = 30.0  # s of wall time between progress-bar redraws when stderr is not a terminal


def _at(times, t):
    """Whether ``t`` is one of ``times`` (to :data:`SAME_TIME`)."""
    return bool(np.any(np.abs(np.asarray(times) - t) <= SAME_TIME))


class Recorder:
    """Collects probe samples, diagnostics and snapshots while a simulation runs."""

    def __init__(self, sim):
        self.sim = sim
        self.times, self.pressure, self.completeness, self.elevation, self.front, self.body = [], [], [], [], [], []
        self.step_time, self.steps = [], {k: [] for k in STEP_DIAGNOSTICS}
        self.snapshots = []

    def sample(self):
        p, c, e, f = self.sim.sample_probes()
        self.times.append(self.sim.t)
        self.pressure.append(p)
        self.completeness.append(c)
        self.elevation.append(e)
        self.front.append(f)
        if self.sim.body is not None:
            self.body.append(self.sim.body.state())

    def record_step(self, diag):
        self.step_time.append(self.sim.t)
        for k in STEP_DIAGNOSTICS:
            self.steps[k].append(diag[k])

    def snapshot(self):
        pa = self.sim.particles
        self.snapshots.append((self.sim.t, pa.x.copy(), pa.y.copy(), pa.u.copy(), pa.v.copy(), pa.p.copy(),
                               self.sim.summation_density()))

    def dataset(self, status, reason, wall_time):
        sim, scene = self.sim, self.sim.scene
        probes = sim.probes
        ds = xr.Dataset(coords={
            # no CF standard_name "time": CF wants "s since <epoch>" for it, which xarray would decode to dates
            "time": ("time", np.array(self.times), {"units": "s", "long_name": "simulated time since the start"}),
            "pressure_probe": ("pressure_probe", np.array(probes.pressure_names, dtype=str),
                               {"long_name": "pressure probe"}),
            "gauge": ("gauge", np.array(probes.elevation_names, dtype=str), {"long_name": "wave gauge"}),
            "step_time": ("step", np.array(self.step_time), {"units": "s", "long_name": "simulated time after the step"}),
            **sweep_coordinates(scene),
        })
        n_t = len(self.times)
        ds["pressure"] = (("time", "pressure_probe"), np.array(self.pressure).reshape(n_t, -1),
                          {"units": "Pa", "long_name": "pressure at probe"})
        ds["probe_completeness"] = (("time", "pressure_probe"), np.array(self.completeness).reshape(n_t, -1),
                                    {"units": "1", "long_name": "fluid kernel completeness at probe"})
        ds["elevation"] = (("time", "gauge"), np.array(self.elevation).reshape(n_t, -1),
                           {"units": "m", "long_name": "free-surface elevation above the tank bottom"})
        ds["probe_x"] = ("pressure_probe", probes.px, {"units": "m", "long_name": "probe x"})
        ds["probe_y"] = ("pressure_probe", probes.py, {"units": "m", "long_name": "probe y"})
        ds["gauge_x"] = ("gauge", probes.gauge_x, {"units": "m", "long_name": "gauge x"})
        if probes.front_names:  # only dam breaks have one
            ds = ds.assign_coords(front_gauge=("front_gauge", np.array(probes.front_names, dtype=str),
                                               {"long_name": "surge-front gauge"}))
            ds["surge_front"] = (("time", "front_gauge"), np.array(self.front).reshape(n_t, -1),
                                 {"units": "m", "long_name": "surge front distance from the left wall"})
        ds["tank_displacement"] = ("time", np.array([sim.excitation.displacement(t) for t in self.times]),
                                   {"units": "m", "long_name": "tank sway displacement X(t)"})
        for k, (units, long_name) in STEP_DIAGNOSTICS.items():
            ds[k] = ("step", np.array(self.steps[k]), {"units": units, "long_name": long_name})
        if sim.body is not None:
            for k, (units, long_name) in BODY_VARIABLES.items():
                ds[f"body_{k}"] = ("time", np.array([b[k] for b in self.body]), {"units": units, "long_name": long_name})
        if self.snapshots:
            ds = ds.assign_coords(snapshot_time=("snapshot", np.array([s[0] for s in self.snapshots]),
                                                 {"units": "s", "long_name": "snapshot time"}))
            ds["particle_kind"] = ("particle", sim.particles.kind.astype(np.int8),
                                   {"long_name": "particle kind", "flag_values": np.array([0, 1, 2], np.int8),
                                    "flag_meanings": " ".join(KIND_NAMES[k] for k in range(3))})
            for n, (name, units, long_name) in enumerate([
                    ("x", "m", "particle x"), ("y", "m", "particle y"), ("u", "m s-1", "particle velocity x"),
                    ("v", "m s-1", "particle velocity y"), ("p", "Pa", "particle pressure"),
                    ("rho", "kg m-3", "particle summation density at the snapshot's positions")], start=1):
                ds[f"particle_{name}"] = (("snapshot", "particle"), np.array([s[n] for s in self.snapshots]),
                                          {"units": units, "long_name": long_name})
        ds.attrs.update(base_attributes(scene, f"ISPH sloshing run: {scene['name']}"))
        ds.attrs.update({
            "status": status, "status_reason": reason, "time_reached": sim.t, "n_steps": sim.n_steps,
            "wall_time_s": wall_time, "n_particles": sim.particles.n,
            "n_fluid": int(sim.fluid.sum()), "n_wall": int(sim.wall.sum()), "n_body": int(sim.body_mask.sum()),
            "h": sim.h, "reference_number_density": sim.sigma0,
            **{f"wall_time_{k}_s": v for k, v in sim.timers.items()},
        })
        return ds


def run(scene, output=None, progress=False, max_steps=None, checkpoint=None, checkpoint_every=300.0):
    """Run ``scene`` (a validated dict, see :func:`solver.config.load_scene`); return the dataset.

    A run that diverges stops with ``status = "diverged"`` and the reason; what it had is kept.
    ``output``: write the dataset there atomically. ``max_steps``: stop after that many steps in all
    (status ``"stopped"``). ``checkpoint``: a file to resume from if it exists, rewritten every
    ``checkpoint_every`` wall-clock seconds, when stopped or on SIGTERM/SIGINT, and deleted once the
    run has ended (completed or diverged); a resumed run matches an uninterrupted one exactly.
    BLAS runs on one thread meanwhile (:func:`~solver.jit.one_blas_thread`), and the C library keeps
    the memory a step frees for the next (:func:`~solver.jit.keep_freed_memory`).
    """
    keep_freed_memory()
    with one_blas_thread():
        return _run(scene, output, progress, max_steps, checkpoint, checkpoint_every)


def _run(scene, output, progress, max_steps, checkpoint, checkpoint_every):
    sim = Simulation(scene)
    rec = Recorder(sim)
    spent = checkpoints.restore(checkpoint, sim, rec) if checkpoint else None
    spent = spent or 0.0
    samples, targets = output_times(scene)
    snaps = scene["output"]["snapshot_times"]
    every = scene["output"]["diagnostics_every"]
    bar = _progress(scene, sim) if progress else None
    start, steps_before = wallclock.perf_counter(), sim.n_steps
    last_save = start
    status, reason = "completed", ""
    with _signals_as_interrupt() as stop_request:
        try:
            if sim.n_steps == 0:  # t = 0
                rec.sample()
                if _at(snaps, 0.0):
                    rec.snapshot()
            for target in targets[targets > sim.t + 1e-12]:
                out_of_steps = max_steps is not None and sim.n_steps >= max_steps  # also on resuming there
                while sim.t < target - 1e-12 and not out_of_steps:
                    diag = sim.step(target)
                    if sim.n_steps % every == 0:
                        rec.record_step(diag)
                    if bar is not None:
                        _advance(bar, sim, diag, start, steps_before)
                    out_of_steps = max_steps is not None and sim.n_steps >= max_steps
                if sim.t >= target - 1e-12:  # record the output time reached, also by the last step allowed
                    if _at(samples, target):
                        rec.sample()
                    if _at(snaps, target):
                        rec.snapshot()
                if out_of_steps:
                    raise StopIteration
                if checkpoint and wallclock.perf_counter() - last_save > checkpoint_every:
                    checkpoints.save(checkpoint, sim, rec, spent + wallclock.perf_counter() - start)
                    last_save = wallclock.perf_counter()
                stop_request.check()  # at an output time, so that a resumed run records what this one would
        except Diverged as err:
            status, reason = "diverged", str(err)
            if sim.last and (not rec.step_time or rec.step_time[-1] != sim.t):
                rec.record_step(sim.last)  # the step that tripped the detector
        except StopIteration:
            status, reason = "stopped", f"stopped after max_steps = {max_steps}"
        except KeyboardInterrupt as err:
            if checkpoint and isinstance(err, _StopAtOutputTime):  # a consistent state: between steps
                checkpoints.save(checkpoint, sim, rec, spent + wallclock.perf_counter() - start)
            raise
        finally:
            if bar is not None:
                bar.close()
    wall_time = spent + wallclock.perf_counter() - start
    if checkpoint:
        if status == "stopped":
            checkpoints.save(checkpoint, sim, rec, wall_time)
        elif os.path.exists(checkpoint):
            os.remove(checkpoint)
    ds = rec.dataset(status, reason, wall_time)
    if output is not None:
        write_atomic(ds, output)
    return ds


class _StopAtOutputTime(KeyboardInterrupt):
    """The interrupt raised between steps, at an output time: the run's state may be checkpointed."""


class _StopRequest:
    """Set by SIGTERM or SIGINT; the run loop checks it at each output time (a few steps apart).

    The handler only records the signal: an exception raised inside it would surface in whatever
    numba kernel is running, as a ``SystemError`` instead of an interrupt, and the run would end as
    failed without its checkpoint. A second signal interrupts at once, wherever the run is (in the
    middle of a step, say), so nothing is saved then: the last periodic checkpoint stays.
    """

    def __init__(self):
        self.signum = None

    def handler(self, signum, frame):
        if self.signum is not None:
            raise KeyboardInterrupt(f"signal {signum}, again")
        self.signum = signum

    def check(self):
        if self.signum is not None:
            raise _StopAtOutputTime(f"signal {self.signum}")


@contextlib.contextmanager
def _signals_as_interrupt():
    """Turn SIGTERM (what Snakemake and SLURM send) and SIGINT into a stop at the next output time."""
    request = _StopRequest()
    try:
        previous = {sig: signal.signal(sig, request.handler) for sig in (signal.SIGTERM, signal.SIGINT)}
    except ValueError:  # not the main thread
        yield request
        return
    try:
        yield request
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def _progress(scene, sim, stream=None):
    """The run's progress bar on ``stream`` (stderr): redrawn every 0.1 s on a terminal, every
    ``LOG_REFRESH_S`` when written to a file or a pipe, so that a long run's log stays short (at 0.1 s
    an 85 s scene B run at d0 = 0.005 would write about 10^5 redraws)."""
    from tqdm import tqdm

    stream = sys.stderr if stream is None else stream
    terminal = hasattr(stream, "isatty") and stream.isatty()
    return tqdm(total=scene["end_time"], initial=sim.t, unit="s", desc=scene["name"], file=stream,
                mininterval=0.1 if terminal else LOG_REFRESH_S,
                bar_format="{l_bar}{bar}| {n:.3f}/{total:.3f} s sim [{elapsed}<{remaining}{postfix}]")


def _advance(bar, sim, diag, start, steps_before):
    """Move the bar to ``sim.t``; the rate counts this process's steps only (a resumed run's bar starts
    at its checkpoint's time: ``_progress`` gives it to tqdm as the initial value, so its ETA holds too)."""
    bar.update(sim.t - bar.n)
    if sim.n_steps % 20 == 0:
        rate = (sim.n_steps - steps_before) / max(wallclock.perf_counter() - start, 1e-9)
        bar.set_postfix_str(f"{rate:.1f} steps/s, dt={diag['dt']:.2e}, it={diag['pcg_iterations']}",
                            refresh=False)  # drawn with the next update, at the bar's own pace
