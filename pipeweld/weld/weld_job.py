"""The weld job: plan, time law, joint trajectories, dynamics, summary and report.

:func:`run_weld` runs the stages in order and returns a :class:`WeldResult`;
:func:`output_files` turns it into the contents of the output folder and
:func:`write_weld_outputs` writes them atomically. Only the latter touches files.
The trajectories are in :mod:`pipeweld.motion.trajectory` (chain rule on the planner's
path), summary.json and report.md in :mod:`pipeweld.reports.weld_report` (import their
names from there: this module re-exports none).

To add a stage (motors, structure, verification, plots): compute it in
:func:`run_weld` after the dynamics, keep its result in a new ``WeldResult``
field, add its summary key and report section in :func:`run_weld` (or in
:func:`pipeweld.reports.weld_report.weld_summary` / ``report_sections``) and its files
in :func:`output_files`.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from contextlib import ExitStack
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from pipeweld.animation.html_page import animation_html
from pipeweld.config.job_config import Config
from pipeweld.dynamics.rigid_body import rnea_effort
from pipeweld.export.controller_export import check_export, controller_export
from pipeweld.export.controller_samples import WeldMotion
from pipeweld.motion.loaded_motion import LoadedMotion
from pipeweld.motion.time_law import TimeLaw, time_law_from_config
from pipeweld.motion.trajectory import (
    WeldTrajectory,
    joint_trajectory,
    trajectory_table,
    weld_trajectory,
)
from pipeweld.outputs.atomic import atomic_output_dir, atomic_write_bytes
from pipeweld.outputs.location import check_output_dir, make_parents, remove_empty
from pipeweld.outputs.text_formats import csv_text, json_text, yaml_text
from pipeweld.planning.diagnosis import Diagnosis
from pipeweld.planning.planner import plan_weld_path
from pipeweld.planning.requirements.requirement_set import workcell_pairs
from pipeweld.planning.torque_bound import torque_bound
from pipeweld.plots.closest_poses import closest_poses_figure
from pipeweld.plots.diagrams import diagram_tasks, structure_task
from pipeweld.plots.figure_pool import DEFAULT_WORKERS, FigurePool
from pipeweld.plots.rendering import figure_bytes
from pipeweld.plots.verification_plot import verification_xy_data, verification_xy_figure
from pipeweld.reports.collision_report import HEADING as COLLISION_HEADING
from pipeweld.reports.collision_report import collision_report
from pipeweld.reports.diagnosis_report import PICTURE, diagnosis_markdown, diagnosis_summary
from pipeweld.reports.effort_report import effort_report, effort_summary
from pipeweld.reports.feasibility import add_collision_verdict
from pipeweld.reports.markdown import split_section
from pipeweld.reports.motor_report import motor_report_markdown, mounted_report_markdown
from pipeweld.reports.structure_report import structure_report_markdown
from pipeweld.reports.verification_report import (
    verification_report,
    verification_summary,
    verification_table,
)
from pipeweld.reports.weld_report import (
    BASE_OUTPUTS,
    figures_section,
    outputs_section,
    provenance,
    provenance_section,
    report_sections,
    weld_report,
    weld_summary,
)
from pipeweld.robot.collision import workcell_collision_check
from pipeweld.robot.description import render_workcell_urdf
from pipeweld.robot.model import RobotModel, load_model
from pipeweld.simulation.verification import run_verification
from pipeweld.sizing.motors import size_motors
from pipeweld.sizing.mounted_motors import check_mounted, links_summary, mounted_names
from pipeweld.sizing.structure import check_structure

Array = NDArray[np.float64]

__all__ = [
    "StageRunner",
    "WeldResult",
    "diagnosis_files",
    "output_files",
    "run_weld",
    "write_output_folder",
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
        path: the planner's WeldPath.
        time_law: the seam time law.
        trajectory: the weld trajectory with its dynamics.
        summary: summary.json data.
        report: report.md text.
        timings: seconds per stage.
        collision: the 3-D collision check over every sample (pipeweld.robot.collision).
        motors: stepper-motor sizing (pipeweld.sizing.motors).
        structure: structural check of the links (pipeweld.sizing.structure).
        plots: diagram file contents keyed ``plots/<name>.<fmt>`` (pipeweld.plots.diagrams).
        verification: the forward-dynamics verification (pipeweld.simulation.verification), or
            None when ``verify.enabled`` is false.
        animation_html: the self-contained meshcat page (pipeweld.animation.html_page), or
            None when not asked for.
        exports: the ``ros/`` files for controllers and ROS 2 (pipeweld.export), keyed
            by their path in the output folder.
    """

    cfg: Config
    robot_urdf: str
    workcell_urdf: str
    path: Any
    time_law: TimeLaw
    trajectory: WeldTrajectory
    summary: dict[str, Any]
    report: str
    timings: dict[str, float] = field(default_factory=dict)
    collision: Any = None  # pipeweld.robot.collision.CollisionCheck
    motors: Any = None  # pipeweld.sizing.motors.MotorSizing
    structure: Any = None  # pipeweld.sizing.structure.StructureCheck
    plots: dict[str, bytes] = field(default_factory=dict)  # plots/<name>.<fmt> contents
    verification: Any = None  # pipeweld.simulation.verification.VerificationRun
    animation_html: str | None = None
    exports: dict[str, str | bytes] = field(default_factory=dict)  # ros/... (pipeweld.export)


