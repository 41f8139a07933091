"""pipeweld: design, analyse and simulate a pipe-welding robot with a fixed plinth.

Each subcommand has an ``_add_<name>`` function that declares its arguments and
a ``_run_<name>`` function that checks them and dispatches to its job module (the
work is there: ``pipeweld/weld/``, ``cycle/``, ``design/``, ``sweep/``), prints what
the job says and maps the outcome to the exit status. Errors that pipeweld raises on
purpose (:class:`~pipeweld.exceptions.PipeweldError`) become one line on
stderr and exit status 2; nothing is half-written because every writer is
atomic.
"""

from __future__ import annotations

import argparse
import atexit
import math
import os
import signal
import sys
import threading
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NoReturn

import numpy as np
from numpy.typing import NDArray

from pipeweld import __version__
from pipeweld.config.job_config import Config
from pipeweld.config.loading import load_config, parse_override
from pipeweld.exceptions import ConfigError, CycleCollision, InfeasiblePath, PipeweldError
from pipeweld.outputs.location import check_output_dir, check_output_file
from pipeweld.weld import weld_result
from pipeweld.weld.output_folder import write_output_folder
from pipeweld.weld.stages import Stages
from pipeweld.weld.weld_job import run_weld
from pipeweld.weld.weld_outputs import write_weld_outputs
from pipeweld.weld.weld_result import refusal_reason

# The other commands' job modules are imported in their ``_run_<name>``, not here: a
# command imports only what it uses (the cycle, plan, procedure, urdf, animate and
# diagnosis modules were ~0.17 s of every `pipeweld weld`, 42 modules it never runs).

Array = NDArray[np.float64]

EXIT_USAGE = 2
#: Exit status of a weld whose outputs are written but that is not feasible.
EXIT_NOT_FEASIBLE = 1


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


#: The commands that run a configuration's ``procedure:`` section (the others refuse it).
PROCEDURE_COMMANDS = ("cycle", "procedure", "weld")


# --------------------------------------------------------------------------- common arguments
def _add_config_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", type=Path, default=None,
                   help="YAML configuration (default: robot_description/config/paper.yaml)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config value, e.g. --set robot.density=1180 (repeatable)")


def config_from_args(args: argparse.Namespace, extra: dict | None = None) -> Config:
    """Load the configuration named by ``--config`` with ``--set`` and ``extra`` overrides.

    Raises:
        ConfigError: naming ``procedure`` when the configuration has a weld procedure and
            the command is not one of :data:`PROCEDURE_COMMANDS`: the others do not plan
            its passes yet, and welding the single-pass seam instead would mislead.
    """
    overrides = dict(parse_override(text) for text in args.overrides)
    overrides.update(extra or {})
    cfg = load_config(args.config, overrides)
    if cfg.procedure is not None and args.command not in PROCEDURE_COMMANDS:
        raise ConfigError("procedure", cfg.procedure.name,
                          f"no procedure: section for `pipeweld {args.command}`: it does not "
                          "plan the passes yet; `pipeweld weld` welds them and `pipeweld "
                          "procedure` calculates the WPS")
    return cfg


def _output_folder(args: argparse.Namespace, cfg: Config, suffix: str) -> tuple[Path, str]:
    """``-o``'s folder, or the default ``out/<config name><suffix>``, checked; and its option."""
    if args.output is not None:
        return check_output_dir(args.output, "-o", parents=True), "-o"
    option = f"-o (default out/<config name>{suffix})"
    return check_output_dir(Path("out") / f"{cfg.name}{suffix}", option, parents=True), option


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
    p.add_argument("--pipe-diameter", type=float, default=None, metavar="M",
                   help="pipe.diameter [m]")
    p.add_argument("--placement", choices=("keep-surface", "keep-centre"), default="keep-surface",
                   help="with --pipe-diameter: keep the pipe's bottom and near side in place "
                   "(default; the centre and the plinth height move by the change of radius) or "
                   "keep its centre")
    p.add_argument("--scale-links", type=float, default=None, metavar="K",
                   help="multiply every link length L2..L6 by K (explicit scaling for a new pipe "
                   "size)")
    p.add_argument("-o", "--output", required=True, help="robot URDF to write")
    p.add_argument("--workcell", default=None, help="also write the workcell URDF here")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(func=_run_urdf)


