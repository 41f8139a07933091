"""The weld job: plan, time law, joint trajectories, dynamics, summary and report.

:func:`run_weld` runs the stages in order and returns a :class:`WeldResult`;
:data:`WELD_OUTPUTS` (:func:`output_files`) turns it into the contents of the output
folder and :func:`write_weld_outputs` writes them atomically. Only the latter touches files.
The trajectories are in :mod:`pipeweld.motion.trajectory` (chain rule on the planner's
path), summary.json and report.md in :mod:`pipeweld.reports.weld_report` (import their
names from there: this module re-exports none).

To add a stage (motors, structure, verification, plots): compute it in
:func:`run_weld` after the dynamics (as a stage of :class:`pipeweld.weld.stages.Stages`),
keep its result in a new ``WeldResult`` field, add its summary key in :func:`run_weld`
(or in :func:`pipeweld.reports.weld_report.weld_summary`), its report section in
:func:`_report_sections` (from the typed field) and its files to :data:`WELD_OUTPUTS`,
which both writes them and lists them in report.md's Outputs section.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from contextlib import ExitStack
from dataclasses import dataclass, field, replace
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from pipeweld.animation.html_page import animation_html
from pipeweld.config.job_config import Config
from pipeweld.dynamics.rigid_body import rnea_effort
from pipeweld.exceptions import ConfigError
from pipeweld.export.controller_export import EXPORT_NOTES, check_export, controller_export
from pipeweld.export.controller_samples import WeldMotion
from pipeweld.motion.loaded_motion import LoadedMotion
from pipeweld.motion.time_law import SeamTimeLaw, TimeLaw, time_law_from_config
from pipeweld.motion.timed_arcs import TimedArc, arc_offsets, join_arcs, join_joints
from pipeweld.motion.trajectory import JointTrajectory, WeldTrajectory, trajectory_table
from pipeweld.outputs.text_formats import csv_text, json_text, yaml_text
from pipeweld.planning.planner import WeldPath, plan_weld_path
from pipeweld.planning.requirements.requirement_set import workcell_pairs
from pipeweld.plots.diagrams import diagram_tasks, structure_task
from pipeweld.plots.figure_pool import DEFAULT_WORKERS, FigurePool
from pipeweld.plots.verification_plot import verification_xy_data, verification_xy_figure
from pipeweld.procedure.arc_plans import ArcPlan
from pipeweld.procedure.procedure_summary import ProcedureSummary, summarize_procedure
from pipeweld.procedure.wps_table import range_breaches
from pipeweld.reports.collision_report import HEADING as COLLISION_HEADING
from pipeweld.reports.collision_report import collision_report
from pipeweld.reports.effort_report import effort_report, effort_summary
from pipeweld.reports.feasibility import add_collision_verdict, add_procedure_verdict
from pipeweld.reports.markdown import split_section
from pipeweld.reports.motor_report import motor_report_markdown, mounted_report_markdown
from pipeweld.reports.pass_report import arc_summaries, pass_sections, procedure_reasons
from pipeweld.reports.structure_report import structure_report_markdown
from pipeweld.reports.summary_types import WeldSummary
from pipeweld.reports.verification_report import (
    verification_report,
    verification_summary,
    verification_table,
)
from pipeweld.reports.weld_report import (
    figures_section,
    outputs_section,
    provenance,
    provenance_section,
    report_sections,
    weld_report,
    weld_summary,
)
from pipeweld.robot.collision import CollisionCheck, workcell_collision_check
from pipeweld.robot.description import render_workcell_urdf
from pipeweld.robot.model import RobotModel, load_model
from pipeweld.simulation.verification import VerificationRun
from pipeweld.sizing.motors import MotorSizing, size_motors
from pipeweld.sizing.mounted_motors import (
    MountedMotors,
    check_mounted,
    links_summary,
    mounted_names,
)
from pipeweld.sizing.structure import StructureCheck, check_structure
from pipeweld.weld.manifest import Manifest, OutputFile, OutputGroup
from pipeweld.weld.output_folder import write_output_folder
from pipeweld.weld.stages import Stages, quiet_stages
from pipeweld.weld.weld_arcs import (
    pass_columns,
    procedure_arcs,
    single_arc,
    verify_arcs,
    worst_run,
)

Array = NDArray[np.float64]

__all__ = [
    "WELD_OUTPUTS",
    "WeldResult",
    "output_files",
    "refusal_reason",
    "run_weld",
    "summary_lines",
    "write_weld_outputs",
]


# --------------------------------------------------------------------------- the job
@dataclass(frozen=True)
class WeldResult:
    """Everything the weld job computed.

    Attributes:
        cfg: the configuration.
        robot_urdf: robot URDF text.
        workcell_urdf: workcell URDF text.
        arcs: the weld's arcs (:mod:`pipeweld.motion.timed_arcs`): the single weld's one,
            or a procedure's, in welding order.
        trajectory: the weld trajectory with its dynamics (the arcs joined).
        summary: summary.json data.
        report: report.md text.
        collision: the 3-D collision check over every sample.
        motors: the stepper-motor sizing.
        structure: the structural check of the links.
        timings: seconds per stage.
        mounted: the motors sized again with their own masses mounted, when
            ``motors.include_masses`` is on and the configuration names no actuators.
        plots: diagram file contents keyed ``plots/<name>.<fmt>`` (pipeweld.plots.diagrams).
        verification: the forward-dynamics verification, or None when ``verify.enabled``
            is false.
        animation_html: the self-contained meshcat page (pipeweld.animation.html_page), or
            None when not asked for.
        exports: the ``ros/`` files for controllers and ROS 2 (pipeweld.export), keyed
            by their path in the output folder.
        passes: a procedure's arcs as planned (pass, half, sectors, seam), one per entry
            of ``arcs``; empty for the single weld.
        arc_runs: the verification of each arc (empty when ``verify.enabled`` is false).
        procedure: a procedure's WPS calculated (pipeweld.procedure.procedure_summary),
            None for the single weld.
        csv_texts: trajectory.csv's and verification.csv's texts when the job made them
            while the figure workers rendered (with a figure pool); else made on writing.
    """

    cfg: Config
    robot_urdf: str
    workcell_urdf: str
    arcs: tuple[TimedArc, ...]
    trajectory: WeldTrajectory
    summary: WeldSummary
    report: str
    collision: CollisionCheck
    motors: MotorSizing
    structure: StructureCheck
    timings: dict[str, float] = field(default_factory=dict)
    mounted: MountedMotors | None = None
    plots: dict[str, bytes] = field(default_factory=dict)  # plots/<name>.<fmt> contents
    verification: VerificationRun | None = None
    animation_html: str | None = None
    exports: dict[str, str | bytes] = field(default_factory=dict)  # ros/... (pipeweld.export)
    passes: tuple[ArcPlan, ...] = ()
    arc_runs: tuple[VerificationRun, ...] = ()
    procedure: ProcedureSummary | None = None
    csv_texts: dict[str, str] = field(default_factory=dict)

    @property
    def path(self) -> WeldPath:
        """The planner's path: the single weld's, a procedure's first arc's."""
        return self.arcs[0].path

    @property
    def time_law(self) -> SeamTimeLaw:
        """The time law: the single weld's, a procedure's first arc's."""
        return self.arcs[0].law


