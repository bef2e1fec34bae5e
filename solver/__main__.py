"""Command line: ``python -m solver {run,validate,show} SCENE.yaml [--set KEY=VALUE ...]``, and
``python -m solver reference`` (every scene key with its default, as Markdown)."""
import argparse
import sys
import warnings
from pathlib import Path


def _parser():
    parser = argparse.ArgumentParser(prog="python -m solver", description="Stabilised ISPH sloshing solver (2D).")
    sub = parser.add_subparsers(dest="command", required=True)

    def scene_args(p):
        p.add_argument("scene", help="scene YAML file")
        p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                       help="override a scene value, e.g. --set numerics.d0=0.005 (repeatable)")

    p_run = sub.add_parser("run", help="run a scene and write its netCDF")
    scene_args(p_run)
    p_run.add_argument("--output", "-o", required=True, help="netCDF file to write (atomically)")
    p_run.add_argument("--threads", type=int, default=None, help="numba threads (default: all cores)")
    p_run.add_argument("--no-progress", action="store_true", help="no progress bar")
    p_run.add_argument("--max-steps", type=int, default=None, help="stop after this many steps (resumable)")
    p_run.add_argument("--checkpoint", default=None,
                       help="checkpoint file to resume from and write (default: OUTPUT.checkpoint; 'none' for none)")
    p_run.add_argument("--checkpoint-every", type=float, default=300.0, metavar="SECONDS",
                       help="wall-clock seconds between checkpoints (default 300)")

    p_val = sub.add_parser("validate", help="check a scene without running it")
    scene_args(p_val)
    p_val.add_argument("--print", action="store_true", help="print the resolved scene with all defaults")

    p_show = sub.add_parser("show", help="draw the initial particles, probes and body to a PNG")
    scene_args(p_show)
    p_show.add_argument("--output", "-o", required=True, help="PNG file to write")
    sub.add_parser("reference", help="print every scene key with its default, as Markdown")
    return parser


def _print_warning(message, category, filename, lineno, file=None, line=None):
    print(f"warning: {message}", file=sys.stderr)


def main(argv=None):
    args = _parser().parse_args(argv)
    warnings.showwarning = _print_warning  # one plain line a warning, not the source line that raised it
    from .config import SceneError, load_scene, reference_table

    if args.command == "reference":
        print(reference_table())
        return 0

    try:
        scene = load_scene(args.scene, args.overrides)
    except SceneError as err:
        print(f"error: {args.scene}: {err}", file=sys.stderr)
        return 2
    if args.command == "validate":
        if args.print:
            import yaml

            print(yaml.safe_dump(scene, sort_keys=False))
        print(f"{args.scene}: valid")
        return 0
    if args.command == "show":
        from .show import draw_scene

        draw_scene(scene, Path(args.output))
        print(f"wrote {args.output}")
        return 0
    if args.threads:
        import numba

        numba.set_num_threads(args.threads)
    from .runner import run

    checkpoint = args.checkpoint or f"{args.output}.checkpoint"
    checkpoint = None if checkpoint == "none" else checkpoint
    try:
        ds = run(scene, output=args.output, progress=not args.no_progress, max_steps=args.max_steps,
                 checkpoint=checkpoint, checkpoint_every=args.checkpoint_every)
    except KeyboardInterrupt:
        print(f"interrupted; rerun the same command to resume from {checkpoint}", file=sys.stderr)
        return 130
    print(f"{scene['name']}: {ds.attrs['status']} at t = {ds.attrs['time_reached']:.4f} s after "
          f"{ds.attrs['n_steps']} steps, {ds.attrs['wall_time_s']:.1f} s wall; wrote {args.output}")
    if ds.attrs["status"] == "diverged":
        print(f"  reason: {ds.attrs['status_reason']}", file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main())