def _run_urdf(args: argparse.Namespace) -> int:
    from pipeweld.robot.model import model_summary
    from pipeweld.weld.urdf_job import urdf_config, write_urdfs

    cfg = urdf_config(config_from_args(args), args.pipe_diameter, args.placement,
                      args.scale_links)
    robot_out = check_output_file(args.output, "-o")
    cell_out = None if args.workcell is None else check_output_file(args.workcell, "--workcell")
    robot = write_urdfs(cfg, robot_out, cell_out)
    if not args.quiet:
        print(model_summary(cfg, robot))
        print(f"wrote {robot_out}" + (f" and {cell_out}" if cell_out is not None else ""))
    return 0


# --------------------------------------------------------------------------- refusals
def _refused(
    cfg: Config, exc: InfeasiblePath, out: Path, option: str, progress: Stages, command: str
) -> int:
    """Diagnose a refused weld, write diagnosis.md/.json and the picture to ``out``; exit 1.

    stderr gets three lines: the refusal, where and what binds, the nearest fix.
    """
    from pipeweld.reports.diagnosis_report import summary_lines
    from pipeweld.weld.diagnosis_job import write_diagnosis

    where, fix = summary_lines(write_diagnosis(cfg, exc, out, option, progress))
    print(f"pipeweld {command}: {exc}\n  {where}\n  {fix}; read {out / 'diagnosis.md'}",
          file=sys.stderr)
    return EXIT_NOT_FEASIBLE


# --------------------------------------------------------------------------- weld
def _add_weld(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "weld",
        help="run the weld job: plan the path, time it, joint trajectories, dynamics, outputs",
        description="Plan the weld path around the pipe, time it at the travel speed with "
        "smooth start/stop ramps, compute the joint trajectories and the dynamics, and write "
        "report.md, trajectory.csv, summary.json, robot.urdf, workcell.urdf, config.yaml, "
        "plots/, verification.csv and animation.html into the output folder (atomically: a "
        "failed run leaves the folder as it was). "
        "Exit status 0 when the weld is feasible (collision-free with the margins and "
        "within the URDF position, velocity and effort limits), 1 when the outputs are "
        "written but it is not (report.md and summary.json 'reasons' say why) or when the "
        "planner cannot follow the seam (then only diagnosis.md, diagnosis.json and "
        "plots/closest_poses.png are written: where, what binds, what to change), 2 on "
        "bad input.",
    )
    _add_config_args(p)
    p.add_argument("--speed-mm-min", type=float, default=None, metavar="V",
                   help="travel speed of the electrode tip [mm/min], sets weld.travel_speed = "
                   "V / 60000 m/s")
    p.add_argument("-o", "--output", default=None, metavar="DIR",
                   help="output folder (default: out/<config name>/; missing parent folders "
                   "are created)")
    p.add_argument("--format", dest="plot_format", choices=("png", "pdf", "svg"), default="png",
                   help="format of the diagrams in DIR/plots/ (default: png)")
    p.add_argument("--no-verify", action="store_true",
                   help="skip the forward-dynamics verification (ABA + RK4, closed loop; writes "
                   "verification.csv and plots/verification_xy.*); sets verify.enabled = false")
    p.add_argument("--export", action="store_true",
                   help="also write ros/: the weld alone at export.rate as a ROS 2 bag, a "
                   "JointTrajectory YAML and a controller CSV (pipeweld cycle exports the whole "
                   "cycle)")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(func=_run_weld)


