"""design/pareto: the front against a brute-force dominance loop, its margins and its CSV."""

from __future__ import annotations

import csv
import io

import numpy as np
import pytest

from pipeweld.config.loading import load_config
from pipeweld.design.candidate import CandidateResult, with_merit
from pipeweld.design.evaluation import RoundEvaluation
from pipeweld.design.fixed_point import DesignOutcome, DesignRound
from pipeweld.design.merit import design_price
from pipeweld.design.pareto import (
    PARETO_COLUMNS,
    FrontMember,
    ParetoFront,
    pareto_csv,
    pareto_front,
)
from pipeweld.design.parts_choice import PartsChoice
from pipeweld.design.screen import ScreenVerdict
from pipeweld.design.search_space import Variables

PASSED = ScreenVerdict(None, 0.0)


def _results(seed: int, n: int) -> list[CandidateResult]:
    """``n`` candidates on a coarse grid of (mass, price): ties and duplicates are common."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        works = bool(rng.random() < 0.7)
        mass = float(rng.integers(1, 9)) * 0.5 if rng.random() < 0.95 else None
        price = float(rng.integers(1, 9)) * 100.0 if rng.random() < 0.8 else None
        margin = float(rng.uniform(0.9, 3.0))
        v = Variables(1.0 + 0.01 * k, (0.5, 0.4, 0.3, 0.3, 0.2 + 0.001 * k),
                      ("+y", "-y")[k % 2])
        out.append(CandidateResult(k, v, PASSED, works, mass, 1.0, "", None, 0.1,
                                   price=price if works else None,
                                   price_estimated=bool(k % 2), least_margin=margin,
                                   margin_check="motor_factor"))
    return out


def _brute_front(results: list[CandidateResult]) -> list[int]:
    """The trials no other priced working candidate dominates, by an O(n^2) loop."""
    pts = [(r.number, r.moving_mass, r.price) for r in results
           if r.feasible and r.moving_mass is not None and r.price is not None]
    front = []
    for t, m, p in pts:
        beaten = any(m2 <= m and p2 <= p and (m2 < m or p2 < p) for _, m2, p2 in pts)
        if not beaten:
            front.append(t)
    return sorted(front)


@pytest.mark.parametrize("seed", range(8))
def test_the_front_is_the_brute_force_non_dominated_set(seed):
    results = _results(seed, 12 + 9 * seed)
    front = pareto_front(results)
    assert sorted(m.trial for m in front.members) == _brute_front(results)
    works = [r for r in results if r.feasible and r.moving_mass is not None]
    assert front.priced == sum(r.price is not None for r in works)
    assert front.unpriced == sum(r.price is None for r in works)
    masses = [m.mass for m in front.members]
    assert masses == sorted(masses)


def test_duplicates_are_all_on_the_front_and_a_tie_is_dominated():
    v = Variables(1.0, (0.5, 0.4, 0.3, 0.3, 0.3))

    def r(k, mass, price):
        return CandidateResult(k, v, PASSED, True, mass, 1.0, "", None, 0.1, price=price)

    results = [r(0, 2.0, 300.0), r(1, 2.0, 300.0), r(2, 2.0, 400.0), r(3, 3.0, 300.0),
               r(4, 1.0, 500.0), r(5, 4.0, 100.0), r(6, 4.0, 100.0)]
    front = pareto_front(results)
    assert [m.trial for m in front.members] == [4, 0, 1, 5, 6] == sorted(
        _brute_front(results), key=[4, 0, 1, 5, 6].index)


def test_the_chosen_member_has_the_largest_least_margin():
    v = Variables(1.0, (0.5, 0.4, 0.3, 0.3, 0.3))
    members = (FrontMember(3, 1.0, 500.0, True, 1.2, "a", v),
               FrontMember(1, 2.0, 300.0, True, None, "", v),
               FrontMember(7, 3.0, 200.0, False, 1.9, "b", v),
               FrontMember(2, 4.0, 100.0, False, 1.9, "c", v))
    assert ParetoFront(members, 4, 0).chosen() == members[2]  # 1.9, the lighter
    assert ParetoFront((), 0, 3).chosen() is None
    with pytest.raises(ValueError, match="not a front"):
        ParetoFront((members[0], members[0].__class__(4, 2.0, 600.0, True, 1.0, "", v)), 2, 0)


def test_the_least_margin_of_a_constructed_candidate_by_hand():
    acts = ("NEMA23-1.26Nm", *["NEMA23-1.26Nm+EG23-10"] * 5)
    profiles = ("pmma_bar_20x3",) * 5
    cfg = load_config(None, {"robot.actuators": list(acts), "robot.profiles": list(profiles),
                             "robot.width": 0.02, "robot.thickness": 0.003,
                             "motors.safety_factor": 2.0, "motors.inertia_ratio_limit": 10.0,
                             "structure.target_factor": 2.0, "structure.buckling_factor": 2.0,
                             "structure.deflection_fraction": 0.2, "weld.standoff": 0.005})
    checks = {"motor_factor": 2.9, "gearbox_factor": 1.7, "inertia_ratio": 6.0,
              "link_factor": 5.0, "buckling_factor": 3.2, "varying_deflection": 0.8e-3}
    # by hand: 2.9/2 = 1.45, 1.7, 10/6 = 1.667, 5/2 = 2.5, 3.2/2 = 1.6, 1e-3/0.8e-3 = 1.25
    choice = PartsChoice(acts, profiles)
    ev = RoundEvaluation(choice, True, None, (0.0,) * 6, 4.2, checks)
    outcome = DesignOutcome((DesignRound(1, cfg, choice, ev, None, 0.5),), True, None)
    v = Variables(1.0, tuple(cfg.robot.link_lengths))
    r = with_merit(CandidateResult(0, v, PASSED, True, 4.2, 1.0, "", None, 0.5, outcome))
    assert r.least_margin == pytest.approx(1.25, rel=1e-12)
    assert r.margin_check == "varying_deflection"
    price = design_price(cfg)
    assert price is not None and r.price == price.usd and r.price_estimated
    failing = with_merit(CandidateResult(0, v, PASSED, False, 4.2, 1.0, "x", 2.0, 0.5,
                                         outcome))
    assert failing.price is None and failing.least_margin == r.least_margin


def test_pareto_csv_reads_back_to_the_front():
    front = pareto_front(_results(3, 40))
    assert front.members
    rows = list(csv.DictReader(io.StringIO(pareto_csv(front))))
    assert tuple(rows[0]) == PARETO_COLUMNS
    back = [FrontMember(int(x["trial"]), float(x["mass_kg"]), float(x["price_usd"]),
                        x["price_estimated"] == "1",
                        float(x["least_margin"]) if x["least_margin"] else None,
                        x["margin_check"],
                        Variables(float(x["distance_m"]),
                                  tuple(float(x[f"L{k}_m"]) for k in range(2, 7)), x["side"]))
            for x in rows]
    assert tuple(back) == front.members
