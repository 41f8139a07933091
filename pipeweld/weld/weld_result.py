"""The weld job's result: everything :func:`pipeweld.weld.weld_job.run_weld` computed.

:class:`WeldResult` holds the typed stages' results, the summary and the report;
:func:`summary_lines` and :func:`refusal_reason` say what it found in a few lines.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.motion.time_law import SeamTimeLaw
from pipeweld.motion.timed_arcs import TimedArc
from pipeweld.motion.trajectory import WeldTrajectory
from pipeweld.planning.planner import WeldPath
from pipeweld.procedure.arc_plans import ArcPlan
from pipeweld.procedure.procedure_summary import ProcedureSummary
from pipeweld.reports.summary_types import WeldSummary
from pipeweld.robot.collision import CollisionCheck
from pipeweld.simulation.verification import VerificationRun
from pipeweld.sizing.motors import MotorSizing
from pipeweld.sizing.mounted_motors import (
    MountedMotors,
)
from pipeweld.sizing.structure import StructureCheck

Array = NDArray[np.float64]

__all__ = ["WeldResult", "refusal_reason", "summary_lines"]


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