def _run_weld(args: argparse.Namespace) -> int:
    extra: dict = {}
    if args.speed_mm_min is not None:
        if not (args.speed_mm_min > 0.0 and math.isfinite(args.speed_mm_min)):
            raise ConfigError("--speed-mm-min", args.speed_mm_min, "a finite number > 0")
        extra["weld.travel_speed"] = args.speed_mm_min / 60000.0
    if args.no_verify:
        extra["verify.enabled"] = False
    try:
        cfg = config_from_args(args, extra)
    except ConfigError as exc:  # name the option the user gave, not only the field it set
        if args.speed_mm_min is None or exc.field != "weld.travel_speed":
            raise
        raise ConfigError(f"--speed-mm-min {args.speed_mm_min!r} (weld.travel_speed)",
                          exc.value, exc.expected) from None
    out, option = _output_folder(args, cfg, "")
    progress = Stages(args.quiet)
    try:
        result = run_weld(cfg, progress, plot_format=args.plot_format, animation=True,
                          export=args.export)
    except InfeasiblePath as exc:
        return _refused(cfg, exc, out, option, progress, "weld")
    progress.stage("write outputs", write_weld_outputs, result, out, option)
    for line in weld_result.summary_lines(result):
        progress.say(line)
    progress.say(f"[pipeweld] outputs in {out}/ (read {out / 'report.md'} first)")
    if not result.summary["feasible"]:
        print(f"pipeweld weld: the weld is not feasible: {refusal_reason(result)}; outputs in "
              f"{out}/, read {out / 'report.md'}", file=sys.stderr)
        return EXIT_NOT_FEASIBLE
    return 0


# --------------------------------------------------------------------------- cycle
def _add_cycle(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "cycle",
        help="the whole weld cycle: park, approach, touch down, weld, lift off, unwind, park",
        description="Plan the weld, then build the whole cycle around it (approach and "
        "unwind timed by TOPP-RA under cycle.*_limits), check every phase against the "
        "obstacles with the planner's margins, simulate it, and write trajectory.csv (with "
        "a phase column), summary.json, report.md, plots/phase_timeline.png, "
        "animation.html and ros/ (ROS 2 bag, JointTrajectory YAML, controller CSV of the "
        "whole cycle). With a procedure: section, every arc of every pass is welded in "
        "turn, each reached at its lifted end: a transfer there (the tip on the lifted "
        "circle), procedure.interpass_wait between passes, a rewind along the arc's lifted "
        "path to its start, touch down, weld at its sector speeds, lift off; "
        "trajectory.csv gains integer pass and sector columns (0 off the arcs). Exit "
        "status 0 when feasible, 1 when a phase collides (naming the phase and the place) "
        "or the cycle is not feasible, 2 on bad input.",
    )
    _add_config_args(p)
    p.add_argument("-o", "--output", default=None, metavar="DIR",
                   help="output folder (default: out/<config name>-cycle/)")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(func=_run_cycle)


def _run_cycle(args: argparse.Namespace) -> int:
    from pipeweld.cycle import cycle_job
    from pipeweld.cycle.cycle_job import cycle_files, run_cycle

    cfg = config_from_args(args)
    out, option = _output_folder(args, cfg, "-cycle")
    progress = Stages(args.quiet)
    try:
        result = run_cycle(cfg, progress)
    except (InfeasiblePath, CycleCollision) as exc:
        print(f"pipeweld cycle: {exc}", file=sys.stderr)
        return EXIT_NOT_FEASIBLE
    files = progress.stage("cycle files", cycle_files, result)
    progress.stage("write outputs", write_output_folder, files, out, option)
    for line in cycle_job.summary_lines(result):
        progress.say(line)
    progress.say(f"[pipeweld] outputs in {out}/ (read {out / 'report.md'} first)")
    if not result.summary["feasible"]:
        print(f"pipeweld cycle: the cycle is not feasible; read {out / 'report.md'}",
              file=sys.stderr)
        return EXIT_NOT_FEASIBLE
    return 0


