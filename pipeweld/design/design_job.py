"""The ``pipeweld design`` job: the sizing loop, the length search, the output folder.

:func:`run_design` runs everything and returns a :class:`DesignResult` holding the
contents of the output folder (:data:`DESIGN_OUTPUTS`);
:func:`pipeweld.weld.output_folder.write_output_folder` writes them atomically (the CLI calls
it). When the design works the folder holds:

* ``design.yaml``: the configuration with the parts (``robot.actuators``,
  ``robot.profiles``, the envelope ``robot.width`` x ``robot.thickness``, scaled
  ``robot.link_lengths``) that ``pipeweld weld --config design.yaml`` runs as is;
* ``robot.urdf``: its robot, with the actuators' housings and armature;
* ``bom.csv`` and ``bom.md``: the bill of materials;
* ``design_report.md`` and ``design.json``: the configured arm and the design side by
  side, every round (and every length trial), the binding constraint.

* ``plots/best_arm.png``: the configured arm beside the design, each at its worst pose
  (:mod:`pipeweld.design.arm_picture`).

When no design works only ``design_report.md``, ``design.json`` and the picture (the
nearest design's) are written.
``design --optimize`` adds its search's files (:class:`SearchFiles`): ``history.csv``,
``history.parquet`` and ``plots/convergence.png``, and ``pareto.csv`` and
``plots/pareto.png`` when a working candidate has a price.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

from pipeweld.config.job_config import Config
from pipeweld.design.arm_picture import best_arm_png
from pipeweld.design.bom import BomLine, bom_csv, bom_lines, bom_markdown, merge_lines
from pipeweld.design.catalogue_check import check_catalogues
from pipeweld.design.columns import configured_column, design_column
from pipeweld.design.design_report import design_report
from pipeweld.design.evaluation import (
    actuator_mass,
    design_limits,
    evaluate_round,
    mount_parts,
    parts_objective,
    profile_mass,
    verify_mounted,
)
from pipeweld.design.fixed_point import DesignOutcome, DesignRound, run_fixed_point
from pipeweld.design.length_scale import LengthSearch, ScaleTrial, search_lengths
from pipeweld.design.parts_choice import mounted_choice
from pipeweld.design.summary_types import (
    ConfiguredColumn,
    DesignSummary,
    RoundSummary,
    TrialSummary,
)
from pipeweld.exceptions import ConfigError
from pipeweld.outputs.text_formats import json_text, yaml_text
from pipeweld.robot.description import render_robot_urdf
from pipeweld.weld.manifest import Content, Manifest, OutputFile
from pipeweld.weld.stages import Stages

Say = Callable[[str], None]


@dataclass(frozen=True)
class DesignResult:
    """What ``pipeweld design`` found, and the output folder's contents.

    Attributes:
        cfg: the configuration it started from.
        outcome: the sizing loop of the design (the best length trial's when the
            lengths were searched, the nearest failing one's when none works).
        search: the length search, when ``design.scale_lengths`` is on.
        summary: design.json's content.
        files: relative path -> content of the output folder.
    """

    cfg: Config
    outcome: DesignOutcome
    search: LengthSearch | None
    summary: DesignSummary
    files: dict[str, str | bytes]

    @property
    def feasible(self) -> bool:
        """The design works (exit status 0)."""
        return self.outcome.feasible

    @property
    def path_found(self) -> bool:
        """Some round found a weld path; False: nothing was planned, so nothing sized."""
        return self.summary["path_found"]


def design_loop(cfg: Config, say: Say | None = None) -> DesignOutcome:
    """The sizing loop on ``cfg`` from the parts it names (none: the arm alone)."""
    def report(r: DesignRound) -> None:
        if say is not None:
            ev = r.evaluation
            state = (f"refused: {r.refusal}" if ev is None else
                     f"moving mass {ev.moving_mass:.2f} kg, peak |tau2| "
                     f"{ev.peak_efforts[1]:.4g} N m, checks {'pass' if ev.ok else 'fail'}")
            say(f"[pipeweld] design round {r.index}: {state} ({r.seconds:.2f} s)")

    return run_fixed_point(cfg, mounted_choice(cfg), evaluate_round, mount_parts,
                           actuator_mass, profile_mass, report, verify_mounted)


def _round_summary(r: DesignRound) -> RoundSummary:
    ev = r.evaluation
    picked = None if ev is None else ev.picked
    changed = ""
    if picked is not None:
        changed = ("every part" if r.mounted is None
                   else ", ".join(r.mounted.differences(picked)))
    return {
        "index": r.index, "seconds": r.seconds,
        "mounted": None if r.mounted is None else {
            "actuators": list(r.mounted.actuators), "profiles": list(r.mounted.profiles)},
        "picked": None if picked is None else {
            "actuators": list(picked.actuators), "profiles": list(picked.profiles)},
        "moving_mass": None if ev is None else ev.moving_mass,
        "peak_efforts": None if ev is None else list(ev.peak_efforts),
        "checks": None if ev is None else {
            k: v if math.isfinite(v) else None for k, v in ev.checks.items()},
        "ok": None if ev is None else ev.ok,
        "binding": None if ev is None or ev.binding is None else ev.binding.to_dict(),
        "failures": [] if ev is None else [b.message() for b in ev.failures],
        "refusal": r.refusal, "changed": "" if r.checked else changed,
        "checked": r.checked,
    }


def _trial_summary(t: ScaleTrial) -> TrialSummary:
    b = t.outcome.binding
    return {"scale": t.scale, "arm_length": t.scale * sum(t.cfg.robot.link_lengths)
            if not t.outcome.rounds else sum(t.cfg.robot.link_lengths),
            "rounds": len(t.outcome.rounds), "feasible": t.outcome.feasible,
            "seconds": t.outcome.total_seconds, "binding": None if b is None else b.message()}


def design_summary(cfg: Config, outcome: DesignOutcome, configured: ConfiguredColumn,
                   search: LengthSearch | None, seconds: float) -> DesignSummary:
    """design.json: the verdict, the two columns, every round and length trial.

    ``path_found`` is false when no round (of the design's loop, nor the configured
    arm's round) found a weld path: then nothing was sized, and ``moving_mass``,
    ``peak_efforts`` and the criteria of both columns are null.
    """
    final = outcome.final
    return {
        "config_name": cfg.name,
        "feasible": outcome.feasible,
        "path_found": (configured["moving_mass"] is not None
                       or any(r.evaluation is not None for r in outcome.rounds)),
        "converged": outcome.converged,
        "binding": None if outcome.binding is None else outcome.binding.to_dict(),
        "objective": cfg.design.objective,
        "seconds": seconds,
        "limits": design_limits(final.cfg),
        "configured": configured,
        "design": design_column(final),
        "rounds": [_round_summary(r) for r in outcome.rounds],
        "length_scale": (search.best.scale if search is not None and search.best is not None
                         else None if search is not None else 1.0),
        "reach_scale": None if search is None else search.reach_scale,
        "length_search": None if search is None else [_trial_summary(t) for t in search.trials],
    }


@dataclass(frozen=True)
class SearchFiles:
    """The files of ``design --optimize``'s search (:mod:`pipeweld.design.optimize_job`).

    Attributes:
        history_csv: history.csv's text, every candidate.
        history_parquet: history.parquet's bytes, the same table typed.
        convergence_png: plots/convergence.png, the moving mass by trial.
        pareto_csv: pareto.csv's text, the front over mass and price (None: no working
            candidate has a price, neither file is written).
        pareto_png: plots/pareto.png, every priced working design and the front.
    """

    history_csv: str
    history_parquet: bytes
    convergence_png: bytes
    pareto_csv: str | None = None
    pareto_png: bytes | None = None


@dataclass(frozen=True)
class DesignFolder:
    """What the design's output folder is made from.

    Attributes:
        summary: design.json's content.
        outcome: the sizing loop of the design.
        final: the design's own configuration (``design.scale_lengths`` off: re-running
            ``pipeweld design`` on it checks it at its lengths instead of searching again).
        bom: the bill of materials' lines (when the design works; else empty).
        search: the search's files (``design --optimize``; else None).
        best_arm: plots/best_arm.png (None: not drawn, e.g. a test's folder).
    """

    summary: DesignSummary
    outcome: DesignOutcome
    final: Config
    bom: list[BomLine]
    search: SearchFiles | None = None
    best_arm: bytes | None = None


def _works(folder: DesignFolder) -> bool:
    return folder.outcome.feasible


def _searched(folder: DesignFolder) -> bool:
    return folder.search is not None


def _drawn(folder: DesignFolder) -> bool:
    return folder.best_arm is not None


def _best_arm(folder: DesignFolder) -> bytes:
    if folder.best_arm is None:  # pragma: no cover - only called when _drawn
        raise ValueError("no picture of the arms in this folder")
    return folder.best_arm


def _search(folder: DesignFolder) -> SearchFiles:
    if folder.search is None:  # pragma: no cover - only called when _searched
        raise ValueError("no search files: not a design --optimize run")
    return folder.search


def _fronted(folder: DesignFolder) -> bool:
    return folder.search is not None and folder.search.pareto_csv is not None


def _pareto_csv(folder: DesignFolder) -> str:
    text = _search(folder).pareto_csv
    if text is None:  # pragma: no cover - only called when _fronted
        raise ValueError("no Pareto front: no working candidate has a price")
    return text


def _pareto_png(folder: DesignFolder) -> bytes:
    png = _search(folder).pareto_png
    if png is None:  # pragma: no cover - only called when _fronted
        raise ValueError("no Pareto front: no working candidate has a price")
    return png


#: The design's output folder (the design's own files only when it works).
DESIGN_OUTPUTS: Manifest[DesignFolder] = Manifest((
    OutputFile("design_report.md", "the configured arm and the design side by side",
               lambda f: design_report(f.summary)),
    OutputFile("design.json", "the numbers of design_report.md",
               lambda f: json_text(f.summary, "design.json")),
    OutputFile("design.yaml", "the design's configuration (`pipeweld weld --config`)",
               lambda f: yaml_text(f.final.to_dict(), "design.yaml"), _works),
    OutputFile("robot.urdf", "the design's robot, with the actuators' housings",
               lambda f: render_robot_urdf(f.final), _works),
    OutputFile("bom.csv", "the bill of materials", lambda f: bom_csv(f.bom), _works),
    OutputFile("bom.md", "the bill of materials", lambda f: bom_markdown(f.bom), _works),
    OutputFile("history.csv", "every candidate of `design --optimize`",
               lambda f: _search(f).history_csv, _searched),
    OutputFile("history.parquet", "history.csv's table, typed (nulls where it is empty)",
               lambda f: _search(f).history_parquet, _searched),
    OutputFile("plots/convergence.png", "moving mass by trial, and the best so far",
               lambda f: _search(f).convergence_png, _searched),
    OutputFile("pareto.csv", "the Pareto front over moving mass and price",
               _pareto_csv, _fronted),
    OutputFile("plots/pareto.png", "mass and price of the working designs, the front",
               _pareto_png, _fronted),
    OutputFile("plots/best_arm.png", "the configured arm and the design at their worst poses",
               _best_arm, _drawn),
))


def design_files(summary: DesignSummary, outcome: DesignOutcome,
                 search: SearchFiles | None = None,
                 configured: DesignRound | None = None) -> dict[str, Content]:
    """The output folder's contents (the design's files only when it works).

    ``search`` holds the files of ``design --optimize`` (None: not written);
    ``configured`` is round 1 of the configured arm, drawn beside the design in
    plots/best_arm.png (None: no picture).
    """
    final = outcome.final.cfg.replace(**{"design.scale_lengths": False,
                                         "design.optimize": False})
    bom = merge_lines(bom_lines(final)) if outcome.feasible else []
    picture = None if configured is None else best_arm_png(configured, outcome.final)
    return DESIGN_OUTPUTS.files(DesignFolder(summary, outcome, final, bom, search, picture))


def run_design(cfg: Config, stages: Stages | None = None) -> DesignResult:
    """Run the design of ``cfg``: the loop at its lengths, or the length search.

    Args:
        cfg: the configuration (``design.scale_lengths`` turns the length search on).
        stages: prints a line per round and length trial unless quiet (None: quiet).

    Raises:
        ConfigError: naming the catalogue's list when a catalogue offers a link or a
            joint no part (:func:`~pipeweld.design.catalogue_check.check_catalogues`),
            or ``design.objective`` when it is ``pareto`` (a front of ``--optimize``).
    """
    if cfg.design.objective == "pareto":
        raise ConfigError("design.objective", "pareto",
                          "mass or price without --optimize (pareto is the Pareto front of "
                          "design --optimize)")
    check_catalogues(parts_objective(cfg))
    say = None if stages is None else stages.say
    start = time.perf_counter()
    search = None
    if cfg.design.scale_lengths:
        # round 1 at the configured lengths: the report's first column
        first = design_loop(cfg.replace(**{"design.max_rounds": 1}), say)
        search = search_lengths(cfg, lambda c: design_loop(c, say), _trial_reporter(say))
        pick = search.best if search.best is not None else search.nearest
        # a factor whose configuration is invalid ran no round: show the configured one
        outcome = pick.outcome if pick.outcome.rounds else first
    else:
        first = outcome = design_loop(cfg, say)
    configured = configured_column(first.rounds[0])
    summary = design_summary(cfg, outcome, configured, search, time.perf_counter() - start)
    return DesignResult(cfg, outcome, search, summary,
                        design_files(summary, outcome, configured=first.rounds[0]))


def _trial_reporter(say: Say | None) -> Callable[[ScaleTrial], None] | None:
    if say is None:
        return None

    def report(t: ScaleTrial) -> None:
        verdict = "works" if t.outcome.feasible else (
            "fails: " + (t.outcome.binding.message() if t.outcome.binding else "?"))
        say(f"[pipeweld] length factor {t.scale:.4f} "
            f"(arm {sum(t.cfg.robot.link_lengths):.2f} m): {verdict}")
    return report
