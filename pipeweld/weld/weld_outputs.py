"""The weld job's output folder: its files from a :class:`~pipeweld.weld.weld_result.WeldResult`.

:data:`WELD_OUTPUTS` lists the folder in the order report.md lists it and makes each
file's content (:func:`output_files`); :func:`write_weld_outputs` writes them atomically;
:func:`report_sections` makes report.md's sections from the typed result (the outputs
section from :data:`WELD_OUTPUTS`). To add a file, add it to :data:`WELD_OUTPUTS`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from pipeweld.export.controller_export import EXPORT_NOTES
from pipeweld.motion.timed_arcs import TimedArc, arc_offsets
from pipeweld.motion.trajectory import WeldTrajectory, trajectory_table
from pipeweld.outputs.text_formats import csv_text, json_text, yaml_text
from pipeweld.procedure.arc_plans import ArcPlan
from pipeweld.reports.collision_report import HEADING as COLLISION_HEADING
from pipeweld.reports.collision_report import collision_report
from pipeweld.reports.effort_report import effort_report
from pipeweld.reports.markdown import split_section
from pipeweld.reports.motor_report import motor_report_markdown, mounted_report_markdown
from pipeweld.reports.pass_report import pass_sections
from pipeweld.reports.structure_report import structure_report_markdown
from pipeweld.reports.verification_report import (
    verification_report,
    verification_table,
)
from pipeweld.reports.weld_report import (
    figures_section,
    outputs_section,
    provenance_section,
    report_sections,
)
from pipeweld.simulation.verification import VerificationRun
from pipeweld.weld.manifest import Manifest, OutputFile, OutputGroup
from pipeweld.weld.output_folder import write_output_folder
from pipeweld.weld.weld_arcs import (
    pass_columns,
)
from pipeweld.weld.weld_result import WeldResult

Array = NDArray[np.float64]

__all__ = [
    "WELD_OUTPUTS",
    "output_files",
    "report_sections_of",
    "trajectory_csv_text",
    "verification_csv_text",
    "write_weld_outputs",
]


def report_sections_of(result: WeldResult) -> list[tuple[str, str]]:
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