# --------------------------------------------------------------------------- animate
def _add_animate(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "animate",
        help="play the weld in the browser (meshcat on 127.0.0.1)",
        description="Start meshcat's server on 127.0.0.1, print its URL and play the weld: "
        "the robot from the URDF, the pipe, floor, plinth, seam circle, electrode tip and a "
        "weld bead growing behind the tip. A 10-minute weld plays in 20 s (--speed 30). "
        "Ctrl-C (exit 130) or SIGTERM (exit 143) stops it. Without --from, the weld is "
        "planned from the configuration.",
    )
    _add_config_args(p)
    p.add_argument("--from", dest="from_dir", type=Path, default=None, metavar="DIR",
                   help="play DIR/trajectory.csv with DIR/robot.urdf (and DIR/config.yaml if "
                   "present), the output of `pipeweld weld`")
    p.add_argument("--speed", type=float, default=30.0, metavar="X",
                   help="weld seconds per second (30)")
    p.add_argument("--loop", action="store_true", help="play again and again until Ctrl-C")
    p.add_argument("--frames", type=int, default=600, metavar="N", help="most frames (600)")
    p.add_argument("--wait", type=float, default=60.0, metavar="S",
                   help="wait up to S seconds for a browser to open the URL before playing (60)")
    p.add_argument("--open", action="store_true", help="open the URL in the default browser")
    p.set_defaults(func=_run_animate)


def _animate_inputs(args: argparse.Namespace) -> tuple[Config, Array, Array, str | None]:
    """The configuration, times [s], joint positions and robot URDF to animate."""
    from pipeweld.weld.plan_job import weld_motion
    from pipeweld.weld.weld_folder import read_weld_folder

    if args.from_dir is None:
        cfg = config_from_args(args)
        t, q = weld_motion(cfg)
        return cfg, t, q, None
    folder = read_weld_folder(args.from_dir, args.overrides, lambda: config_from_args(args),
                              args.config is not None)
    return folder.cfg, folder.t, folder.q, folder.urdf


def _run_animate(args: argparse.Namespace) -> int:
    from pipeweld.weld.animate_job import play_weld

    if not (args.speed > 0.0 and math.isfinite(args.speed)):
        raise ConfigError("--speed", args.speed, "a finite number > 0")
    if args.frames < 2:
        raise ConfigError("--frames", args.frames, "an integer >= 2")
    if not (args.wait >= 0.0 and math.isfinite(args.wait)):
        raise ConfigError("--wait", args.wait, "a finite number >= 0")
    progress = Stages()
    cfg, t, q, urdf = progress.stage("weld trajectory", _animate_inputs, args)
    play_weld(cfg, t, q, urdf, args.speed, args.frames, args.wait, args.open, args.loop,
              progress)
    return 0


# --------------------------------------------------------------------------- plan
def _add_plan(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "plan",
        help="plan the weld path (joint path around the pipe) and draw its poses",
        description="Plan a collision-free, smooth joint path that keeps the electrode on the "
        "seam and radial to the pipe, verify it on a grid ten times finer, and write "
        "path.csv (phi, q1..q6, clearance at the planner's sample spacing) and poses.png "
        "into the output folder (atomically). Exit status 1 when the path is infeasible (a "
        "joint's URDF position limit included): the folder then gets diagnosis.md, "
        "diagnosis.json and plots/closest_poses.png (where the seam cannot be followed, "
        "the binding constraint, the nearest working pipe.distance, pipe.centre_height "
        "and weld.start_angle) and stderr a three-line summary; 2 on bad input. The "
        "velocity and effort limits need the time law: `pipeweld weld` checks them.",
    )
    _add_config_args(p)
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder")
    p.add_argument("--poses", type=int, default=10, metavar="N", help="poses drawn (default 10)")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(func=_run_plan)


def _run_plan(args: argparse.Namespace) -> int:
    from pipeweld.weld.plan_job import PLAN_OUTPUTS, run_plan, summary_line

    if not 1 <= args.poses <= 24:
        raise ConfigError("--poses", args.poses, "an integer in [1, 24]")
    cfg = config_from_args(args)
    out = check_output_dir(args.output, "-o")
    progress = Stages(args.quiet)
    try:
        result = run_plan(cfg, args.poses, progress)
    except InfeasiblePath as exc:
        return _refused(cfg, exc, out, "-o", progress, "plan")
    write_output_folder(PLAN_OUTPUTS.files(result), out, "-o")  # all made first
    progress.say(summary_line(result.path))
    progress.say(f"[pipeweld] wrote {out}/path.csv and poses.png")
    return 0