class StageRunner(Protocol):
    """Runs a named stage and records its time (pipeweld.cli.Progress is one).

    A runner may also have ``long_stage`` (same signature) that shows progress
    while a long stage runs; :func:`run_weld` uses it for the planner, the
    diagrams and the verification.
    """

    timings: dict[str, float]

    def stage(self, name: str, func: Callable, *args: Any, **kwargs: Any) -> Any:
        """Run ``func(*args, **kwargs)`` as the stage ``name``."""


class _SilentStages:
    """A quiet StageRunner: records each stage's wall time [s]."""

    def __init__(self) -> None:
        self.timings: dict[str, float] = {}

    def stage(self, name: str, func: Callable, *args: Any, **kwargs: Any) -> Any:
        start = time.perf_counter()
        result = func(*args, **kwargs)
        self.timings[name] = time.perf_counter() - start
        return result


def _time_law_and_samples(cfg: Config) -> tuple[TimeLaw, Array]:
    """The time law of ``cfg`` and its sample times [s] (validates the weld settings)."""
    law = time_law_from_config(cfg)
    return law, law.sample_times(cfg.weld.dt)


def run_weld(
    cfg: Config,
    stages: StageRunner | None = None,
    plan: Callable[[Config], Any] | None = None,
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
        stages: runs and times each stage (e.g. ``pipeweld.cli.Progress``);
            ``None`` runs them silently.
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
    run = stages if stages is not None else _SilentStages()
    long = getattr(run, "long_stage", run.stage)  # shows progress while it runs, if it can
    # Cheap checks first, so that a bad setting fails before the planner runs.
    law, t = run.stage("time law", _time_law_and_samples, cfg)
    if export:
        check_export(cfg, law.duration)
    with ExitStack() as stack:
        pool = None
        if plot_format is not None:
            pool = stack.enter_context(FigurePool(plot_format, plot_workers))
        plan = plan_weld_path if plan is None else plan
        robot = run.stage("robot model", load_model if load_robot is None else load_robot, cfg)
        workcell = run.stage("workcell urdf", render_workcell_urdf, cfg)
        path = long("plan weld path", plan, cfg)
        bound = None
        if path.ladder is not None:  # a path from pipeweld's search (not a stand-in)
            bound = run.stage("torque bound", torque_bound, path.ladder)
        joints = run.stage("joint trajectory", joint_trajectory, path.joint_path, law, t)
        traj = run.stage("dynamics", weld_trajectory, joints, robot.model, cfg)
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
        if cfg.verify.enabled:
            verification = long(
                "verification", run_verification, cfg, robot.model, path.joint_path, law
            )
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
        plots = {} if pool is None else long("diagrams", pool.results)
    summary = run.stage("summary", weld_summary, cfg, path, law, traj, dict(run.timings))
    summary["torque_bound"] = (
        None if bound is None else effort_summary(cfg, path, bound, traj.dynamics.peak_effort[1:])
    )
    summary["motors"] = motors.to_dict()
    summary["motors_mounted"] = None if mounted is None else mounted.to_dict()
    summary["structure"] = structure.to_dict()
    summary["collision_3d"] = collision.to_dict()
    add_collision_verdict(summary)  # coal's contacts and margins join the verdict
    if verification is not None:
        summary["verification"] = verification_summary(verification, cfg)
    summary["provenance"] = provenance(cfg, datetime.now(UTC))
    files = [*BASE_OUTPUTS, *(["verification.csv"] if verification is not None else [])]
    files += ["animation.html"] if page is not None else []
    files += sorted(f"plots/{name}" for name in plots)
    files += list(exports)
    report = weld_report(summary, _report_sections(summary, motors, structure, files, mounted))
    return WeldResult(
        cfg=cfg,
        robot_urdf=robot.urdf,
        workcell_urdf=workcell,
        path=path,
        time_law=law,
        trajectory=traj,
        summary=summary,
        report=report,
        timings=dict(run.timings),
        collision=collision,
        motors=motors,
        structure=structure,
        plots={f"plots/{name}": data for name, data in plots.items()},
        verification=verification,
        animation_html=page,
        exports=exports,
    )


def _size_with_masses(cfg: Config, joints: Any, motors: Any,
                      load_robot: Callable[[Config], RobotModel]) -> Any:
    """Mount the motors ``motors`` chose, recompute the same path's dynamics, size again.

    The links are checked again on those dynamics too (their loads carry the housings).

    Returns:
        A :class:`pipeweld.sizing.mounted_motors.MountedMotors`.
    """
    cfg_with = cfg.replace(**{"robot.actuators": list(mounted_names(motors))})
    robot = load_robot(cfg_with)
    loaded = LoadedMotion.of_states(joints, rnea_effort(robot.model, joints.q, joints.dq,
                                                        joints.ddq))
    links = links_summary(check_structure(loaded, cfg_with))
    return check_mounted(motors, loaded, cfg_with, size_motors(loaded, cfg_with), links)


def _report_sections(
    summary: dict[str, Any], motors: Any, structure: Any, files: list[str],
    mounted: Any = None,
) -> list[tuple[str, str]]:
    """The report.md sections: the weld's, motors, structure, verification, then the rest."""
    sections = report_sections(summary)
    extra = [(COLLISION_HEADING, collision_report(summary["collision_3d"]))]
    if summary["torque_bound"] is not None:
        extra.append(("Least-effort path", effort_report(summary["torque_bound"])))
    extra += [
        split_section(motor_report_markdown(motors)),
        *([split_section(mounted_report_markdown(mounted))] if mounted is not None else []),
        split_section(structure_report_markdown(structure)),
    ]
    if "verification" in summary:
        body = verification_report(summary["verification"])
        extra.append(("Forward-dynamics verification", body))
    at = [h for h, _ in sections].index("Outputs")
    sections[at:at] = extra
    out = []
    for heading, body in sections:
        if heading == "Outputs":
            out.append((heading, outputs_section(files)))
            out.append(("Figures", figures_section(files)))
            out.append(("Provenance", provenance_section(summary["provenance"])))
        else:
            out.append((heading, body))
    return out


# --------------------------------------------------------------------------- outputs
def diagnosis_files(cfg: Config, diagnosis: Diagnosis) -> dict[str, str | bytes]:
    """The output folder of a refused weld: diagnosis.md, diagnosis.json and the picture."""
    fig = closest_poses_figure(cfg, diagnosis)
    return {
        "diagnosis.md": diagnosis_markdown(diagnosis, cfg.name),
        "diagnosis.json": json_text(diagnosis_summary(diagnosis), "diagnosis.json"),
        PICTURE: figure_bytes(fig, "png"),
    }


def output_files(result: WeldResult) -> dict[str, str | bytes]:
    """Contents of the output folder, keyed by relative path (e.g. ``plots/q.png``)."""
    header, columns = trajectory_table(result.trajectory)
    files: dict[str, str | bytes] = {
        "robot.urdf": result.robot_urdf,
        "workcell.urdf": result.workcell_urdf,
        "trajectory.csv": csv_text(header, columns, "trajectory.csv"),
        "summary.json": json_text(result.summary, "summary.json"),
        "report.md": result.report,
        "config.yaml": yaml_text(result.cfg.to_dict(), "config.yaml"),
        **result.plots,
        **result.exports,
    }
    if result.verification is not None:
        table = verification_table(result.verification.closed_loop, period=result.cfg.weld.dt)
        files["verification.csv"] = csv_text(*table, name="verification.csv")
    if result.animation_html is not None:
        files["animation.html"] = result.animation_html
    return files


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


def write_output_folder(
    files: dict[str, str | bytes], out_dir: str | Path, option: str | None = None
) -> Path:
    """Write ``files`` (relative path -> content) as the output folder, atomically.

    As :func:`write_weld_outputs`: its missing parent folders are created, and removed
    again on a failure; a previous ``out_dir`` is left as it was.
    """
    out_dir = check_output_dir(out_dir, option, parents=True)
    made = make_parents(out_dir, option)
    try:
        with atomic_output_dir(out_dir, option) as tmp:
            for name, content in files.items():
                target = tmp / name
                target.parent.mkdir(parents=True, exist_ok=True)
                data = content if isinstance(content, bytes) else content.encode("utf-8")
                atomic_write_bytes(target, data)
    except BaseException:
        remove_empty(made)
        raise
    return out_dir
