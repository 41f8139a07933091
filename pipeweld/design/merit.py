"""What a working design is ranked by besides its moving mass: its price and least margin.

**Least safety margin** (:func:`least_margin`). Each design criterion of the report
(:data:`~pipeweld.design.design_report.CRITERIA`: key, label, unit, at least) has a value
in a round's ``checks`` and a limit in :func:`~pipeweld.design.evaluation.design_limits`.
Its margin is the factor by which the value clears the limit:

* ``value / limit`` for a criterion that must be at least its limit: the least motor
  safety factor (pull-out and holding torque over the motor torque, over speed and poses)
  over ``motors.safety_factor``; the least gearbox rating over its load (rated over RMS
  and repeated peak over peak output torque, over q2..q6) over 1; the least von Mises
  safety factor of links 2..6 over ``structure.target_factor``; the least Euler or
  lateral-torsional buckling factor over ``structure.buckling_factor``;
* ``limit / value`` for one that must be at most its limit: the largest load-to-rotor
  inertia ratio under ``motors.inertia_ratio_limit``, the varying tip deflection normal
  to the pipe under ``structure.deflection_fraction`` x ``weld.standoff``.

The least margin is the smallest of these [-]: at least 1 when every check passes, and
the criterion that gives it is the binding check. A criterion without a finite margin
(no gearbox, a zero deflection) does not take part.

**Price** (:func:`design_price`): the sum of the list prices of the bill of materials
(:func:`~pipeweld.design.bom.bom_lines`) in USD, the profiles' EUR converted at
:data:`USD_PER_EUR`; None when a part has no list price. It is *estimated* when a
part's price is flagged as an estimate or converted (the catalogues' prices all are).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from pipeweld.config.job_config import Config
from pipeweld.design.bom import bom_lines
from pipeweld.design.design_report import CRITERIA

__all__ = [
    "USD_PER_EUR",
    "DesignPrice",
    "LeastMargin",
    "design_price",
    "least_margin",
]

#: The exchange rate the profiles' EUR prices are converted at [USD/EUR]: an assumed
#: round rate (not a quote), so a converted price is flagged as an estimate.
USD_PER_EUR = 1.1


@dataclass(frozen=True)
class LeastMargin:
    """The least safety margin of a design and the check that gives it.

    Attributes:
        value: the least margin [-] (>= 1 when every check passes; finite, > 0).
        check: the criterion's key, e.g. ``gearbox_factor`` (a key of the report's
            ``CRITERIA``).
    """

    value: float
    check: str

    def __post_init__(self) -> None:
        if not (math.isfinite(self.value) and self.value > 0.0):
            raise ValueError(f"a least margin is finite and > 0, got {self.value!r}")


@dataclass(frozen=True)
class DesignPrice:
    """The list price of a design's parts.

    Attributes:
        usd: the sum of the parts' list prices [USD] (finite, >= 0).
        estimated: a part's price is flagged as an estimate, or converted from EUR.
    """

    usd: float
    estimated: bool

    def __post_init__(self) -> None:
        if not (math.isfinite(self.usd) and self.usd >= 0.0):
            raise ValueError(f"a price is finite and >= 0, got {self.usd!r}")


def _margin(value: float, limit: float, at_least: bool) -> float:
    """``value / limit`` (at least) or ``limit / value`` (at most); inf when undefined."""
    num, den = (value, limit) if at_least else (limit, value)
    if not (math.isfinite(num) and math.isfinite(den)) or den <= 0.0:
        return math.inf
    return num / den


def least_margin(checks: Mapping[str, float | None],
                 limits: Mapping[str, float]) -> LeastMargin | None:
    """The least safety margin of a round's ``checks`` against ``limits`` (module doc).

    Args:
        checks: criterion key -> value (a round's ``checks``; None or missing: not
            computed, left out).
        limits: criterion key -> limit (:func:`~pipeweld.design.evaluation.design_limits`).

    Returns:
        The least margin and its criterion (the first of ``CRITERIA`` on a tie); None
        when no criterion has a finite margin > 0.
    """
    best: LeastMargin | None = None
    for key, _label, _unit, at_least in CRITERIA:
        value = checks.get(key)
        if value is None or key not in limits:
            continue
        m = _margin(float(value), float(limits[key]), at_least)
        if math.isfinite(m) and m > 0.0 and (best is None or m < best.value):
            best = LeastMargin(m, key)
    return best


def design_price(cfg: Config) -> DesignPrice | None:
    """The list price of the parts ``cfg`` mounts (module doc); None when one is unpriced."""
    total, estimated = 0.0, False
    for line in bom_lines(cfg):
        price = line.total_price
        if price is None:
            return None
        rate = 1.0 if line.currency == "USD" else USD_PER_EUR
        if line.currency not in ("USD", "EUR"):
            raise ValueError(f"{line.part}: price in {line.currency!r}, not USD or EUR")
        total += rate * price
        estimated = estimated or "price" in line.estimates or rate != 1.0
    return DesignPrice(total, estimated)