# --------------------------------------------------------------------------- design
def _add_design(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "design",
        help="size the arm: pick actuators and link profiles until the sizing repeats",
        description="Run the fixed-point sizing loop: plan the least-torque weld with the "
        "parts mounted, pick each joint's actuator (motor + gearbox) and each link's profile "
        "from the catalogues for those loads, mount them, and repeat until the choice "
        "repeats (at most design.max_rounds, 10). Writes design.yaml (a config that "
        "`pipeweld weld --config design.yaml` runs as is), robot.urdf, bom.csv, bom.md, "
        "design_report.md and design.json into the output folder (atomically). Exit "
        "status 0 when the design meets every check with the parts' own masses, 1 when "
        "no combination in the catalogues does (design_report.md and design.json say "
        "which constraint binds and by how much), 2 on bad input.",
    )
    _add_config_args(p)
    p.add_argument("-o", "--output", default=None, metavar="DIR",
                   help="output folder (default: out/<config name>-design/)")
    p.add_argument("--scale-lengths", action="store_true",
                   help="also scale L2..L6 (their ratios kept) to the lightest arm that works; "
                   "sets design.scale_lengths = true")
    p.add_argument("--optimize", action="store_true",
                   help="search the plinth distance (design.distance_range) and L2..L6 "
                   "(design.link_length_ranges) with Optuna for the lightest working arm, "
                   "design.trials candidates evaluated on Dask; also writes history.csv, "
                   "history.parquet and plots/convergence.png")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="with --optimize: run on an existing Dask cluster, e.g. "
                   "tcp://127.0.0.1:8786")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="with --optimize: worker processes of the embedded cluster "
                   "(default: one per core)")
    p.add_argument("--resume", action="store_true",
                   help="with --optimize: replay DIR/history.csv of an earlier run first; "
                   "after an interrupted run, the history it kept beside DIR "
                   "(DIR.history.partial.csv, rewritten after each batch)")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(func=_run_design)


def _run_design(args: argparse.Namespace) -> int:
    # Here, not at the top: the design job's modules, ~0.03 s more on `pipeweld --help`.
    from pipeweld.design.design_job import run_design
    from pipeweld.design.design_report import binding_message
    from pipeweld.design.optimize_job import HISTORY, checkpoint_path, run_optimize

    flags = {"design.scale_lengths": args.scale_lengths, "design.optimize": args.optimize}
    cfg = config_from_args(args, {k: True for k, on in flags.items() if on})
    out, option = _output_folder(args, cfg, "-design")
    if args.workers is not None and args.workers < 1:
        raise ConfigError("--workers", args.workers, "an integer >= 1")
    if (args.resume or args.scheduler or args.workers) and not cfg.design.optimize:
        raise ConfigError("--optimize", False, "--optimize with --resume, --scheduler, --workers")
    progress = Stages(args.quiet)
    checkpoint = checkpoint_path(out)
    if cfg.design.optimize:
        resume = None
        if args.resume:  # a finished run's history, else an interrupted run's checkpoint
            resume = out / HISTORY if (out / HISTORY).is_file() or not checkpoint.is_file() \
                else checkpoint
        result = progress.stage("design", run_optimize, cfg, progress, args.scheduler,
                                args.workers, resume, checkpoint)
    else:
        result = progress.stage("design", run_design, cfg, progress)
    progress.stage("write outputs", write_output_folder, result.files, out, option)
    if cfg.design.optimize:  # the folder has the whole history now
        checkpoint.unlink(missing_ok=True)
    s = result.summary
    if not result.feasible:
        print(f"pipeweld design: no working design: {binding_message(s)}; "
              f"read {out / 'design_report.md'}", file=sys.stderr)
        return EXIT_NOT_FEASIBLE
    d = s["design"]
    progress.say(f"[pipeweld] design works: {len(s['rounds'])} rounds, moving mass "
                 f"{d['moving_mass']:.2f} kg, parts {d['parts_mass']:.2f} kg; "
                 f"outputs in {out}/ (read {out / 'design_report.md'} first)")
    return 0