def _time_law_and_samples(cfg: Config) -> tuple[TimeLaw, Array]:
    """The time law of ``cfg`` and its sample times [s] (validates the weld settings)."""
    law = time_law_from_config(cfg)
    return law, law.sample_times(cfg.weld.dt)


def run_weld(
    cfg: Config,
    stages: Stages | None = None,
    plan: Callable[[Config], WeldPath] | None = None,
    plot_format: str | None = None,
    animation: bool = False,
    plot_workers: int = DEFAULT_WORKERS,
    load_robot: Callable[[Config], RobotModel] | None = None,
    export: bool = False,
) -> WeldResult:
    """Run the weld job on ``cfg``: every stage, no file written.

    The diagrams are rendered by a :class:`pipeweld.plots.figure_pool.FigurePool` of
    ``plot_workers`` processes, started first (they import matplotlib while this
    process plans the weld) and fed once the dynamics are done, so that they render
    while this process sizes the motors and links, runs the verification and builds the
    animation; the "diagrams" timing is the wait for them after that. The results do not depend on
    ``plot_workers``.

    Args:
        cfg: the configuration.
        stages: runs and times each stage (:class:`pipeweld.weld.stages.Stages`);
            ``None`` runs them quietly.
        plan: the planner, ``cfg -> WeldPath``; ``None`` is
            :func:`pipeweld.planning.planner.plan_weld_path`.
        plot_format: format of the diagrams in ``plots/`` (``png``, ``pdf``, ``svg``);
            ``None`` (the default) renders none; the CLI asks for png.
        animation: also build ``animation.html`` (the CLI does).
        plot_workers: processes rendering the diagrams; 0 renders them in this process.
        load_robot: builds the robot model of ``cfg``; ``None`` is
            :func:`pipeweld.robot.model.load_model` (a sweep passes its worker's cache).
        export: also resample the weld for controllers and ROS 2 (``ros/``,
            :mod:`pipeweld.export`; ``pipeweld weld --export``). Off by default: it cost
            the paper weld 7.8 s and 100 MB, and a controller runs the whole cycle
            (``pipeweld cycle`` exports it), not the weld alone.

    Returns:
        The result; ``summary["feasible"]`` tells whether the weld is feasible:
        collision-free with the margins and within the URDF limits
        (:mod:`pipeweld.reports.feasibility`); ``summary["reasons"]`` says why not.

    Raises:
        ConfigError: on a bad weld setting (e.g. ramps longer than the weld) or plot format.
        InfeasiblePath: when the planner finds no path at all.
    """
    run = quiet_stages(stages)
    # Cheap checks first, so that a bad setting fails before the planner runs.
    law, t = run.stage("time law", _time_law_and_samples, cfg)
    if export:
        if cfg.procedure is not None:
            raise ConfigError("procedure", cfg.procedure.name,
                              "no procedure with `pipeweld weld --export`: a controller runs the "
                              "passes with the moves between them, which the weld alone has not")
        check_export(cfg, law.duration)
    with ExitStack() as stack:
        pool = None
        if plot_format is not None:
            pool = stack.enter_context(FigurePool(plot_format, plot_workers))
        robot = run.stage("robot model", load_model if load_robot is None else load_robot, cfg)
        workcell = run.stage("workcell urdf", render_workcell_urdf, cfg)
        plans: tuple[ArcPlan, ...] = ()
        if cfg.procedure is None:
            single, bound = single_arc(run, cfg, plan_weld_path if plan is None else plan,
                                       law, t, robot)
            arcs: tuple[TimedArc, ...] = (single,)
        else:
            (plans, arcs), bound = procedure_arcs(run, cfg, robot, plan), None
        path = arcs[0].path
        joints = join_joints(arcs, cfg.weld.dt)
        traj = (arcs[0].trajectory if len(arcs) == 1
                else run.stage("join passes", join_arcs, arcs, cfg.weld.dt))
        if pool is not None:  # the workers render while this process goes on
            run.stage("diagram tasks", pool.submit_all, diagram_tasks(traj, cfg))
        collision = run.stage(
            "3-D collision check", workcell_collision_check, workcell_pairs(cfg), workcell,
            traj.q, traj.t, traj.phi,
        )

        motors = run.stage("motor sizing", size_motors, LoadedMotion.of_weld(traj), cfg)
        mounted = None
        if cfg.motors.include_masses and not cfg.robot.actuators:
            mounted = run.stage("motors mounted", _size_with_masses, cfg, joints, motors,
                                load_model if load_robot is None else load_robot)
        structure = run.stage("structural check", check_structure, LoadedMotion.of_weld(traj), cfg)
        if pool is not None:
            pool.submit_all(structure_task(structure))
        verification = None
        arc_runs: tuple[VerificationRun, ...] = ()
        if cfg.verify.enabled:
            arc_runs = run.long_stage("verification", verify_arcs, cfg, robot, arcs, plans)
            verification = worst_run(arc_runs)
            if pool is not None:
                data = verification_xy_data(verification, cfg.pipe.radius)
                pool.submit("verification_xy", (verification_xy_figure, (data,)))
        exports: dict[str, str | bytes] = {}
        if export:
            motion = WeldMotion(path.joint_path, law)
            exports = run.stage(
                "controller export", controller_export, motion, robot.model, cfg
            ).files
        page = None
        if animation:
            page = run.stage("animation", animation_html, cfg, traj.t, traj.q, robot.urdf)
        csv_texts: dict[str, str] = {}
        if pool is not None:  # the figures are to be written: make the CSVs while they render
            csv_texts = run.stage("csv texts", _csv_texts, cfg, traj, plans, arcs,
                                  verification, arc_runs)
        plots = {} if pool is None else run.long_stage("diagrams", pool.results)
    summary = run.stage("summary", weld_summary, cfg, arcs, traj, dict(run.timings))
    summary["torque_bound"] = (
        None if bound is None else effort_summary(cfg, path, bound, traj.dynamics.peak_effort[1:])
    )
    summary["motors"] = motors.to_dict()
    summary["motors_mounted"] = None if mounted is None else mounted.to_dict()
    summary["structure"] = structure.to_dict()
    summary["collision_3d"] = collision.to_dict()
    add_collision_verdict(summary, collision)  # coal's contacts and margins join the verdict
    if verification is not None:
        summary["verification"] = verification_summary(verification, cfg)
    wps = None
    if cfg.procedure is not None:
        wps = summarize_procedure(cfg)
        summary["arcs"] = arc_summaries(plans, arcs, arc_runs, cfg.robot.lengths, cfg.weld.dt)
        add_procedure_verdict(summary, procedure_reasons(
            range_breaches(wps.rows, cfg.procedure)))
    summary["provenance"] = provenance(cfg, datetime.now(UTC))
    result = WeldResult(
        cfg=cfg,
        robot_urdf=robot.urdf,
        workcell_urdf=workcell,
        arcs=arcs,
        trajectory=traj,
        summary=summary,
        report="",
        collision=collision,
        motors=motors,
        structure=structure,
        timings=dict(run.timings),
        mounted=mounted,
        plots={f"plots/{name}": data for name, data in plots.items()},
        verification=verification,
        animation_html=page,
        exports=exports,
        passes=plans,
        arc_runs=arc_runs,
        procedure=wps,
        csv_texts=csv_texts,
    )
    return replace(result, report=weld_report(summary, _report_sections(result)))


