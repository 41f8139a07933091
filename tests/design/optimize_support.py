"""A stand-in candidate evaluation for the optimiser's tests: the real screen, a known cost.

The objective is ``1 + (d - D_STAR)^2`` [kg] of the plinth distance ``d`` alone, and a
candidate works when the real pose-free screen passes, so the constrained optimum of a
one-variable problem is known to a brute-force grid. Module level, so that Dask workers
can import it.
"""

from __future__ import annotations

import dataclasses

from pipeweld.design.candidate import CandidateResult, CandidateTask
from pipeweld.design.screen import ScreenVerdict, screen
from pipeweld.design.search_space import Variables, candidate_config

#: The unconstrained optimum of the stand-in's cost [m].
D_STAR = 2.5


def toy_cost(distance: float) -> float:
    """The stand-in's moving mass [kg] at a plinth distance [m]."""
    return 1.0 + (distance - D_STAR) ** 2


def toy_evaluate(task: CandidateTask) -> CandidateResult:
    """The real screen of ``task``'s candidate, and :func:`toy_cost` as its mass."""
    v = task.variables
    verdict = screen(candidate_config(task.cfg, v))
    cost = toy_cost(v.distance)
    return CandidateResult(task.number, v, verdict, verdict.passed,
                           cost if verdict.passed else None, cost,
                           "" if verdict.passed else f"{verdict.condition}", None, 0.0)


#: The stand-in price's cheapest plinth distance [m], inside the screen's [0.6, 1.35] m.
D_CHEAP = 0.8


def toy_price(distance: float) -> float:
    """The stand-in's price [USD] at a plinth distance [m]: cheapest at :data:`D_CHEAP`."""
    return 100.0 * (1.0 + (distance - D_CHEAP) ** 2)


def toy_evaluate_priced(task: CandidateTask) -> CandidateResult:
    """:func:`toy_evaluate` with :func:`toy_price` as a working candidate's price."""
    r = toy_evaluate(task)
    price = toy_price(r.variables.distance) if r.feasible else None
    return dataclasses.replace(r, price=price, least_margin=1.0 + r.variables.distance,
                               margin_check="motor_factor")


def priced_candidate(k: int, mass: float, price: float, margin: float) -> CandidateResult:
    """A working candidate ``k`` of moving mass [kg], price [USD] and least margin [-]."""
    v = Variables(1.0, (0.5, 0.4, 0.3, 0.3, 0.3))
    return CandidateResult(k, v, ScreenVerdict(None, 0.0), True, mass, 1.0, "", None, 0.1,
                           price=price, least_margin=margin, margin_check="motor_factor")
