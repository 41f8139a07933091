"""The output folder of a refused weld (``pipeweld weld`` and ``plan``): the diagnosis.

When the planner cannot follow the seam, :func:`write_diagnosis` diagnoses the refusal
(where, what binds, the nearest fix: :func:`pipeweld.planning.diagnosis.diagnose`) and
writes :data:`DIAGNOSIS_OUTPUTS` into the output folder instead of the job's outputs.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from pipeweld.config.job_config import Config
from pipeweld.exceptions import ArcInfeasible, InfeasiblePath
from pipeweld.outputs.text_formats import json_text
from pipeweld.planning.diagnosis import Diagnosis, diagnose
from pipeweld.plots.closest_poses import closest_poses_figure
from pipeweld.plots.rendering import figure_bytes
from pipeweld.procedure.arc_plans import arc_seam_of
from pipeweld.reports.diagnosis_report import PICTURE, diagnosis_markdown, diagnosis_summary
from pipeweld.weld.manifest import Content, Manifest, OutputFile
from pipeweld.weld.output_folder import write_output_folder
from pipeweld.weld.stages import Stages


@dataclass(frozen=True)
class Refusal:
    """A configuration the planner refused, and the diagnosis of the refusal."""

    cfg: Config
    diagnosis: Diagnosis


def _picture(refusal: Refusal) -> bytes:
    return figure_bytes(closest_poses_figure(refusal.cfg, refusal.diagnosis), "png")


#: The output folder of a refused weld.
DIAGNOSIS_OUTPUTS: Manifest[Refusal] = Manifest((
    OutputFile("diagnosis.md", "where the seam cannot be followed, what binds, the nearest fix",
               lambda r: diagnosis_markdown(r.diagnosis, r.cfg.name)),
    OutputFile("diagnosis.json", "the numbers of diagnosis.md",
               lambda r: json_text(diagnosis_summary(r.diagnosis), "diagnosis.json")),
    OutputFile(PICTURE, "the closest poses the planner found", _picture),
))


def diagnosis_files(cfg: Config, diagnosis: Diagnosis) -> dict[str, Content]:
    """The output folder of a refused weld: diagnosis.md, diagnosis.json and the picture."""
    return DIAGNOSIS_OUTPUTS.files(Refusal(cfg, diagnosis))


def write_diagnosis(
    cfg: Config, failure: InfeasiblePath, out: Path, option: str, stages: Stages
) -> Diagnosis:
    """Diagnose the planner's refusal ``failure`` and write its folder to ``out``.

    Args:
        cfg: the refused configuration.
        failure: the planner's refusal; one arc's of a procedure (:class:`ArcInfeasible`)
            is diagnosed on that arc's seam.
        out: the output folder (checked already).
        option: the option that named it, for errors (e.g. ``-o``).
        stages: runs the stages "diagnosis" and "diagnosis files".

    Returns:
        The diagnosis (the CLI prints its summary lines).
    """
    seam_of = arc_seam_of(failure.arc_index) if isinstance(failure, ArcInfeasible) else None
    diagnosis = stages.stage("diagnosis", diagnose, cfg, failure, seam_of)
    files = stages.stage("diagnosis files", diagnosis_files, cfg, diagnosis)
    write_output_folder(files, out, option)
    return diagnosis
