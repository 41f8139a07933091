"""The ``pipeweld design --optimize`` job: the search on Dask, the design's folder.

:func:`run_optimize` runs round 1 of the configured arm (the report's first column), the
Optuna search (:func:`~pipeweld.design.optimizer.run_study`) with each batch evaluated on
Dask (:func:`~pipeweld.parallel.dask_client.dask_client`: an embedded LocalCluster, or
``scheduler``), and the weld job (:func:`~pipeweld.weld.weld_job.run_weld`) on the design
it returns: the lightest working candidate, or the nearest one (``design.objective:
pareto``: the member of the Pareto front with the largest least safety margin,
:func:`choose`). The output folder is the
design job's (:data:`~pipeweld.design.design_job.DESIGN_OUTPUTS`: design.yaml, robot.urdf,
bom when it works; design_report.md with a section on the search, design.json) and the
search's files (:func:`search_files`): ``history.csv``, ``history.parquet`` and
``plots/convergence.png``, and, when a working candidate has a price, ``pareto.csv`` and
``plots/pareto.png`` (:mod:`pipeweld.design.pareto`); ``plots/best_arm.png`` draws the
configured arm and the design.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from contextlib import ExitStack
from pathlib import Path
from typing import Any

from pipeweld.config.job_config import Config
from pipeweld.design.candidate import CandidateResult, CandidateTask, evaluate_candidate
from pipeweld.design.catalogue_check import check_catalogues
from pipeweld.design.columns import configured_column
from pipeweld.design.design_job import (
    DesignResult,
    SearchFiles,
    design_files,
    design_loop,
    design_summary,
)
from pipeweld.design.evaluation import parts_objective
from pipeweld.design.history import (
    history_csv,
    history_parquet,
    lighter_failures,
    pick,
    read_history,
)
from pipeweld.design.optimizer import BatchMap, Evaluate, run_study
from pipeweld.design.pareto import (
    ParetoFront,
    pareto_csv,
    pareto_front,
    pareto_summary,
    priced_designs,
)
from pipeweld.design.search_space import SearchSpace
from pipeweld.design.summary_types import OptimizationSummary, WeldCheckSummary
from pipeweld.exceptions import InfeasiblePath
from pipeweld.outputs.atomic import atomic_write_text
from pipeweld.parallel.dask_client import dask_client, map_in_order
from pipeweld.plots.convergence import convergence_figure
from pipeweld.plots.pareto import pareto_figure
from pipeweld.plots.rendering import figure_bytes
from pipeweld.weld.stages import Stages
from pipeweld.weld.weld_job import run_weld
from pipeweld.weld.weld_result import refusal_reason

__all__ = [
    "HISTORY",
    "checkpoint_path",
    "choose",
    "progress_line",
    "run_optimize",
    "search_files",
    "weld_check",
]

#: The history's file name in the output folder (an entry of the design job's manifest).
HISTORY = "history.csv"

Say = Callable[[str], None]


def weld_check(cfg: Config) -> WeldCheckSummary:
    """The weld job's verdict on ``cfg`` (no diagrams, no files)."""
    try:
        result = run_weld(cfg)
    except InfeasiblePath as exc:
        return {"feasible": False, "reason": f"the planner finds no path: {exc}"}
    feasible = bool(result.summary["feasible"])
    return {"feasible": feasible, "reason": "" if feasible else refusal_reason(result)}


def _pareto_png(results: list[CandidateResult], front: ParetoFront,
                returned: int | None) -> bytes:
    """plots/pareto.png: every priced working candidate, the front, the returned one."""
    designs = priced_designs(results)
    members = {m.trial for m in front.members}
    index = [d.trial for d in designs]
    fig = pareto_figure(
        [d.mass for d in designs], [d.price for d in designs],
        [d.trial in members for d in designs],
        [math.nan if d.least_margin is None else d.least_margin for d in designs],
        index.index(returned) if returned in index else None, front.unpriced)
    return figure_bytes(fig)


