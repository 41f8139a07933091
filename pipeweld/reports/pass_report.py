"""A procedure's weld in summary.json and report.md: each arc welded, the WPS it follows.

:func:`arc_summaries` is summary.json's ``arcs`` (one entry per arc the arm welds: its
pass, half, radius, where it starts on trajectory.csv's clock, its path and its errors);
:func:`procedure_reasons` turns the sectors outside the qualified ranges into the
weld's ``reasons`` (the weld is then not feasible); :func:`pass_sections` is report.md's
part: the WPS (:mod:`pipeweld.reports.procedure_report`'s sections) and the arcs welded.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from pipeweld.motion.timed_arcs import TimedArc, arc_offsets
from pipeweld.procedure.arc_plans import ArcPlan
from pipeweld.procedure.procedure_summary import ProcedureSummary
from pipeweld.procedure.wps_table import RangeBreach
from pipeweld.reports.procedure_report import (
    passes_section,
    process_section,
    qualified_section,
    sectors_section,
)
from pipeweld.reports.summary_types import ArcSummary, Reason
from pipeweld.simulation.verification import VerificationRun


def arc_summaries(
    plans: Sequence[ArcPlan], arcs: Sequence[TimedArc], runs: Sequence[VerificationRun],
    lengths: Sequence[float], gap: float,
) -> list[ArcSummary]:
    """summary.json's ``arcs``: one entry per arc, in welding order (SI units).

    Args:
        plans: the arcs as planned (pass, half, seam).
        arcs: the same arcs timed, with their trajectories.
        runs: each arc's verification, or empty without one.
        lengths: link lengths L2..L6 [m].
        gap: time between two arcs on trajectory.csv's clock [s] (``weld.dt``).
    """
    offsets = arc_offsets(arcs, gap)
    out: list[ArcSummary] = []
    for k, (plan, arc) in enumerate(zip(plans, arcs, strict=True)):
        closed = runs[k].closed_loop if runs else None
        traj = arc.trajectory
        out.append({
            "pass_number": plan.arc.pass_index + 1,
            "name": plan.arc.pass_name,
            "half": plan.arc.half,
            "direction": plan.arc.direction,
            "radius": plan.arc.radius,
            "phi_start": plan.arc.phi_start,
            "phi_end": plan.arc.phi_end,
            "start_time": float(offsets[k]),
            "duration": arc.law.duration,
            "arc_length": arc.law.arc_length,
            "branch": str(arc.path.branch),
            "winding": int(arc.path.winding),
            "min_clearance": float(np.min(traj.clearance)),
            "max_tip_error": max(float(np.max(traj.tip_error)), float(arc.path.max_tip_error)),
            "max_tip_speed_error": arc.max_tip_speed_error(lengths),
            "peak_standoff_error": None if closed is None else closed.peak_standoff_error,
            "peak_tool_angle_error": None if closed is None else closed.peak_tool_angle_error,
        })
    return out


def procedure_reasons(breaches: Sequence[RangeBreach]) -> list[Reason]:
    """The weld's ``reasons`` for the sectors outside the procedure's qualified ranges.

    ``check`` is ``procedure_heat_input`` or ``procedure_travel_speed``, ``subject``
    ``pass <k> sector <j>``, ``phi`` the sector's start [rad]; ``time`` is None (a
    setpoint, not a sample).
    """
    return [{
        "check": f"procedure_{b.quantity}",
        "subject": f"pass {b.row.pass_number} sector {b.row.sector_number}",
        "value": b.value,
        "limit": b.low if b.value < b.low else b.high,
        "time": None,
        "phi": b.row.path.phi_start,
        "message": b.message,
    } for b in breaches]


def _arcs_table(arcs: Sequence[ArcSummary]) -> str:
    head = ("| pass | half | direction | tip radius | start | arc on | branch | min clearance "
            "| tip speed error | simulated standoff error |\n"
            "|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for a in arcs:
        standoff = a["peak_standoff_error"]
        sim = "—" if standoff is None else f"{standoff * 1e3:.3g} mm"
        rows.append(
            f"| {a['pass_number']} {a['name']} | {a['half']} | {a['direction']} | "
            f"{a['radius'] * 1e3:.2f} mm | {a['start_time']:.1f} s | {a['duration']:.1f} s | "
            f"{a['branch']} | {a['min_clearance'] * 1e3:.1f} mm | "
            f"{a['max_tip_speed_error'] * 60000.0:.2g} mm/min | {sim} |")
    return "\n".join([head, *rows])


def pass_sections(s: ProcedureSummary, arcs: Sequence[ArcSummary]) -> list[tuple[str, str]]:
    """report.md's procedure sections: the WPS, then every arc as welded."""
    arc_on = math.fsum(a["duration"] for a in arcs)
    welded = (
        f"The arm welds {len(arcs)} arcs, {arc_on:.1f} s of arc-on time. trajectory.csv "
        "lists them back to back in welding order, one sample period apart, with the integer "
        "columns `pass` and `sector` (numbered as in procedure.csv); the arm jumps between "
        "one arc's end and the next one's start there: the moves between passes (lift off, "
        "reposition, touch down) and the interpass waits are not part of this weld.\n\n"
        + _arcs_table(arcs))
    parts = [process_section(s), passes_section(s), sectors_section(s), qualified_section(s)]
    sections = [("Weld procedure " + s.procedure.name, "\n\n".join(
        _demote(p) for p in parts))]
    sections.append(("Arcs welded", welded))
    return sections


def _demote(section: str) -> str:
    """A ``## `` section of the procedure report as a ``### `` subsection."""
    return "#" + section if section.startswith("## ") else section
