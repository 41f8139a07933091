"""The cycle job (``pipeweld cycle``): plan the weld, build the cycle, check, time, export.

:func:`run_cycle` runs the stages and returns a :class:`CycleResult`;
:data:`CYCLE_OUTPUTS` (:func:`cycle_files`) makes the output folder's contents, which the
CLI writes atomically with :func:`pipeweld.weld.output_folder.write_output_folder`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from datetime import UTC, datetime
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from pipeweld.animation.html_page import animation_html
from pipeweld.config.job_config import Config
from pipeweld.cycle.clearance_check import PhaseClearance, check_cycle
from pipeweld.cycle.cycle_report import CycleSummary, cycle_report, cycle_summary, trajectory_csv
from pipeweld.cycle.export_pool import ExportPool
from pipeweld.cycle.multipass import (
    pass_sector_columns,
    pass_time,
    plan_procedure_cycle,
    sample_phi,
    time_split,
)
from pipeweld.cycle.plan import CyclePlan, check_cycle_config, plan_cycle
from pipeweld.cycle.samples import CycleSamples, sample_cycle
from pipeweld.cycle.verification import CycleVerification, verify_cycle
from pipeweld.export.controller_export import EXPORT_NOTES, check_export, export_samples
from pipeweld.motion.loaded_motion import LoadedMotion
from pipeweld.motion.time_law import time_law_from_config
from pipeweld.outputs.text_formats import json_text, yaml_text
from pipeweld.planning.planner import WeldPath, plan_weld_path
from pipeweld.planning.requirements.requirement_set import workcell_pairs
from pipeweld.plots.phase_timeline import phase_timeline_figure
from pipeweld.plots.rendering import figure_bytes
from pipeweld.procedure.arc_plans import ArcPlan, plan_arcs
from pipeweld.reports.weld_report import provenance
from pipeweld.robot.collision import workcell_collision_check
from pipeweld.robot.description import render_workcell_urdf
from pipeweld.robot.model import RobotModel, load_model
from pipeweld.sizing.motors import size_motors
from pipeweld.weld.manifest import Content, Manifest, OutputFile, OutputGroup
from pipeweld.weld.stages import Stages, quiet_stages

if TYPE_CHECKING:
    pass

Array = NDArray[np.float64]


@dataclass(frozen=True)
class CycleResult:
    """Everything the cycle job computed (files made by :func:`cycle_files`).

    ``passes`` are a procedure's arcs as planned, in welding order (empty for one weld).
    """

    cfg: Config
    plan: CyclePlan
    samples: CycleSamples
    clearances: tuple[PhaseClearance, ...]
    summary: CycleSummary
    report: str
    robot_urdf: str
    workcell_urdf: str
    verification: CycleVerification | None = None
    plots: dict[str, bytes] = field(default_factory=dict)
    exports: dict[str, str | bytes] = field(default_factory=dict)
    animation_html: str | None = None
    passes: tuple[ArcPlan, ...] = ()


def run_cycle(
    cfg: Config,
    stages: Stages | None = None,
    plan: Callable[[Config], WeldPath] | None = None,
    load_robot: Callable[[Config], RobotModel] | None = None,
    animation: bool = True,
    plot_format: str | None = "png",
    export_workers: int = 1,
) -> CycleResult:
    """Run the cycle job on ``cfg``: every stage, no file written.

    The ``ros/`` files are made by an :class:`pipeweld.cycle.export_pool.ExportPool` worker
    (``export_workers``; 0: in this process) while this process simulates the cycle and
    builds the animation; the "ros files" timing is the wait for it after that.

    Raises:
        ConfigError: on a bad setting (before the planner runs).
        InfeasiblePath: when the planner finds no weld path or TOPP-RA no timing.
        CycleCollision: when a phase breaks a clearance or a joint range.
    """
    run = quiet_stages(stages)
    with ExportPool(export_workers) as pool:
        return _run_stages(cfg, run, pool, plan, load_robot, animation, plot_format)


def _plan_stages(
    cfg: Config, run: Stages, plan: Callable[[Config], WeldPath] | None,
    load_robot: Callable[[Config], RobotModel] | None,
) -> tuple[RobotModel, str, CyclePlan, tuple[ArcPlan, ...]]:
    """The robot, the workcell URDF and the cycle: the single weld's, or a procedure's.

    A procedure's arcs are planned one by one (:func:`pipeweld.procedure.arc_plans.plan_arcs`)
    and joined by the moves of :func:`pipeweld.cycle.multipass.plan_procedure_cycle`.
    """
    law = None
    if cfg.procedure is None:
        law = run.stage("time law", time_law_from_config, cfg)
        check_export(cfg, law.duration)  # the cycle is longer than its weld
    robot = run.stage("robot model", load_model if load_robot is None else load_robot, cfg)
    workcell = run.stage("workcell urdf", render_workcell_urdf, cfg)
    if law is not None:
        path = run.stage("plan weld path", plan_weld_path if plan is None else plan, cfg)
        cycle = run.stage("cycle phases", plan_cycle, cfg, path.joint_path, law, robot.model)
        return robot, workcell, cycle, ()
    arc_plan = None if plan is None else (lambda c, _seam: plan(c))
    plans = run.long_stage("plan passes", plan_arcs, cfg, arc_plan)
    cycle = run.stage("cycle phases", plan_procedure_cycle, cfg, plans, robot.model)
    return robot, workcell, cycle, plans


def _run_stages(
    cfg: Config, run: Stages, pool: ExportPool, plan: Callable[[Config], WeldPath] | None,
    load_robot: Callable[[Config], RobotModel] | None, animation: bool, plot_format: str | None,
) -> CycleResult:
    check_cycle_config(cfg)  # cheap checks first: a bad setting fails before the planner
    robot, workcell, cycle, plans = _plan_stages(cfg, run, plan, load_robot)
    check_export(cfg, cycle.duration)
    clear = run.stage("clearance check", check_cycle, cycle, cfg)
    samples = run.stage("samples and efforts", sample_cycle, cycle, cfg.weld.dt, robot.model)
    if plans:
        phi = sample_phi(cycle, plans, samples.t)
    else:
        law, weld = cycle.time_law, cycle.phase("weld")
        phi = law.evaluate(np.clip(samples.t - weld.start, 0.0, law.duration)).phi
    coal = run.stage("3-D collision check", workcell_collision_check, workcell_pairs(cfg),
                     workcell, samples.q, samples.t, phi)
    motors = run.stage("motor sizing", size_motors,
                       LoadedMotion.of_states(samples, samples.dynamics.effort), cfg)
    ticks, waypoints = run.stage("export samples", export_samples, cycle, robot.model, cfg)
    pool.submit(ticks, waypoints)
    verification = None
    if cfg.verify.enabled:
        verification = run.stage("verification", verify_cycle, cfg, robot.model, cycle)
    plots = {}
    if plot_format is not None:
        fig = run.stage("phase timeline", phase_timeline_figure, cycle.names,
                        [p.start for p in cycle.phases], [p.end for p in cycle.phases],
                        samples.t, samples.dq, [p.label for p in cycle.phases])
        plots[f"plots/phase_timeline.{plot_format}"] = figure_bytes(fig, plot_format)
    page = None
    if animation:
        page = run.stage("animation", animation_html, cfg, samples.t, samples.q, robot.urdf)
    exports = run.stage("ros files", pool.files)
    summary = cycle_summary(cfg, cycle, samples, clear, coal, motors, verification,
                            dict(run.timings))
    if plans:
        summary["time_split"] = time_split(cycle)
        summary["pass_times"] = {str(k): v for k, v in pass_time(cycle, plans).items()}
    summary["provenance"] = provenance(cfg, datetime.now(UTC))
    result = CycleResult(
        cfg=cfg, plan=cycle, samples=samples, clearances=clear, summary=summary,
        report="", robot_urdf=robot.urdf, workcell_urdf=workcell,
        verification=verification, plots=plots, exports=exports, animation_html=page,
        passes=plans,
    )
    report = cycle_report(summary, CYCLE_OUTPUTS.names(result), motors, coal, verification)
    return replace(result, report=report)


def _trajectory_csv(result: CycleResult) -> str:
    """trajectory.csv, with a procedure's ``pass`` and ``sector`` columns (0 off the arcs)."""
    passes = None
    if result.passes:
        s = result.samples
        passes = pass_sector_columns(result.plan, result.passes, s.t, s.phase)
    return trajectory_csv(result.plan, result.samples, passes)