# --------------------------------------------------------------------------- sweep
def _add_sweep(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "sweep",
        help="run the weld job over a grid or a Latin hypercube of configurations, on Dask",
        description="Run the plan, the dynamics, the motor sizing and the structural check "
        "at every point of SPEC (axes over config keys, their cartesian product or a seeded "
        "Latin hypercube) on Dask: an embedded LocalCluster with one worker per core, or "
        "--scheduler's cluster. Rows stream to DIR/parts/ as points finish; then DIR holds "
        "sweep.parquet, sweep.csv, atlas.md and plots/. A point that fails is a row with its "
        "error. Exit status 0, 1 when some point raised (its row says why), 2 on bad input.",
    )
    p.add_argument("spec", type=Path, metavar="SPEC.yaml", help="the sweep's axes and settings")
    p.add_argument("-o", "--output", default=None, metavar="DIR",
                   help="output folder (default: out/sweep-<SPEC name>/)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="run on an existing Dask cluster, e.g. tcp://127.0.0.1:8786")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="worker processes of the embedded cluster (default: one per core)")
    p.add_argument("--resume", action="store_true",
                   help="keep the points already in DIR (same index and configuration)")
    p.add_argument("--urdf", action="store_true",
                   help="also write the robot URDF of each feasible point into DIR/urdf/")
    p.add_argument("--design", action="store_true",
                   help="run the design loop at each point (not available yet: run "
                   "`pipeweld design` on a point's configuration)")
    p.add_argument("--quiet", action="store_true", help="no progress bar; only errors")
    p.set_defaults(func=_run_sweep)


def _run_sweep(args: argparse.Namespace) -> int:
    # Here, not at the top: the sweep job's modules, ~0.03 s more on `pipeweld --help`.
    from pipeweld.sweep.sweep_job import run_sweep

    if args.design:
        raise ConfigError("--design", True, "no flag yet: the design loop runs on one "
                          "configuration at a time (pipeweld design), not per sweep point")
    out = args.output if args.output is not None else Path("out") / f"sweep-{args.spec.stem}"
    outcome = run_sweep(args.spec, out, args.scheduler, args.workers, args.resume, args.urdf,
                        args.quiet)
    feasible = sum(bool(r["feasible"]) for r in outcome.rows)
    Stages(args.quiet).say(
        f"[pipeweld] sweep: {len(outcome.rows)} points ({outcome.ran} run, "
        f"{outcome.resumed} resumed), {feasible} feasible, {outcome.errors} failed, "
        f"{outcome.info['seconds']:.1f} s; outputs in {outcome.out_dir}/ "
        f"(read {outcome.out_dir / 'atlas.md'} first)")
    if outcome.errors:  # said even with --quiet: exit 1 is not a silent success
        print(f"pipeweld sweep: {outcome.errors} of {len(outcome.rows)} points raised (the "
              f"error column of their rows says why); read {outcome.out_dir / 'atlas.md'}",
              file=sys.stderr)
        return EXIT_NOT_FEASIBLE
    return 0


# --------------------------------------------------------------------------- procedure
def _add_procedure(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "procedure",
        help="calculate the weld procedure (WPS): heat input, passes, arc time, wire",
        description="Check the configuration's procedure: section against its groove and "
        "pipe, time every pass at its sector speeds, and write report.md (the WPS with its "
        "calculations), procedure.csv (one row per pass and sector: setpoints, heat input "
        "per EN 1011-1, arc energy per ASME IX, arc time, wire) and plots/ into the output "
        "folder (atomically). The arm does not move: multi-pass planning is a later step. "
        "Exit status 1 when a sector leaves the qualified heat input or travel speed (the "
        "outputs are written and name it), 2 on bad input.",
    )
    _add_config_args(p)
    p.add_argument("-o", "--output", default=None, metavar="DIR",
                   help="output folder (default out/<config name>_procedure)")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(func=_run_procedure)


def _run_procedure(args: argparse.Namespace) -> int:
    from pipeweld.weld.procedure_job import PROCEDURE_OUTPUTS, run_procedure
    from pipeweld.weld.procedure_job import summary_line as procedure_summary_line

    cfg = config_from_args(args)
    if cfg.procedure is None:
        raise ConfigError("procedure", None, "a procedure: section in the configuration (see "
                          "robot_description/config/pipe_5g_multipass.yaml)")
    out, option = _output_folder(args, cfg, "_procedure")
    result = run_procedure(cfg)
    write_output_folder(PROCEDURE_OUTPUTS.files(result), out, option)  # all made first
    progress = Stages(args.quiet)
    progress.say(procedure_summary_line(result.summary))
    progress.say(f"[pipeweld] wrote {out}/report.md, procedure.csv and plots/")
    if not result.summary.feasible:  # said even with --quiet: exit 1 is not a silent success
        print(f"pipeweld procedure: {len(result.summary.reasons)} sector limits outside the "
              f"qualified ranges, first: {result.summary.reasons[0]}; read {out / 'report.md'}",
              file=sys.stderr)
        return EXIT_NOT_FEASIBLE
    return 0


# --------------------------------------------------------------------------- main
#: Subcommands, in the order ``--help`` lists them.
_SUBCOMMANDS: tuple[Callable[[argparse._SubParsersAction], None], ...] = (
    _add_urdf, _add_plan, _add_weld, _add_cycle, _add_animate, _add_design, _add_sweep,
    _add_procedure)


def build_parser() -> argparse.ArgumentParser:
    """Return the argument parser of the ``pipeweld`` command."""
    parser = _Parser(prog="pipeweld", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"pipeweld {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for add in _SUBCOMMANDS:
        add(sub)
    return parser


class _Terminated(KeyboardInterrupt):
    """SIGTERM, raised like Ctrl-C so that the writers clean up (exit status 143)."""


def _raise_terminated(signum: int, frame: object) -> None:
    raise _Terminated


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; return the exit status.

    0 ok, 1 infeasible (outputs or a diagnosis written), 2 bad input, 130 Ctrl-C, 143 SIGTERM.

    SIGTERM (``kill``, ``timeout``) is raised as an exception while a command runs, as
    Ctrl-C is, so that a half-built output folder is removed; only ``kill -9`` leaves one
    (see :mod:`pipeweld.outputs.atomic`).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    in_main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _raise_terminated) if in_main_thread else None
    try:
        return int(args.func(args) or 0)
    except PipeweldError as exc:
        print(f"pipeweld {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except _Terminated:
        print(f"pipeweld {args.command}: terminated", file=sys.stderr)
        return 128 + signal.SIGTERM
    except KeyboardInterrupt:
        print(f"pipeweld {args.command}: interrupted", file=sys.stderr)
        return 130
    finally:
        if in_main_thread:
            signal.signal(signal.SIGTERM, signal.SIG_DFL if previous is None else previous)


def run() -> NoReturn:
    """The ``pipeweld`` script and ``python -m pipeweld``: :func:`main`, then exit at once.

    What the interpreter does first at exit is done here too: the other non-daemon
    threads are joined with threading's own exit hooks (an idle thread pool's workers
    told to stop), the exit handlers run (:mod:`atexit`: multiprocessing's, logging's)
    and the output is flushed; then the process ends without tearing its interpreter
    down: freeing every module and object of numba, pinocchio, coal and the job's
    arrays one by one took 0.35-0.7 s after the outputs were written (`pipeweld weld`,
    paper config).
    Everything the command writes is written, atomically, before :func:`main` returns.
    A usage error, ``--help`` or ``--version`` (argparse's ``SystemExit``) exits as usual.
    """
    status = main()
    getattr(threading, "_shutdown")()  # noqa: B009 - private, and not in typeshed
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed pipe: what was printed is lost either way
            pass
    os._exit(status)


if __name__ == "__main__":  # pragma: no cover
    run()