def _csv_texts(cfg: Config, traj: WeldTrajectory, plans: tuple[ArcPlan, ...],
               arcs: tuple[TimedArc, ...], verification: VerificationRun | None,
               arc_runs: tuple[VerificationRun, ...]) -> dict[str, str]:
    """The CSV files' texts, made while the figure workers finish (0.5 s of float repr)."""
    texts = {"trajectory.csv": trajectory_csv_text(traj, plans, arcs)}
    if verification is not None:
        texts["verification.csv"] = verification_csv_text(cfg.weld.dt, verification, arc_runs,
                                                          arcs)
    return texts


def summary_lines(result: WeldResult) -> list[str]:
    """What the job says it found: the verdict and its numbers, then the verification's."""
    s = result.summary
    lines = [
        f"[pipeweld] {'feasible' if s['feasible'] else 'NOT FEASIBLE'}: "
        f"{s['samples']} samples over {s['duration']:.1f} s, "
        f"min clearance {s['min_clearance'] * 1000.0:.1f} mm, "
        f"max tip error {s['max_tip_error']:.2g} m"
    ]
    v = s.get("verification")
    if v is not None:
        lines.append(
            f"[pipeweld] verification ({v['control_law'].replace('_', ' ')}, "
            f"{v['integrator'].upper()} dt {v['step']:.3g} s): "
            f"{'on the seam' if v['on_seam'] else 'OFF THE SEAM'}, peak standoff error "
            f"{v['peak_standoff_error'] * 1000.0:.2g} mm, peak tool-angle error "
            f"{math.degrees(v['peak_tool_angle_error']):.2g} deg"
        )
    return lines