#: The cycle job's output folder, in the order report.md lists it.
CYCLE_OUTPUTS: Manifest[CycleResult] = Manifest((
    OutputFile("trajectory.csv", "one row per sample of the whole cycle, with its phase",
               lambda r: _trajectory_csv(r)),
    OutputFile("summary.json", "the numbers of report.md",
               lambda r: json_text(r.summary, "summary.json")),
    OutputFile("report.md", "the cycle's report", lambda r: r.report),
    OutputFile("config.yaml", "the configuration used",
               lambda r: yaml_text(r.cfg.to_dict(), "config.yaml")),
    OutputFile("robot.urdf", "the robot", lambda r: r.robot_urdf),
    OutputFile("workcell.urdf", "robot, pipe, seam frame, floor", lambda r: r.workcell_urdf),
    OutputGroup("plots/", lambda r: r.plots, lambda name: "the phases against time"),
    OutputGroup("ros/", lambda r: r.exports, lambda name: EXPORT_NOTES.get(name, "")),
    OutputFile("animation.html", "the cycle in meshcat; open it in a browser",
               lambda r: r.animation_html or "", lambda r: r.animation_html is not None),
))


def summary_lines(result: CycleResult) -> list[str]:
    """What the job says it found: the cycle time by phase, the verdict, the verification."""
    s = result.summary
    if "time_split" in s:  # a procedure: dozens of phases, the split says more
        times = ", ".join(f"{n} {v:.2f}" for n, v in s["time_split"].items())
    else:
        times = ", ".join(f"{n} {p['duration']:.2f}" for n, p in s["phases"].items())
    lines = [f"[pipeweld] cycle {s['cycle_time']:.2f} s ({times} s); "
             f"{'feasible' if s['feasible'] else 'NOT FEASIBLE'}"]
    v = result.verification
    if v is not None:
        lines.append(f"[pipeweld] verification: weld standoff error "
                     f"{v.weld_standoff_error * 1000.0:.2g} mm")
    return lines


def cycle_files(result: CycleResult) -> dict[str, Content]:
    """The output folder's contents, keyed by relative path."""
    return CYCLE_OUTPUTS.files(result)
