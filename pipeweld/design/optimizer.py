"""The optimiser of ``pipeweld design --optimize``: Optuna's TPE with constraints, in batches.

:func:`run_study` asks Optuna for ``design.batch`` candidates at a time, evaluates the
batch through ``map_batch`` (in parallel on Dask, or one after the other) and tells the
results back **in trial order**, with their constraint values
(:attr:`~pipeweld.design.candidate.CandidateResult.constraints`). The sampler is seeded
(``design.seed``) and the batch does not depend on the workers, so the history is the same
whichever worker finishes first and however many there are. Until ``design.trials``
candidates have been told. The sampler is TPE with constraints (``Trial.set_constraint``:
a candidate that breaks a constraint ranks below every one that does not, and among them
by the sum of its violations), its first :data:`STARTUP_TRIALS` candidates random.

``design.objective: pareto`` makes the study multi-objective over (moving mass [kg],
price [USD]) (:func:`objective_values`), sampled by NSGA-II (seeded, a population of
:data:`PARETO_POPULATION`) with the same constraints: Optuna's constrained domination
ranks a candidate that breaks one below every one that does not.

``history`` replays candidates evaluated before (``--resume``): the search asks the same
candidates again (the sampler draws the same numbers in the same order), and those
already in the history are told its results instead of being evaluated again.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

from pipeweld.config.job_config import Config
from pipeweld.design.candidate import CandidateResult, CandidateTask
from pipeweld.design.search_space import SearchSpace
from pipeweld.exceptions import ConfigError

if TYPE_CHECKING:
    import optuna

__all__ = [
    "CONSTRAINTS",
    "PARETO_POPULATION",
    "STARTUP_TRIALS",
    "BatchMap",
    "Evaluate",
    "objective_values",
    "run_study",
    "serial_map",
]

#: The names of the constraint values (:attr:`CandidateResult.constraints`).
CONSTRAINTS = ("reach", "excess")

#: Random candidates before TPE models the history.
STARTUP_TRIALS = 10
#: NSGA-II's population (``design.objective: pareto``): the first generation is random;
#: 16 gives the default 64 trials four generations.
PARETO_POPULATION = 16

Evaluate = Callable[[CandidateTask], CandidateResult]
BatchMap = Callable[[Evaluate, list[CandidateTask]], list[CandidateResult]]


def serial_map(evaluate: Evaluate, tasks: list[CandidateTask]) -> list[CandidateResult]:
    """Evaluate ``tasks`` one after the other, in this process."""
    return [evaluate(t) for t in tasks]


def _study(seed: int, objective: str) -> optuna.Study:
    # Here, not at the top: Optuna ~0.5 s more on `pipeweld --help`.
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    if objective == "pareto":
        nsga = optuna.samplers.NSGAIISampler(seed=seed, population_size=PARETO_POPULATION)
        return optuna.create_study(directions=["minimize", "minimize"], sampler=nsga)
    sampler = optuna.samplers.TPESampler(seed=seed, n_startup_trials=STARTUP_TRIALS)
    return optuna.create_study(direction="minimize", sampler=sampler)


def objective_values(result: CandidateResult, objective: str) -> list[float]:
    """What the study is told of ``result``: [moving mass] or, ``pareto``, [mass, price].

    The mass is :attr:`CandidateResult.objective` [kg]; the price [USD] is inf without
    one (a failing candidate, or a part without a list price): any priced design with
    no more mass dominates it.
    """
    if objective != "pareto":
        return [result.objective]
    return [result.objective, math.inf if result.price is None else result.price]


def _tell(study: optuna.Study, trial: optuna.Trial, result: CandidateResult,
          objective: str) -> None:
    for key, value in zip(CONSTRAINTS, result.constraints, strict=True):
        trial.set_constraint(key, value)
    study.tell(trial, objective_values(result, objective))


def _evaluate(tasks: list[CandidateTask], evaluate: Evaluate, map_batch: BatchMap,
              history: Sequence[CandidateResult]) -> list[CandidateResult]:
    """The batch's results: those in ``history`` replayed, the others evaluated."""
    old = {t.number: history[t.number] for t in tasks if t.number < len(history)}
    for t in tasks:
        if t.number in old and old[t.number].variables != t.variables:
            raise ConfigError("--resume", f"trial {t.number}",
                              "a history.csv of this search (same configuration, ranges, "
                              "seed, batch); its candidates differ from this search's")
    todo = [t for t in tasks if t.number not in old]
    new = dict(zip((t.number for t in todo), map_batch(evaluate, todo) if todo else [],
                   strict=True))
    return [old.get(t.number) or new[t.number] for t in tasks]


def run_study(
    cfg: Config, space: SearchSpace, evaluate: Evaluate, map_batch: BatchMap = serial_map,
    on_result: Callable[[CandidateResult], None] | None = None,
    history: Sequence[CandidateResult] = (),
) -> list[CandidateResult]:
    """Search ``space`` for the lightest design of ``cfg``, or its front (the module doc).

    Args:
        cfg: the configuration (``design.trials``, ``design.batch``, ``design.seed``).
        space: the variables' ranges.
        evaluate: one candidate's evaluation
            (:func:`~pipeweld.design.candidate.evaluate_candidate`).
        map_batch: evaluates a batch, its results in the batch's order.
        on_result: called for each result, in trial order (progress output).
        history: results of an earlier run of the same search, replayed.

    Returns:
        Every candidate's result, in trial order.

    Raises:
        ConfigError: naming ``--resume`` when ``history`` is not of this search.
    """
    study = _study(cfg.design.seed, cfg.design.objective)
    free = space.distributions()
    start = space.start(cfg)
    if start is not None:  # the configured arm first (ask gives enqueued trials in order)
        study.enqueue_trial(start)
    results: list[CandidateResult] = []
    while len(results) < cfg.design.trials:
        n = min(cfg.design.batch, cfg.design.trials - len(results))
        trials = [study.ask(free) for _ in range(n)]
        tasks = [CandidateTask(t.number, cfg, space.variables(t.params)) for t in trials]
        for trial, result in zip(trials, _evaluate(tasks, evaluate, map_batch, history),
                                 strict=True):
            _tell(study, trial, result, cfg.design.objective)
            results.append(result)
            if on_result is not None:
                on_result(result)
    return results