def search_files(results: list[CandidateResult], returned: int | None = None) -> SearchFiles:
    """history.csv, history.parquet and plots/convergence.png of the candidates.

    With pareto.csv and plots/pareto.png (trial ``returned`` ringed when it is drawn)
    when a working candidate has a price.
    """
    mass = [math.nan if r.moving_mass is None else r.moving_mass for r in results]
    fig = convergence_figure([r.number for r in results], mass, [r.feasible for r in results])
    front = pareto_front(results)
    fronted = front.priced > 0
    return SearchFiles(history_csv(results), history_parquet(results), figure_bytes(fig),
                       pareto_csv(front) if fronted else None,
                       _pareto_png(results, front, returned) if fronted else None)


def choose(results: list[CandidateResult], objective: str) -> CandidateResult:
    """The design returned: ``pareto``, the front's member with the largest least margin.

    Otherwise, and when no working candidate has a price, :func:`history.pick`'s: the
    lightest working candidate, or else the nearest.
    """
    member = pareto_front(results).chosen() if objective == "pareto" else None
    if member is None:
        return pick(results)
    return next(r for r in results if r.number == member.trial)


def progress_line(r: CandidateResult, done: int, trials: int, best: CandidateResult | None,
                  elapsed: float) -> str:
    """One candidate's progress line: the count, its verdict, the best so far, the time left.

    Args:
        r: the candidate just finished.
        done: candidates finished so far (``r`` included).
        trials: candidates the search runs.
        best: the lightest working candidate so far, or None.
        elapsed: wall time since the search started [s]; the time left is its mean per
            candidate times the candidates left.
    """
    mass = "" if r.moving_mass is None else f", moving mass {r.moving_mass:.2f} kg"
    why = f": {r.binding}" if r.binding else ""
    lead = "no working design yet" if best is None or best.moving_mass is None else (
        f"best {best.moving_mass:.2f} kg (candidate {best.number + 1})")
    left = elapsed / done * (trials - done)
    bar = "#" * round(20 * done / trials)
    return (f"[pipeweld] [{bar:<20}] candidate {done}/{trials} ({r.seconds:.2f} s): "
            f"{r.verdict}{mass}{why}; {lead}; about {left:.0f} s left")


def _reporter(say: Say | None, trials: int) -> Callable[[CandidateResult], None] | None:
    if say is None:
        return None
    start = time.perf_counter()
    seen: list[CandidateResult] = []

    def report(r: CandidateResult) -> None:
        seen.append(r)
        works = [c for c in seen if c.feasible and c.moving_mass is not None]
        best = min(works, key=lambda c: (c.moving_mass, c.number)) if works else None
        say(progress_line(r, len(seen), trials, best, time.perf_counter() - start))
    return report


def checkpoint_path(out: Path) -> Path:
    """Where ``design --optimize -o out`` keeps its history while it runs.

    Beside the output folder (``<out>.history.partial.csv``), since the folder itself is
    swapped in whole at the end; the CLI removes it once the folder is written, and
    ``--resume`` reads it when ``out/history.csv`` is not there (an interrupted run).
    """
    return out.with_name(f"{out.name}.history.partial.csv")


def _recorder(report: Callable[[CandidateResult], None] | None,
              checkpoint: Path | None) -> Callable[[CandidateResult], None] | None:
    """``report`` each result, and rewrite ``checkpoint`` (atomically) with all so far."""
    if checkpoint is None:
        return report
    done: list[CandidateResult] = []

    def record(r: CandidateResult) -> None:
        done.append(r)
        atomic_write_text(checkpoint, history_csv(done))
        if report is not None:
            report(r)
    return record


def _search(cfg: Config, space: SearchSpace, client: Any, say: Say | None,
            history: list[CandidateResult], checkpoint: Path | None = None,
            ) -> list[CandidateResult]:
    def on_dask(fn: Evaluate, tasks: list[CandidateTask]) -> list[CandidateResult]:
        return map_in_order(client, fn, tasks, "pipeweld-candidate")

    batch_map: BatchMap = on_dask
    return run_study(cfg, space, evaluate_candidate, batch_map,
                     _recorder(_reporter(say, cfg.design.trials), checkpoint), history)