def refusal_reason(result: WeldResult) -> str:
    """Why the weld is not feasible, in a few words: the first reason and how many more."""
    reasons = result.summary["reasons"]
    more = f" (and {len(reasons) - 1} more)" if len(reasons) > 1 else ""
    return reasons[0]["message"] + more if reasons else "see the report"


def _size_with_masses(cfg: Config, joints: JointTrajectory, motors: MotorSizing,
                      load_robot: Callable[[Config], RobotModel]) -> MountedMotors:
    """Mount the motors ``motors`` chose, recompute the same path's dynamics, size again.

    The links are checked again on those dynamics too (their loads carry the housings).

    """
    cfg_with = cfg.replace(**{"robot.actuators": list(mounted_names(motors))})
    robot = load_robot(cfg_with)
    loaded = LoadedMotion.of_states(joints, rnea_effort(robot.model, joints.q, joints.dq,
                                                        joints.ddq))
    links = links_summary(check_structure(loaded, cfg_with))
    return check_mounted(motors, loaded, cfg_with, size_motors(loaded, cfg_with), links)


def _report_sections(result: WeldResult) -> list[tuple[str, str]]:
    """The report.md sections, from the typed result.

    The weld's own, the 3-D check, motors, structure, verification, then the outputs (from
    :data:`WELD_OUTPUTS`), figures, provenance and, last, the timings.
    """
    summary = result.summary
    sections = report_sections(summary)
    extra = []
    if result.procedure is not None:
        extra += pass_sections(result.procedure, summary["arcs"])
    extra.append((COLLISION_HEADING, collision_report(result.collision)))
    if summary["torque_bound"] is not None:
        extra.append(("Least-effort path", effort_report(summary["torque_bound"])))
    extra += [
        split_section(motor_report_markdown(result.motors)),
        *([split_section(mounted_report_markdown(result.mounted))]
          if result.mounted is not None else []),
        split_section(structure_report_markdown(result.structure)),
    ]
    if result.verification is not None:
        body = verification_report(summary["verification"])
        if len(result.arc_runs) > 1:
            body = (f"Each of the {len(result.arc_runs)} arcs was simulated from rest on its own "
                    "circle; the run below is the arc of the largest standoff error, and "
                    "\"Arcs welded\" lists every arc's.\n\n" + body)
        extra.append(("Forward-dynamics verification", body))
    extra += [
        ("Outputs", outputs_section(WELD_OUTPUTS.listed(result))),
        ("Figures", figures_section(WELD_OUTPUTS.names(result))),
        ("Provenance", provenance_section(summary["provenance"])),
    ]
    at = [h for h, _ in sections].index("Timings")
    sections[at:at] = extra
    return sections


