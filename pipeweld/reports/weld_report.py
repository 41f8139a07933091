"""summary.json and report.md of the weld job: per-joint peaks, limits, clearances.

:func:`weld_summary` gathers the numbers (SI units; docs/outputs.md lists the keys),
:func:`report_sections` turns them into report.md sections (heading, markdown)
that the weld job extends (before Timings, the last), and :func:`weld_report`
assembles the text; :func:`outputs_section` lists the files of a job's manifest.
:func:`provenance` is the ``provenance`` key (pipeweld version, configuration digest,
date) and :func:`figures_section` the report's embedded pictures.

Units are written one way throughout report.md: ``N·m`` for torques and moments,
``m/s²`` style exponents, ``deg`` for angles shown in degrees.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config, config_digest
from pipeweld.motion.time_series import rms_in_time
from pipeweld.motion.timed_arcs import TimedArc
from pipeweld.motion.trajectory import WeldTrajectory
from pipeweld.planning.requirements import pipe_clearance
from pipeweld.planning.requirements.pipe_clearance import PipeClearance
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.reports.feasibility import infeasibility_reasons, joint_position_limits
from pipeweld.reports.summary_types import JointStatistics, Provenance, WeldSummary

Array = NDArray[np.float64]

#: Per-joint statistics in summary.json, under "q1".."q6".
JOINT_STATISTICS = (
    "peak_abs_effort",
    "rms_effort",
    "peak_abs_velocity",
    "peak_abs_acceleration",
    "peak_abs_power",
)


def joint_statistics(traj: WeldTrajectory, cfg: Config) -> dict[str, JointStatistics]:
    """Per-joint peaks, RMS and limits, keyed "q1".."q6" (SI units).

    Each entry has the keys of :data:`JOINT_STATISTICS` plus the position range,
    the peak horizontal/vertical joint forces, the joint's position, velocity and
    effort limits (as in the URDF) and whether the motion stays within them.
    """
    effort = np.asarray(traj.dynamics.effort)
    force = np.asarray(traj.dynamics.force_in_world)
    rms = rms_in_time(traj.t, effort)
    power = np.abs(effort * traj.dq)
    out: dict[str, JointStatistics] = {}
    r = cfg.robot
    for j, (lo, hi) in enumerate(joint_position_limits(cfg)):
        v_limit = r.plinth_velocity_limit if j == 0 else r.velocity_limit
        e_limit = r.plinth_effort_limit if j == 0 else r.effort_limit
        peak_v = float(np.max(np.abs(traj.dq[:, j])))
        peak_e = float(np.max(np.abs(effort[:, j])))
        q_min, q_max = float(np.min(traj.q[:, j])), float(np.max(traj.q[:, j]))
        out[f"q{j + 1}"] = {
            "peak_abs_effort": peak_e,
            "rms_effort": float(rms[j]),
            "peak_abs_velocity": peak_v,
            "peak_abs_acceleration": float(np.max(np.abs(traj.ddq[:, j]))),
            "peak_abs_power": float(np.max(power[:, j])),
            "time_of_peak_effort": float(traj.t[int(np.argmax(np.abs(effort[:, j])))]),
            "min_position": q_min,
            "max_position": q_max,
            "peak_abs_force_x": float(np.max(np.abs(force[:, j, 0]))),
            "peak_abs_force_z": float(np.max(np.abs(force[:, j, 2]))),
            "velocity_limit": v_limit,
            "effort_limit": e_limit,
            "position_limits": [lo, hi],
            "within_position_limits": lo <= q_min and q_max <= hi,
            "within_velocity_limit": peak_v <= v_limit,
            "within_effort_limit": peak_e <= e_limit,
        }
    return out


def weld_summary(
    cfg: Config, arcs: Sequence[TimedArc], traj: WeldTrajectory, timings: dict[str, float]
) -> WeldSummary:
    """The summary.json data (SI units; docs/outputs.md lists them).

    Args:
        cfg: the configuration.
        arcs: the weld's arcs: the single weld's one, or a procedure's in welding order
            (:mod:`pipeweld.motion.timed_arcs`).
        traj: the weld trajectory (the arcs joined).
        timings: seconds per stage so far.

    The arc keys of several arcs: ``phi_start`` of the first, ``phi_end`` of the last,
    ``arc_length`` and ``duration`` their sums, ``travel_speed``, ``ramp_arc_length``,
    ``peak_tangential_acceleration`` and ``max_tip_speed_error`` their largest, ``branch``
    every arc's, comma-separated, and ``winding`` the first arc's (summary["passes"]
    lists each arc's own).
    """
    i_min = int(np.argmin(traj.clearance))
    joints = joint_statistics(traj, cfg)
    paths, laws = [a.path for a in arcs], [a.law for a in arcs]
    tip_error = max(float(np.max(traj.tip_error)), *(float(p.max_tip_error) for p in paths))
    tool_error = max(
        float(np.max(np.abs(traj.tool_angle_error))),
        *(float(p.max_tool_angle_error) for p in paths),
    )
    within_limits = all(
        s["within_position_limits"] and s["within_velocity_limit"] and s["within_effort_limit"]
        for s in joints.values()
    )
    reasons = infeasibility_reasons(traj, cfg, joints)
    collision_free = all(bool(p.feasible) for p in paths) and not any(
        r["check"].endswith("_clearance") for r in reasons
    )
    summary: WeldSummary = {
        "config": cfg.name,
        "feasible": collision_free and within_limits,
        "within_limits": within_limits,
        "collision_free": collision_free,
        "reasons": reasons,
        "pipe_diameter": cfg.pipe.diameter,
        "pipe_centre": [cfg.pipe.distance, cfg.pipe.centre_height],
        "seam_radius": cfg.seam_radius,
        "travel_speed": max(law.max_speed for law in laws),
        "standoff": cfg.weld.standoff,
        "ramp_time": cfg.weld.ramp_time,
        "dt": cfg.weld.dt,
        "direction": cfg.weld.direction,
        "phi_start": laws[0].phi_start,
        "phi_end": laws[-1].phi_end,
        "arc_length": math.fsum(law.arc_length for law in laws),
        "ramp_arc_length": max(law.ramp_arc_length for law in laws),
        "peak_tangential_acceleration": max(law.peak_tangential_acceleration for law in laws),
        "duration": math.fsum(law.duration for law in laws),
        "samples": int(len(traj.t)),
        "plinth_height": float(traj.q[0, 0]),
        "min_clearance": float(traj.clearance[i_min]),
        "min_clearance_phi": float(traj.phi[i_min]),
        "min_clearance_time": float(traj.t[i_min]),
        pipe_clearance.FIELD: requirement_set(cfg).of(PipeClearance).margin,
        "min_floor_clearance": _min_or_none(traj.floor_clearance),
        "min_plinth_clearance": _min_or_none(traj.plinth_clearance),
        "max_tip_error": tip_error,
        "max_tool_angle_error": tool_error,
        "max_tip_speed_error": max(a.max_tip_speed_error(cfg.robot.lengths) for a in arcs),
        "branch": ",".join(str(p.branch) for p in paths),
        "winding": int(paths[0].winding),
        "q1": joints["q1"], "q2": joints["q2"], "q3": joints["q3"],
        "q4": joints["q4"], "q5": joints["q5"], "q6": joints["q6"],
        "timings": {k: float(v) for k, v in timings.items()},
    }
    return summary


def _min_or_none(values: Array | None) -> float | None:
    """Smallest value (None when unknown or +inf, i.e. no such obstacle)."""
    if values is None:
        return None
    low = float(np.min(values))
    return low if math.isfinite(low) else None


def joint_entries(summary: WeldSummary) -> tuple[JointStatistics, ...]:
    """The per-joint statistics ``q1``..``q6`` of a summary, in joint order."""
    s = summary
    return s["q1"], s["q2"], s["q3"], s["q4"], s["q5"], s["q6"]


def verdict_sentence(summary: WeldSummary) -> str:
    """The report's first words on feasibility: the verdict and what it means."""
    if summary["feasible"]:
        return ("The weld is **feasible**: collision-free with the margins and within the "
                "URDF limits of every joint.")
    n = len(summary["reasons"])
    return (f"The weld is **NOT feasible** ({n} reason{'s' if n != 1 else ''} below): "
            "feasible means collision-free with the margins and within the URDF limits "
            "of every joint.")


def report_sections(summary: WeldSummary) -> list[tuple[str, str]]:
    """Sections of report.md as (heading, markdown body), Timings last.

    The weld job inserts its other sections (3-D check, motors, outputs, ...) before Timings.
    """
    s = summary
    limits = "stay within" if s["within_limits"] else "**do not stay within**"
    clear = "keeps" if s["collision_free"] else "**does not keep**"
    config = "\n".join(
        [
            "| quantity | value |",
            "|---|---|",
            f"| pipe diameter | {s['pipe_diameter']:.4g} m |",
            f"| pipe centre (x, z) | ({s['pipe_centre'][0]:.4g}, {s['pipe_centre'][1]:.4g}) m |",
            f"| seam radius (R + standoff) | {s['seam_radius']:.6g} m |",
            f"| travel speed | {s['travel_speed'] * 60000.0:.4g} mm/min "
            f"({s['travel_speed']:.6g} m/s) |",
            f"| standoff | {s['standoff'] * 1000.0:.4g} mm |",
            f"| direction, start angle | {s['direction']}, "
            f"{math.degrees(s['phi_start']):.4g} deg |",
            f"| seam sweep | {math.degrees(abs(s['phi_end'] - s['phi_start'])):.4g} deg, "
            f"{s['arc_length']:.6g} m |",
            f"| ramps | {s['ramp_time']:.4g} s each, over {s['ramp_arc_length'] * 1000.0:.3g} mm "
            f"of seam below full speed; peak tangential acceleration "
            f"{s['peak_tangential_acceleration'] * 1000.0:.3g} mm/s² |",
            f"| duration, samples | {s['duration']:.6g} s, {s['samples']} at dt {s['dt']:.4g} s |",
        ]
    )
    feasibility = "\n".join(
        [
            verdict_sentence(s),
            "",
            f"The arm {clear} its clearance margins to the pipe, the floor and the plinth "
            f"column; the joints {limits} the URDF position, velocity and effort limits.",
            *([""] if s["reasons"] else []),
            *[f"- **{r['message']}**" for r in s["reasons"]],
            "",
            f"- minimum clearance of links 2..5: {s['min_clearance'] * 1000.0:.2f} mm "
            f"at seam angle {math.degrees(s['min_clearance_phi']):.1f} deg, "
            f"t = {s['min_clearance_time']:.1f} s "
            f"(margin {s[pipe_clearance.FIELD] * 1000.0:.0f} mm)",
            f"- largest tip error: {s['max_tip_error']:.3g} m; "
            f"largest tool-angle error: {s['max_tool_angle_error']:.3g} rad",
            f"- plinth (q1) held at {s['plinth_height']:.4g} m",
        ]
    )
    rows = [
        "| joint | peak abs effort | rms effort | peak abs velocity | peak abs acceleration "
        "| peak abs power | limits ok |",
        "|---|---|---|---|---|---|---|",
    ]
    for j, st in enumerate(joint_entries(s), start=1):
        e_unit, v_unit, a_unit = ("N", "m/s", "m/s²") if j == 1 else ("N·m", "rad/s", "rad/s²")
        within = all(st[k] for k in ("within_position_limits", "within_velocity_limit",
                                     "within_effort_limit"))
        ok = "yes" if within else "**no**"
        rows.append(
            f"| q{j} | {st['peak_abs_effort']:.4g} {e_unit} | {st['rms_effort']:.4g} {e_unit} "
            f"| {st['peak_abs_velocity']:.4g} {v_unit} "
            f"| {st['peak_abs_acceleration']:.4g} {a_unit} "
            f"| {st['peak_abs_power']:.4g} W | {ok} |"
        )
    timing = ", ".join(f"{k} {v:.2f} s" for k, v in s["timings"].items())
    return [
        ("Configuration", config),
        ("Feasibility", feasibility),
        ("Joint peaks", "\n".join(rows)),
        ("Timings", timing),
    ]


def outputs_section(files: Iterable[tuple[str, str]]) -> str:
    """The report's Outputs section: one line per file written, with what it holds.

    Args:
        files: (path, note) of each file written, in order (a job's manifest lists them;
            an empty note leaves the line without one).
    """
    return "\n".join(f"- `{name}`" + (f": {note}" if note else "") for name, note in files)


def weld_report(summary: WeldSummary, sections: list[tuple[str, str]] | None = None) -> str:
    """report.md text: a title and the sections of :func:`report_sections`."""
    sections = report_sections(summary) if sections is None else sections
    parts = [f"# Weld report: {summary['config']}", ""]
    for heading, body in sections:
        parts += [f"## {heading}", "", body, ""]
    return "\n".join(parts)


#: Figures embedded as pictures in report.md, in this order (others are linked).
KEY_FIGURES = ("overview_poses", "tip_path", "clearance", "structure", "verification_xy")
_FIGURE_CAPTIONS = {
    "overview_poses": "The arm at 12 moments of the weld, coloured by time",
    "tip_path": "Tip path against the seam circle, with its radial and tool-angle errors",
    "clearance": "Clearance of links 2..5 against the seam angle",
    "structure": "Peak link stress and arm tip deflection against time",
    "verification_xy": "Forward-dynamics verification: simulated tip and standoff error",
}
#: Formats a markdown viewer shows as a picture.
_PICTURE_FORMATS = (".png", ".svg")


def figures_section(files: Iterable[str]) -> str:
    """The report's Figures section: the key figures embedded, the per-joint ones linked.

    Args:
        files: the output files (relative paths); only ``plots/*`` ones are used, so
            every link points to a file of the output folder.

    Returns:
        Markdown: one ``![caption](plots/name.ext)`` per key figure (a plain link for
        PDF), then one line linking the per-joint diagrams; a note when there are none.
    """
    plots = {Path(n).stem: n for n in files if n.startswith("plots/")}
    if not plots:
        return "No figures (run with a plot format, e.g. the CLI's default png)."
    lines = []
    for stem in KEY_FIGURES:
        if stem in plots:
            name, caption = plots[stem], _FIGURE_CAPTIONS[stem]
            image = "!" if name.endswith(_PICTURE_FORMATS) else ""
            lines += [f"{image}[{caption}]({name})", ""]
    joints = [f"[q{k}]({plots[f'joint_q{k}']})" for k in range(1, 7) if f"joint_q{k}" in plots]
    if joints:
        lines.append("Per joint, the paper's six diagrams (motion, forces and torque against "
                     "time; ramps shaded): " + ", ".join(joints) + ".")
    others = [f"[{stem}]({n})" for stem, n in sorted(plots.items())
              if stem not in KEY_FIGURES and not stem.startswith("joint_q")]
    if others:
        lines.append("Other figures: " + ", ".join(others) + ".")
    return "\n".join(lines).strip()


def provenance(cfg: Config, created: datetime) -> Provenance:
    """The ``provenance`` key of summary.json: what made these outputs, and when.

    Args:
        cfg: the configuration.
        created: when the job ran (converted to UTC).

    Returns:
        ``pipeweld_version`` (of the installed distribution), ``config_sha256``
        (:func:`pipeweld.config.job_config.config_digest`) and ``created_utc`` (ISO 8601, seconds,
        ``Z``). The date differs from run to run, as the timings do.
    """
    # Here, not at the top: importlib.metadata, ~5 % more on `pipeweld --help`.
    from importlib.metadata import PackageNotFoundError, version

    try:
        pipeweld_version = version("pipeweld")
    except PackageNotFoundError:  # run from a source tree that is not installed
        pipeweld_version = "unknown (not installed)"
    when = created.astimezone(UTC).replace(microsecond=0)
    return {
        "pipeweld_version": pipeweld_version,
        "config_sha256": config_digest(cfg),
        "created_utc": when.isoformat().replace("+00:00", "Z"),
    }


def provenance_section(prov: Provenance) -> str:
    """The report's Provenance section from the ``provenance`` summary key."""
    return "\n".join([
        f"- pipeweld {prov['pipeweld_version']}",
        f"- configuration sha256 `{prov['config_sha256']}` (of config.yaml's settings, "
        "canonical JSON; equal digests mean equal settings)",
        f"- run on {prov['created_utc']} (UTC); the date and the timings below change from "
        "run to run, every other number of this report does not",
    ])
