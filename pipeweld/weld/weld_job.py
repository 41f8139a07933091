"""The weld job: plan, time law, joint trajectories, dynamics, summary and report.

:func:`run_weld` runs the stages in order and returns a
:class:`~pipeweld.weld.weld_result.WeldResult`;
:data:`pipeweld.weld.weld_outputs.WELD_OUTPUTS` turns it into the contents of the output
folder and :func:`pipeweld.weld.weld_outputs.write_weld_outputs` writes them atomically.
Only the latter touches files.
The trajectories are in :mod:`pipeweld.motion.trajectory` (chain rule on the planner's
path), summary.json and report.md in :mod:`pipeweld.reports.weld_report` (import their
names from there: this module re-exports none).

To add a stage (motors, structure, verification, plots): compute it in
:func:`run_weld` after the dynamics (as a stage of :class:`pipeweld.weld.stages.Stages`),
keep its result in a new ``WeldResult`` field, add its summary key in :func:`run_weld`
(or in :func:`pipeweld.reports.weld_report.weld_summary`), its report section in
:func:`pipeweld.weld.weld_outputs.report_sections_of` (from the typed field) and its files to
:data:`pipeweld.weld.weld_outputs.WELD_OUTPUTS`,
which both writes them and lists them in report.md's Outputs section.
"""

from __future__ import annotations

from collections.abc import Callable
from contextlib import ExitStack
from dataclasses import replace
from datetime import UTC, datetime

import numpy as np
from numpy.typing import NDArray

from pipeweld.animation.html_page import animation_html
from pipeweld.config.job_config import Config
from pipeweld.dynamics.rigid_body import rnea_effort
from pipeweld.exceptions import ConfigError
from pipeweld.export.controller_export import check_export, controller_export
from pipeweld.export.controller_samples import WeldMotion
from pipeweld.motion.loaded_motion import LoadedMotion
from pipeweld.motion.time_law import TimeLaw, time_law_from_config
from pipeweld.motion.timed_arcs import TimedArc, join_arcs
from pipeweld.motion.trajectory import SampledMotion, WeldTrajectory
from pipeweld.planning.planner import WeldPath, plan_weld_path
from pipeweld.planning.requirements.requirement_set import workcell_pairs
from pipeweld.plots.diagrams import diagram_tasks, structure_task
from pipeweld.plots.figure_pool import DEFAULT_WORKERS, FigurePool
from pipeweld.plots.verification_plot import verification_xy_data, verification_xy_figure
from pipeweld.procedure.arc_plans import ArcPlan
from pipeweld.procedure.procedure_summary import summarize_procedure
from pipeweld.procedure.wps_table import range_breaches
from pipeweld.reports.effort_report import effort_summary
from pipeweld.reports.feasibility import add_collision_verdict, add_procedure_verdict
from pipeweld.reports.pass_report import arc_summaries, procedure_reasons
from pipeweld.reports.verification_report import (
    verification_summary,
)
from pipeweld.reports.weld_report import (
    provenance,
    weld_report,
    weld_summary,
)
from pipeweld.robot.collision import workcell_collision_check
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
from pipeweld.sizing.structure import check_structure
from pipeweld.weld.stages import Stages, quiet_stages
from pipeweld.weld.weld_arcs import (
    procedure_arcs,
    single_arc,
    verify_arcs,
    worst_run,
)
from pipeweld.weld.weld_outputs import (
    report_sections_of,
    trajectory_csv_text,
    verification_csv_text,
)
from pipeweld.weld.weld_result import WeldResult

Array = NDArray[np.float64]

__all__ = ["run_weld"]


# --------------------------------------------------------------------------- the job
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
            mounted = run.stage("motors mounted", _size_with_masses, cfg, traj, motors,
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
    return replace(result, report=weld_report(summary, report_sections_of(result)))


def _csv_texts(cfg: Config, traj: WeldTrajectory, plans: tuple[ArcPlan, ...],
               arcs: tuple[TimedArc, ...], verification: VerificationRun | None,
               arc_runs: tuple[VerificationRun, ...]) -> dict[str, str]:
    """The CSV files' texts, made while the figure workers finish (0.5 s of float repr)."""
    texts = {"trajectory.csv": trajectory_csv_text(traj, plans, arcs)}
    if verification is not None:
        texts["verification.csv"] = verification_csv_text(cfg.weld.dt, verification, arc_runs,
                                                          arcs)
    return texts


def _size_with_masses(cfg: Config, joints: SampledMotion, motors: MotorSizing,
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