# --------------------------------------------------------------------------- outputs
def trajectory_csv_text(traj: WeldTrajectory, passes: tuple[ArcPlan, ...],
                        arcs: tuple[TimedArc, ...]) -> str:
    """trajectory.csv's text; with a procedure's ``passes``, its ``pass`` and ``sector``."""
    header, floats = trajectory_table(traj)
    columns: list[np.ndarray] = list(floats)
    if passes:  # a procedure: which pass and sector each sample welds
        header = (*header, "pass", "sector")
        columns += pass_columns(passes, arcs)
    return csv_text(header, columns, "trajectory.csv")


def verification_csv_text(period: float, verification: VerificationRun,
                          arc_runs: tuple[VerificationRun, ...],
                          arcs: tuple[TimedArc, ...]) -> str:
    """verification.csv's text, one row per ``period`` [s].

    A procedure's arcs are put on trajectory.csv's clock.
    """
    if len(arc_runs) <= 1:
        table = verification_table(verification.closed_loop, period=period)
        return csv_text(*table, name="verification.csv")
    offsets = arc_offsets(arcs, period)  # the arcs on trajectory.csv's clock
    tables = [verification_table(r.closed_loop, period=period) for r in arc_runs]
    header = tables[0][0]
    columns = [np.concatenate([c[k] + (o if k == 0 else 0.0)
                               for (_, c), o in zip(tables, offsets, strict=True)])
               for k in range(len(header))]
    return csv_text(header, columns, name="verification.csv")


