"""The ``pipeweld`` command line.

Each subcommand has an ``_add_<name>`` function that declares its arguments and
a ``_run_<name>`` function that does the work. Errors that pipeweld raises on
purpose (:class:`~pipeweld.exceptions.PipeweldError`) become one line on
stderr and exit status 2; nothing is half-written because every writer is
atomic.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from pipeweld.config import Config, load_config, parse_override, resize_pipe
from pipeweld.exceptions import ConfigError, PipeweldError

EXIT_USAGE = 2


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


class Progress:
    """Prints each stage with its wall time, unless quiet."""

    def __init__(self, quiet: bool = False) -> None:
        self.quiet = quiet
        self.timings: dict[str, float] = {}

    def say(self, text: str) -> None:
        """Print a line (flushed) unless quiet."""
        if not self.quiet:
            print(text, flush=True)

    def stage(self, name: str, func: Callable, *args, **kwargs):
        """Run ``func(*args, **kwargs)`` as a named stage, record and print its time [s]."""
        if not self.quiet:
            print(f"[pipeweld] {name} ...", end="", flush=True)
        start = time.perf_counter()
        try:
            result = func(*args, **kwargs)
        except BaseException:
            if not self.quiet:
                print(" failed", flush=True)
            raise
        elapsed = time.perf_counter() - start
        self.timings[name] = elapsed
        if not self.quiet:
            print(f" {elapsed:.2f} s", flush=True)
        return result


# --------------------------------------------------------------------------- common arguments
def _add_config_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--config",
        type=Path,
        default=None,
        help="YAML configuration (default: robot_description/config/paper.yaml)",
    )
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a config value, e.g. --set robot.density=1180 (repeatable)",
    )


def config_from_args(args: argparse.Namespace, extra: dict | None = None) -> Config:
    """Load the configuration named by ``--config`` with ``--set`` and ``extra`` overrides."""
    overrides = dict(parse_override(text) for text in args.overrides)
    overrides.update(extra or {})
    return load_config(args.config, overrides)


# --------------------------------------------------------------------------- urdf
def _add_urdf(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "urdf",
        help="render the robot (and workcell) URDF from a configuration",
        description="Render the robot URDF from the xacro template and a YAML configuration. "
        "A new pipe size changes the pipe body, its placement and the plinth height "
        "(pipe.centre_height); link lengths stay as configured unless --scale-links is given.",
    )
    _add_config_args(p)
    p.add_argument(
        "--pipe-diameter", type=float, default=None, metavar="M", help="pipe.diameter [m]"
    )
    p.add_argument(
        "--placement",
        choices=("keep-surface", "keep-centre"),
        default="keep-surface",
        help="with --pipe-diameter: keep the pipe's bottom and near side in place (default; "
        "the centre and the plinth height move by the change of radius) or keep its centre",
    )
    p.add_argument(
        "--scale-links",
        type=float,
        default=None,
        metavar="K",
        help="multiply every link length L2..L6 by K (explicit scaling for a new pipe size)",
    )
    p.add_argument("-o", "--output", type=Path, required=True, help="robot URDF to write")
    p.add_argument("--workcell", type=Path, default=None, help="also write the workcell URDF here")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(func=_run_urdf)


def _urdf_config(args: argparse.Namespace) -> Config:
    cfg = config_from_args(args)
    if args.pipe_diameter is not None:
        cfg = resize_pipe(cfg, args.pipe_diameter, args.placement)
    if args.scale_links is not None:
        if not (args.scale_links > 0.0 and math.isfinite(args.scale_links)):
            raise ConfigError("--scale-links", args.scale_links, "a finite number > 0")
        scaled = [args.scale_links * v for v in cfg.robot.link_lengths]
        cfg = cfg.replace(**{"robot.link_lengths": scaled})
    return cfg


def _run_urdf(args: argparse.Namespace) -> int:
    from pipeweld.description import model_summary, render_robot_urdf, render_workcell_urdf
    from pipeweld.writers import atomic_write_text, check_output_file

    cfg = _urdf_config(args)
    check_output_file(args.output)
    if args.workcell is not None:
        check_output_file(args.workcell)
    robot = render_robot_urdf(cfg)
    workcell = render_workcell_urdf(cfg) if args.workcell is not None else None
    atomic_write_text(args.output, robot)
    if workcell is not None:
        atomic_write_text(args.workcell, workcell)
    if not args.quiet:
        print(model_summary(cfg, robot))
        print(f"wrote {args.output}" + (f" and {args.workcell}" if workcell else ""))
    return 0


# --------------------------------------------------------------------------- weld
def _add_weld(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "weld",
        help="run the weld job: plan the path, time it, joint trajectories, dynamics, outputs",
        description="Plan the weld path around the pipe, time it at the travel speed with "
        "smooth start/stop ramps, compute the joint trajectories and the dynamics, and write "
        "robot.urdf, workcell.urdf, trajectory.csv, summary.json, report.md and config.yaml "
        "into the output folder (atomically: a failed run leaves the folder as it was). "
        "Exit status 0 when the path is feasible, 1 when the outputs are written but the "
        "path is infeasible, 2 on bad input.",
    )
    _add_config_args(p)
    p.add_argument(
        "--speed-mm-min",
        type=float,
        default=None,
        metavar="V",
        help="travel speed of the electrode tip [mm/min], sets weld.travel_speed = V / 60000 m/s",
    )
    p.add_argument(
        "-o",
        "--output",
        type=Path,
        default=None,
        metavar="DIR",
        help="output folder (default: out/<config name>/)",
    )
    p.add_argument(
        "--format",
        dest="plot_format",
        choices=("png", "pdf", "svg"),
        default="png",
        help="format of the diagrams in DIR/plots/ (default: png)",
    )
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(func=_run_weld)


def _run_weld(args: argparse.Namespace) -> int:
    import math as _math

    from pipeweld.exceptions import OutputPathError
    from pipeweld.weld import run_weld, write_weld_outputs

    extra: dict = {}
    if args.speed_mm_min is not None:
        if not (args.speed_mm_min > 0.0 and _math.isfinite(args.speed_mm_min)):
            raise ConfigError("--speed-mm-min", args.speed_mm_min, "a finite number > 0")
        extra["weld.travel_speed"] = args.speed_mm_min / 60000.0
    cfg = config_from_args(args, extra)
    out = args.output if args.output is not None else Path("out") / cfg.name
    if out.exists() and not out.is_dir():
        raise OutputPathError(out, "exists and is not a folder")
    progress = Progress(args.quiet)
    result = run_weld(cfg, progress, plot_format=args.plot_format)
    progress.stage("write outputs", write_weld_outputs, result, out)
    s = result.summary
    progress.say(
        f"[pipeweld] {'feasible' if s['feasible'] else 'NOT FEASIBLE'}: "
        f"{s['samples']} samples over {s['duration']:.1f} s, "
        f"min clearance {s['min_clearance'] * 1000.0:.1f} mm, "
        f"max tip error {s['max_tip_error']:.2g} m"
    )
    progress.say(f"[pipeweld] outputs in {out}/ (read {out / 'report.md'} first)")
    if not s["feasible"]:
        report = out / "report.md"
        print(f"pipeweld weld: the weld path is infeasible; see {report}", file=sys.stderr)
        return 1
    return 0


# --------------------------------------------------------------------------- main
#: Subcommands, in the order ``--help`` lists them.
_SUBCOMMANDS: tuple[Callable[[argparse._SubParsersAction], None], ...] = (
    _add_urdf,
    _add_weld,
)


def build_parser() -> argparse.ArgumentParser:
    """Return the argument parser of the ``pipeweld`` command."""
    from pipeweld import __version__

    parser = _Parser(prog="pipeweld", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"pipeweld {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for add in _SUBCOMMANDS:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; return the exit status (0 ok, 2 bad input, 130 interrupted)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except PipeweldError as exc:
        print(f"pipeweld {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"pipeweld {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
