"""The optimiser: at least as good as a brute-force grid, the same history on any workers."""

from __future__ import annotations

from contextlib import ExitStack

import numpy as np
import pytest

from pipeweld.config.loading import load_config
from pipeweld.design.candidate import CandidateTask
from pipeweld.design.history import pick
from pipeweld.design.optimizer import run_study, serial_map
from pipeweld.design.pareto import pareto_front
from pipeweld.design.search_space import SearchSpace, Variables
from pipeweld.parallel.dask_client import dask_client, map_in_order
from tests.design.optimize_support import (
    D_CHEAP,
    D_STAR,
    toy_cost,
    toy_evaluate,
    toy_evaluate_priced,
)

#: The paper's arm at 0.2 x its lengths (2.76 m): the screen's reach bounds the distance.
SCALE = 0.2


@pytest.fixture(scope="module")
def problem():
    # 32 trials: every seed 0..5 then beats the 26-point grid (24 left seed 3 at 2.458 > 2.44)
    cfg = load_config(None, {"design.trials": 32, "design.batch": 4, "design.seed": 3})
    fixed = tuple((SCALE * v, SCALE * v) for v in cfg.robot.link_lengths)
    return cfg, SearchSpace((0.5, 3.0), fixed)


def test_best_is_at_least_as_good_as_a_brute_force_grid(problem):
    cfg, space = problem
    best = pick(run_study(cfg, space, toy_evaluate))
    lengths = tuple(lo for lo, _ in space.lengths)
    grid = [toy_evaluate(CandidateTask(0, cfg, Variables(float(d), lengths)))
            for d in np.linspace(0.5, 3.0, 26)]
    works = [g for g in grid if g.feasible]
    assert works and not all(g.feasible for g in grid)  # the constraint is active
    assert best.feasible
    assert best.objective <= min(g.objective for g in works) + 1e-12
    # the fixed lengths stay at their one value
    assert best.variables.lengths == lengths


def test_the_configured_arm_is_the_first_candidate_when_it_lies_in_the_ranges(problem):
    cfg, space = problem
    first = run_study(cfg.replace(**{"design.trials": 1}), space, toy_evaluate)[0]
    assert first.variables.distance == cfg.pipe.distance  # 3.0 m, the range's end
    outside = SearchSpace((0.5, 2.5), space.lengths)
    assert outside.start(cfg) is None
    assert run_study(cfg.replace(**{"design.trials": 1}), outside,
                     toy_evaluate)[0].variables.distance != cfg.pipe.distance


def test_history_replayed_continues_the_same_search(problem):
    cfg, space = problem
    whole = run_study(cfg, space, toy_evaluate)
    calls = []

    def counted(task):
        calls.append(task.number)
        return toy_evaluate(task)

    resumed = run_study(cfg, space, counted, history=whole[:10])
    assert [r.variables for r in resumed] == [r.variables for r in whole]
    assert calls == list(range(10, 32))  # the replayed ten are not evaluated again


def _history(cfg, space, workers):
    with ExitStack() as stack:
        client = dask_client(stack, None, workers)
        results = run_study(cfg, space, toy_evaluate,
                            lambda fn, tasks: map_in_order(client, fn, tasks, "test"))
    return [(r.number, r.variables, r.objective, r.constraints) for r in results]


@pytest.mark.slow
def test_same_seed_gives_the_same_history_on_one_and_two_workers(problem):
    cfg, space = problem
    cfg = cfg.replace(**{"design.trials": 8})
    serial = [(r.number, r.variables, r.objective, r.constraints)
              for r in run_study(cfg, space, toy_evaluate, serial_map)]
    assert _history(cfg, space, 1) == serial
    assert _history(cfg, space, 2) == serial


def test_toy_cost_is_the_distance_parabola():
    assert toy_cost(2.5) == 1.0 and toy_cost(1.5) == pytest.approx(2.0)


def test_pareto_is_a_seeded_two_objective_search_that_replays(problem):
    cfg, space = problem
    cfg = cfg.replace(**{"design.objective": "pareto"})
    whole = run_study(cfg, space, toy_evaluate_priced)
    again = run_study(cfg, space, toy_evaluate_priced)
    assert [r.variables for r in again] == [r.variables for r in whole]  # seeded
    tpe = run_study(cfg.replace(**{"design.objective": "mass"}), space, toy_evaluate_priced)
    assert [r.variables for r in tpe] != [r.variables for r in whole]  # another sampler
    calls = []

    def counted(task):
        calls.append(task.number)
        return toy_evaluate_priced(task)

    resumed = run_study(cfg, space, counted, history=whole[:10])
    assert [r.variables for r in resumed] == [r.variables for r in whole]
    assert calls == list(range(10, 32))
    # the toy's Pareto-optimal distances are D_CHEAP up to the reach: mass and price conflict
    front = pareto_front(whole)
    ds = [m.variables.distance for m in front.members]
    assert len(ds) >= 3 and all(D_CHEAP - 1e-9 <= d <= D_STAR + 1e-9 for d in ds), ds


def test_a_seeded_study_samples_both_sides_and_starts_from_the_configured_one(problem):
    cfg, space = problem
    cfg = cfg.replace(**{"design.trials": 16, "construction.side": "-y"})
    both = SearchSpace(space.distance, space.lengths, ("+y", "-y"))
    results = run_study(cfg, both, toy_evaluate)
    sides = [r.variables.side for r in results]
    assert sides[0] == "-y" and results[0].variables.distance == cfg.pipe.distance
    assert set(sides) == {"+y", "-y"}
    again = run_study(cfg, both, toy_evaluate)  # seeded: the same sides again
    assert [r.variables for r in again] == [r.variables for r in results]