def _trajectory_csv(result: WeldResult) -> str:
    made = result.csv_texts.get("trajectory.csv")
    return made if made is not None else trajectory_csv_text(
        result.trajectory, result.passes, result.arcs)


def _verification_csv(result: WeldResult) -> str:
    if result.verification is None:  # pragma: no cover - written only with a verification
        raise ValueError("no verification to write")
    made = result.csv_texts.get("verification.csv")
    return made if made is not None else verification_csv_text(
        result.cfg.weld.dt, result.verification, result.arc_runs, result.arcs)


def _animation_html(result: WeldResult) -> str:
    return "" if result.animation_html is None else result.animation_html


#: The weld job's output folder, in the order report.md lists it.
WELD_OUTPUTS: Manifest[WeldResult] = Manifest((
    OutputFile("report.md", "this report", lambda r: r.report),
    OutputFile("trajectory.csv", "one row per sample, SI, world frame", _trajectory_csv),
    OutputFile("summary.json", "the numbers of this report",
               lambda r: json_text(r.summary, "summary.json")),
    OutputFile("robot.urdf", "the robot", lambda r: r.robot_urdf),
    OutputFile("workcell.urdf", "robot, pipe, seam frame, floor", lambda r: r.workcell_urdf),
    OutputFile("config.yaml", "the configuration used",
               lambda r: yaml_text(r.cfg.to_dict(), "config.yaml")),
    OutputFile("verification.csv", "the simulated weld, one row per dt", _verification_csv,
               lambda r: r.verification is not None),
    OutputFile("animation.html", "the weld in meshcat; open it in a browser", _animation_html,
               lambda r: r.animation_html is not None),
    OutputGroup("plots/", lambda r: dict(sorted(r.plots.items())), lambda name: "diagram"),
    OutputGroup("ros/", lambda r: r.exports, lambda name: EXPORT_NOTES.get(name, "")),
))


def output_files(result: WeldResult) -> dict[str, str | bytes]:
    """Contents of the output folder, keyed by relative path (e.g. ``plots/q.png``)."""
    return WELD_OUTPUTS.files(result)


def write_weld_outputs(result: WeldResult, out_dir: str | Path, option: str | None = None) -> Path:
    """Write the output folder atomically: built in a temporary folder, then swapped in.

    Every file's content is made first, so a NaN or an infinity (refused by
    :func:`~pipeweld.outputs.text_formats.json_text` and
    :func:`~pipeweld.outputs.text_formats.csv_text`) or a bad location
    stops the job before anything is written. On any failure the parent folders this
    call created are removed again and a previous ``out_dir`` is left as it was.

    Args:
        result: the weld result.
        out_dir: the output folder; its missing parent folders are created.
        option: the option that named ``out_dir``, for the error (e.g. ``-o``).

    Returns:
        The output folder.

    Raises:
        OutputPathError: when ``out_dir`` cannot be written
            (:func:`pipeweld.outputs.location.check_output_dir`) or writing fails.
        NonFiniteValueError: when an output would hold NaN or an infinity.
    """
    return write_output_folder(output_files(result), out_dir, option)