def _optimization(cfg: Config, space: SearchSpace, results: list[CandidateResult],
                  chosen: CandidateResult, workers: int, seconds: float,
                  check: WeldCheckSummary) -> OptimizationSummary:
    works = [r for r in results if r.feasible]
    return {
        "objective": cfg.design.objective, "trials": len(results),
        "batch": cfg.design.batch, "seed": cfg.design.seed,
        "workers": workers, "seconds": seconds,
        "ranges": {k: [lo, hi] for k, (lo, hi) in space.bounds().items()},
        "sides": list(space.sides),
        "screened_out": sum(r.screen is None or not r.screen.passed for r in results),
        "planned": sum(r.screen is not None and r.screen.passed for r in results),
        "feasible": len(works), "best": chosen.number if chosen.feasible else None,
        "nearest": chosen.number, "variables": chosen.variables.values(),
        "side": chosen.variables.side,
        "moving_mass": chosen.moving_mass, "binding": chosen.binding,
        "lighter_failures": lighter_failures(results, chosen), "weld_check": check,
        "pareto": pareto_summary(pareto_front(results)),
    }


def run_optimize(cfg: Config, stages: Stages | None = None, scheduler: str | None = None,
                 workers: int | None = None, resume: Path | None = None,
                 checkpoint: Path | None = None) -> DesignResult:
    """Search the plinth distance, L2..L6 and the side of ``cfg`` for the lightest design.

    With ``design.objective: pareto``, for the front over moving mass and price, and
    return its member with the largest least safety margin (:func:`choose`).

    Args:
        cfg: the configuration (``design.trials``, ``batch``, ``seed`` and the ranges).
        stages: prints a line per candidate unless quiet (None: quiet).
        scheduler: an existing Dask scheduler's address; None starts a LocalCluster.
        workers: the LocalCluster's worker processes (None: one per core).
        resume: a history.csv of an earlier run of the same search, replayed first.
        checkpoint: a file rewritten (atomically) with the history so far after each
            batch, so that an interrupted run can be resumed from it; None: none.

    Raises:
        ConfigError: when the scheduler cannot be reached or ``resume`` cannot be read,
            or naming the catalogue's list when a catalogue offers a link or a joint no
            part (:func:`~pipeweld.design.catalogue_check.check_catalogues`).
    """
    check_catalogues(parts_objective(cfg))
    say = None if stages is None else stages.say
    start = time.perf_counter()
    space = SearchSpace.of(cfg)
    history = [] if resume is None else read_history(resume)
    first = design_loop(cfg.replace(**{"design.max_rounds": 1, "design.optimize": False}), say)
    with ExitStack() as stack:
        client = dask_client(stack, scheduler, workers)
        n_workers = len(client.nthreads())
        results = _search(cfg, space, client, say, history, checkpoint)
    chosen = choose(results, cfg.design.objective)
    if chosen.outcome is None and chosen.screen is not None and chosen.screen.passed:
        # replayed from history.csv: run its loop again for the report
        chosen = evaluate_candidate(CandidateTask(chosen.number, cfg, chosen.variables))
    outcome = chosen.outcome if chosen.outcome is not None and chosen.outcome.rounds else first
    final = outcome.final.cfg.replace(**{"design.optimize": False})
    check = weld_check(final) if outcome.rounds and outcome.final.evaluation is not None else {
        "feasible": False, "reason": "not run: the returned design was not planned"}
    summary = design_summary(cfg, outcome, configured_column(first.rounds[0]), None,
                             time.perf_counter() - start)
    summary["optimization"] = _optimization(cfg, space, results, chosen, n_workers,
                                            time.perf_counter() - start, check)
    files = design_files(summary, outcome, search_files(results, chosen.number),
                         first.rounds[0])
    return DesignResult(cfg, outcome, None, summary, files)
