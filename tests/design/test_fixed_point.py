"""The sizing loop against a brute-force search for the lightest self-consistent choice.

A fake catalogue and a fake sizing with loads that grow with the mounted mass stand in
for the planner and the selectors, so that every self-consistent choice can be listed.
"""

import dataclasses
import itertools
import json

import numpy as np
import pytest

from pipeweld.config.job_config import Config
from pipeweld.design.evaluation import Binding, RoundEvaluation
from pipeweld.design.fixed_point import run_fixed_point
from pipeweld.design.parts_choice import PartsChoice
from pipeweld.exceptions import InfeasiblePath

ACTUATORS = {"a1": 1.0, "a2": 2.0, "a3": 4.0, "a4": 8.0}  # name -> mass [kg]; capacity = mass
PROFILES = {"p1": 1.0, "p2": 2.0, "p3": 3.0, "p4": 5.0}  # name -> mass per metre; capacity


def choice_of(cfg: Config) -> PartsChoice | None:
    return None if cfg.name == "config" else PartsChoice(**{
        k: tuple(v) for k, v in json.loads(cfg.name).items()})


def mount(cfg: Config, choice: PartsChoice) -> Config:
    return dataclasses.replace(cfg, name=json.dumps(dataclasses.asdict(choice)))


def smallest(catalogue: dict[str, float], load: float) -> tuple[str, bool]:
    fits = [n for n, cap in sorted(catalogue.items(), key=lambda kv: kv[1]) if cap >= load]
    return (fits[0], True) if fits else (max(catalogue, key=catalogue.__getitem__), False)


def sizing(choice: PartsChoice | None, base: np.ndarray, gain: float) -> tuple[PartsChoice, bool]:
    """Joint 2's and 3's actuators and link 2's profile carry base + gain * mounted mass."""
    mass = 0.0 if choice is None else (
        sum(ACTUATORS.get(a, 0.0) for a in choice.actuators)
        + sum(PROFILES.get(p, 0.0) for p in choice.profiles))
    a2, ok2 = smallest(ACTUATORS, base[0] + gain * mass)
    a3, ok3 = smallest(ACTUATORS, base[1] + gain * mass)
    p2, ok4 = smallest(PROFILES, base[2] + gain * mass)
    picked = PartsChoice(("", a2, a3, "", "", ""), (p2, "", "", "", ""))
    return picked, ok2 and ok3 and ok4


def fake_evaluate(base: np.ndarray, gain: float):
    def evaluate(cfg: Config) -> RoundEvaluation:
        picked, ok = sizing(choice_of(cfg), base, gain)
        binding = None if ok else Binding("capacity", 1.0, 2.0, "-", True)
        return RoundEvaluation(picked, ok, binding, (0.0,) * 6, 0.0, {})
    return evaluate


def brute_force(base: np.ndarray, gain: float) -> PartsChoice | None:
    """The lightest choice whose own sizing picks it again and passes."""
    best, best_mass = None, np.inf
    for a2, a3, p2 in itertools.product(ACTUATORS, ACTUATORS, PROFILES):
        choice = PartsChoice(("", a2, a3, "", "", ""), (p2, "", "", "", ""))
        picked, ok = sizing(choice, base, gain)
        mass = ACTUATORS[a2] + ACTUATORS[a3] + PROFILES[p2]
        if ok and picked == choice and mass < best_mass:
            best, best_mass = choice, mass
    return best


def run(base: np.ndarray, gain: float, rounds: int = 10):
    cfg = Config().replace(**{"design.max_rounds": rounds})
    return run_fixed_point(cfg, None, fake_evaluate(base, gain), mount,
                           ACTUATORS.__getitem__, PROFILES.__getitem__)


@pytest.mark.parametrize("seed", range(12))
def test_loop_finds_the_lightest_self_consistent_choice(seed):
    rng = np.random.default_rng(seed)
    base, gain = rng.uniform(0.2, 3.0, 3), rng.uniform(0.0, 0.3)
    outcome = run(base, gain)
    expected = brute_force(base, gain)
    if expected is None:
        assert not outcome.feasible
        assert outcome.binding is not None
    else:
        assert outcome.feasible, outcome.binding
        assert outcome.final.mounted == expected
        assert outcome.final.evaluation.picked == expected  # the sizing repeats the choice


def test_rounds_grow_monotonically_and_stop_on_repeat():
    outcome = run(np.array([0.5, 1.5, 0.5]), 0.25)
    masses = [sum(ACTUATORS.get(a, 0.0) for a in r.mounted.actuators)
              for r in outcome.rounds[1:]]
    assert masses == sorted(masses)
    assert outcome.converged and outcome.rounds[-1].mounted == outcome.rounds[-2].evaluation.picked
    assert outcome.rounds[0].mounted is None and len(outcome.rounds) >= 3


def test_no_part_strong_enough_is_reported_after_convergence():
    outcome = run(np.array([20.0, 0.5, 0.5]), 0.0)  # joint 2 needs 20, the largest has 8
    assert outcome.converged and not outcome.feasible
    assert outcome.binding == Binding("capacity", 1.0, 2.0, "-", True)
    assert outcome.binding.shortfall == pytest.approx(2.0, rel=1e-12)


def test_runaway_loads_stop_at_max_rounds():
    # gain 1: every part added raises the load by its own mass, so nothing repeats in 2 rounds
    outcome = run(np.array([0.5, 0.5, 0.5]), 1.0, rounds=2)
    assert not outcome.converged and len(outcome.rounds) == 2
    assert outcome.binding.constraint == "convergence"
    assert "round" in outcome.binding.message()


def test_planner_refusal_stops_the_loop_and_names_it():
    def refuse(cfg):
        raise InfeasiblePath("no path around the pipe", phi=0.2)
    cfg = Config()
    outcome = run_fixed_point(cfg, None, refuse, mount, ACTUATORS.__getitem__,
                              PROFILES.__getitem__)
    assert not outcome.feasible and len(outcome.rounds) == 1
    assert outcome.binding.constraint == "weld path"
    assert "no path around the pipe" in outcome.binding.message()


def test_a_cycle_ends_with_the_heavier_parts_checked_on_their_own_loads():
    """The sizing alternates: with a3 mounted at q2 a2 suffices, with a2 it needs a3."""
    def evaluate(cfg):
        mounted = choice_of(cfg)
        a2 = "a2" if mounted is not None and mounted.actuators[1] == "a3" else "a3"
        picked = PartsChoice(("", a2, "", "", "", ""), ("p1", "", "", "", ""))
        return RoundEvaluation(picked, True, None, (0.0,) * 6, 0.0, {})

    checked = []

    def verify(cfg, ev):
        checked.append(choice_of(cfg))
        return dataclasses.replace(ev, picked=choice_of(cfg), ok=True)

    outcome = run_fixed_point(Config(), None, evaluate, mount, ACTUATORS.__getitem__,
                              PROFILES.__getitem__, verify=verify)
    assert outcome.converged and outcome.feasible and outcome.final.checked
    assert outcome.final.mounted.actuators[1] == "a3"  # the heavier of the cycle
    assert checked == [outcome.final.mounted]
    assert outcome.final.evaluation.picked == outcome.final.mounted
    without = run_fixed_point(Config(), None, evaluate, mount, ACTUATORS.__getitem__,
                              PROFILES.__getitem__)
    assert not without.converged and without.binding.constraint == "convergence"
