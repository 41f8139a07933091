"""The Pareto front of ``design --optimize`` over moving mass and price, and pareto.csv.

:func:`pareto_front` takes the candidates of a history and keeps the working ones that
have a moving mass [kg] and a price [USD] (:attr:`CandidateResult.price`, the parts' list
prices, :mod:`pipeweld.design.merit`). A working candidate with a part without a list
price has no price: it is left out of the front and counted (:attr:`ParetoFront.unpriced`).
Of the priced ones, the front is the non-dominated set, both minimised: ``a`` dominates
``b`` when ``a.mass <= b.mass`` and ``a.price <= b.price`` with one of them strictly less.
Equal points do not dominate each other: duplicates are all on the front.

Each member carries its **least safety margin** (:attr:`CandidateResult.least_margin`):
the smallest, over the design criteria of the report, of the factor by which the last
round's value clears its limit (value / limit for the motor factor over
``motors.safety_factor``, the gearbox rated and repeated-peak ratings over their loads,
the von Mises and buckling factors over theirs; limit / value for the inertia ratio and
the varying tip deflection; :func:`~pipeweld.design.merit.least_margin`), and the check
that gives it. :meth:`ParetoFront.chosen` is the member with the largest least margin,
the design ``design.objective: pareto`` returns.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from dataclasses import dataclass

from pipeweld.design.candidate import CandidateResult
from pipeweld.design.merit import USD_PER_EUR
from pipeweld.design.search_space import NAMES, SIDE, Variables
from pipeweld.design.summary_types import ParetoMemberSummary, ParetoSummary

__all__ = [
    "PARETO_COLUMNS",
    "FrontMember",
    "ParetoFront",
    "pareto_csv",
    "pareto_front",
    "pareto_summary",
    "priced_designs",
]

#: pareto.csv's columns: SI units and USD in the names.
PARETO_COLUMNS = ("trial", "mass_kg", "price_usd", "price_estimated", "least_margin",
                  "margin_check", *(f"{name}_m" for name in NAMES), SIDE)


@dataclass(frozen=True)
class FrontMember:
    """One design on the front.

    Attributes:
        trial: the candidate's trial number.
        mass: its moving mass with the parts mounted [kg].
        price: its parts' list price [USD].
        price_estimated: that price holds an estimate.
        least_margin: its least safety margin [-] (None when it has none).
        margin_check: the criterion that gives it ("" when none).
        variables: its plinth distance and L2..L6 [m], its construction side.
    """

    trial: int
    mass: float
    price: float
    price_estimated: bool
    least_margin: float | None
    margin_check: str
    variables: Variables


@dataclass(frozen=True)
class ParetoFront:
    """The non-dominated working designs over (moving mass, price).

    Attributes:
        members: the front, by increasing mass (then price, then trial): the price
            falls as the mass rises, except between equal points.
        priced: the working candidates with a mass and a price (those the front is of).
        unpriced: the working candidates left out, a part without a list price.
    """

    members: tuple[FrontMember, ...]
    priced: int
    unpriced: int

    def __post_init__(self) -> None:
        pairs = [(m.mass, m.price) for m in self.members]
        for (m0, p0), (m1, p1) in zip(pairs, pairs[1:], strict=False):
            if not ((m0, p0) == (m1, p1) or (m0 < m1 and p0 > p1)):
                raise ValueError(f"not a front by increasing mass: ({m0}, {p0}) then "
                                 f"({m1}, {p1})")
        if len(self.members) > self.priced or min(self.priced, self.unpriced) < 0:
            raise ValueError(f"{len(self.members)} members of {self.priced} priced designs")

    def chosen(self) -> FrontMember | None:
        """The member with the largest least margin (then the lightest; None: empty).

        A member without a least margin comes after every one with one.
        """
        if not self.members:
            return None
        return min(self.members, key=lambda m: (
            -m.least_margin if m.least_margin is not None else math.inf, m.mass, m.trial))


def priced_designs(results: Sequence[CandidateResult]) -> list[FrontMember]:
    """The working candidates with a finite moving mass and a price, in trial order.

    Each as a :class:`FrontMember` (on the front or not): the points the front is of.
    """
    return [FrontMember(r.number, r.moving_mass, r.price, r.price_estimated, r.least_margin,
                        r.margin_check, r.variables)
            for r in results if r.feasible and r.moving_mass is not None
            and math.isfinite(r.moving_mass) and r.price is not None
            and math.isfinite(r.price)]


def pareto_front(results: Sequence[CandidateResult]) -> ParetoFront:
    """The Pareto front of the working candidates of ``results`` (see the module doc).

    Sorted by (mass, price, trial), a candidate is on the front when its price is below
    every lighter-or-equal one's kept so far, or it equals the last member kept.
    """
    priced = priced_designs(results)
    unpriced = sum(r.feasible and r.moving_mass is not None and r.price is None
                   for r in results)
    members: list[FrontMember] = []
    for m in sorted(priced, key=lambda m: (m.mass, m.price, m.trial)):
        last = members[-1] if members else None
        if last is None or m.price < last.price or (m.mass, m.price) == (last.mass,
                                                                        last.price):
            members.append(m)
    return ParetoFront(tuple(members), len(priced), unpriced)


def _cell(value: float | bool | int | str | None) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return str(int(value))
    return repr(value) if isinstance(value, float) else str(value)


def pareto_csv(front: ParetoFront) -> str:
    """pareto.csv's text: one row per member, by increasing mass (full precision)."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(PARETO_COLUMNS)
    for m in front.members:
        w.writerow([_cell(x) for x in (m.trial, m.mass, m.price, m.price_estimated,
                                       m.least_margin, m.margin_check or None,
                                       *m.variables.values().values(), m.variables.side)])
    return out.getvalue()


def _member_summary(m: FrontMember) -> ParetoMemberSummary:
    return {"trial": m.trial, "moving_mass": m.mass, "price": m.price,
            "price_estimated": m.price_estimated, "least_margin": m.least_margin,
            "margin_check": m.margin_check, "variables": m.variables.values(),
            "side": m.variables.side}


def pareto_summary(front: ParetoFront) -> ParetoSummary:
    """design.json's ``pareto``: the members, the counts, the chosen member's trial."""
    chosen = front.chosen()
    return {"members": [_member_summary(m) for m in front.members], "priced": front.priced,
            "unpriced": front.unpriced, "chosen": None if chosen is None else chosen.trial,
            "usd_per_eur": USD_PER_EUR}
