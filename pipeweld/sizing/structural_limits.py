"""The structural criteria of links 2..6, their thresholds named once, and their margins.

Three criteria hold a design of the links (each a key of design.json's ``checks``):

* ``link_factor``, strength: each link's von Mises safety factor, strength / peak von
  Mises stress (:func:`pipeweld.sizing.out_of_plane.combined_stress`), at least
  ``structure.target_factor``;
* ``buckling_factor``, stability: each link's lateral-torsional and Euler buckling
  factors (:func:`pipeweld.sizing.section_sizing.buckling_factors`), at least
  ``structure.buckling_factor``;
* ``varying_deflection``: the range (max - min) over the motion of the tip deflection
  normal to the pipe, at most ``structure.deflection_fraction`` x ``weld.standoff``.

The structural check also holds the peak tip deflection to ``structure.deflection_limit``
(0: ``weld.standoff``), and says a link breaks or buckles when its factor is below
:data:`BREAKING_FACTOR`. :class:`StructuralLimits` is built from the Config once
(:meth:`StructuralLimits.from_config`); :func:`link_factors` evaluates what the links
achieve (:class:`LinkFactors`); the limits turn those into margins and
:class:`Shortfall` s. The structural check (:mod:`pipeweld.sizing.structure`), the
profile choice (:mod:`pipeweld.sizing.profile_selection`) and the design
(:mod:`pipeweld.design.evaluation`) all use them. SI units.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.sizing.link_loads import LinkLoads
from pipeweld.sizing.out_of_plane import SectionStresses
from pipeweld.sizing.section_sizing import buckling_factors

Array = NDArray[np.float64]

STRENGTH = "link_factor"
BUCKLING = "buckling_factor"
VARYING_DEFLECTION = "varying_deflection"
#: The criteria, in the order of design.json's ``checks`` and ``limits``.
CRITERIA = (STRENGTH, BUCKLING, VARYING_DEFLECTION)
#: A safety or buckling factor below this: the link breaks or buckles [-].
BREAKING_FACTOR = 1.0

_LINK_NAMES = {STRENGTH: "safety factor", BUCKLING: "buckling factor"}
_ARM_NAMES = {STRENGTH: "least link safety factor (von Mises)",
              BUCKLING: "least buckling factor",
              VARYING_DEFLECTION: "varying tip deflection normal to the pipe"}


@dataclass(frozen=True)
class LinkFactors:
    """What links 2..6 achieve against the criteria over a motion.

    Attributes:
        von_mises: (5,) strength / peak von Mises stress of each link [-].
        lateral_buckling: (5,) lateral-torsional buckling moment / peak |M| [-].
        euler_buckling: (5,) Euler load / peak axial compression [-] (inf: never compressed).
        varying_deflection: max - min of the tip deflection normal to the pipe [m].
    """

    von_mises: Array
    lateral_buckling: Array
    euler_buckling: Array
    varying_deflection: float

    @property
    def buckling(self) -> Array:
        """(5,) the lesser buckling factor of each link [-]."""
        return np.minimum(self.lateral_buckling, self.euler_buckling)

    @property
    def least_von_mises(self) -> float:
        """The least von Mises safety factor over links 2..6 [-]."""
        return float(np.min(self.von_mises))

    @property
    def least_buckling(self) -> float:
        """The least lateral-torsional or Euler buckling factor over links 2..6 [-]."""
        return float(min(np.min(self.lateral_buckling), np.min(self.euler_buckling)))

    def values(self) -> dict[str, float]:
        """The value of each criterion of :data:`CRITERIA` for the whole arm."""
        return {STRENGTH: self.least_von_mises, BUCKLING: self.least_buckling,
                VARYING_DEFLECTION: float(self.varying_deflection)}


def varying_deflection(normal_deflection: Array) -> float:
    """The range, max - min, of the (N,) tip deflection normal to the pipe [m] (0: no samples)."""
    return float(np.ptp(normal_deflection)) if len(normal_deflection) else 0.0


def link_factors(loads: LinkLoads, stresses: SectionStresses, lengths: Array,
                 normal_deflection: Array) -> LinkFactors:
    """Evaluate the criteria on the loads of a motion.

    Args:
        loads: the section loads of links 2..6 (their sections give strength and rigidities).
        stresses: :func:`pipeweld.sizing.out_of_plane.combined_stress` of ``loads``.
        lengths: (5,) L2..L6 [m].
        normal_deflection: (N,) tip deflection along the pipe's outward normal [m]
            (:func:`pipeweld.sizing.structure.tip_normal_deflection`).

    Returns:
        The factors the links achieve.
    """
    vm = loads.sections.strength / stresses.von_mises.max(axis=(0, 2))
    lateral, euler = buckling_factors(loads, lengths)
    return LinkFactors(von_mises=vm, lateral_buckling=lateral, euler_buckling=euler,
                       varying_deflection=varying_deflection(normal_deflection))


@dataclass(frozen=True)
class Shortfall:
    """A criterion that misses its threshold.

    Attributes:
        criterion: one of :data:`CRITERIA`.
        achieved: the value reached [-, or m for the deflection].
        required: the threshold.
        link: the link (2..6) whose own factor misses, or None for the whole arm.
    """

    criterion: str
    achieved: float
    required: float
    link: int | None = None

    @property
    def constraint(self) -> str:
        """What misses, e.g. ``"link3 buckling factor"``."""
        if self.link is not None:
            return f"link{self.link} {_LINK_NAMES[self.criterion]}"
        return _ARM_NAMES[self.criterion]

    @property
    def at_least(self) -> bool:
        """True when ``achieved`` must be >= ``required`` (the factors), False when <=."""
        return self.criterion != VARYING_DEFLECTION

    @property
    def unit(self) -> str:
        """The unit of ``achieved`` and ``required``."""
        return "m" if self.criterion == VARYING_DEFLECTION else "-"


@dataclass(frozen=True)
class StructuralLimits:
    """The thresholds of the structural criteria (see the module docstring).

    Attributes:
        strength_factor: least von Mises safety factor (``structure.target_factor``) [-].
        buckling_factor: least buckling factor (``structure.buckling_factor``) [-].
        varying_deflection: largest range of the tip deflection normal to the pipe,
            ``structure.deflection_fraction`` x ``weld.standoff`` [m].
        tip_deflection: largest tip deflection of the structural check,
            ``structure.deflection_limit`` (0: ``weld.standoff``) [m].
    """

    strength_factor: float
    buckling_factor: float
    varying_deflection: float
    tip_deflection: float

    @classmethod
    def from_config(cls, cfg: Config) -> StructuralLimits:
        """The limits of ``cfg`` (its ``structure`` section and ``weld.standoff``)."""
        s = cfg.structure
        return cls(strength_factor=s.target_factor, buckling_factor=s.buckling_factor,
                   varying_deflection=s.deflection_fraction * cfg.weld.standoff,
                   tip_deflection=s.deflection_limit or cfg.weld.standoff)

    def thresholds(self) -> dict[str, float]:
        """The threshold of each criterion of :data:`CRITERIA`."""
        return {STRENGTH: self.strength_factor, BUCKLING: self.buckling_factor,
                VARYING_DEFLECTION: self.varying_deflection}

    def link_margins(self, factors: LinkFactors) -> Array:
        """(5,) each link's least margin, factor / its threshold, of strength and buckling.

        At least 1: the link holds both.
        """
        return np.minimum(factors.von_mises / self.strength_factor,
                          factors.buckling / self.buckling_factor)

    def link_shortfall(self, factors: LinkFactors, j: int) -> Shortfall | None:
        """The criterion link ``j + 2`` misses by the larger factor (None: it holds both)."""
        vm, buckling = factors.von_mises[j], factors.buckling[j]
        strength = vm / self.strength_factor
        stability = buckling / self.buckling_factor
        if min(strength, stability) >= 1.0:
            return None
        if strength <= stability:
            return Shortfall(STRENGTH, float(vm), self.strength_factor, j + 2)
        return Shortfall(BUCKLING, float(buckling), self.buckling_factor, j + 2)

    def holds_deflection(self, varying: float) -> bool:
        """True when the varying normal tip deflection ``varying`` [m] is within its limit."""
        return varying <= self.varying_deflection

    def deflection_shortfall(self, varying: float) -> Shortfall | None:
        """The varying deflection's shortfall (None: within its limit)."""
        if self.holds_deflection(varying):
            return None
        return Shortfall(VARYING_DEFLECTION, float(varying), self.varying_deflection)

    def shortfalls(self, factors: LinkFactors) -> list[Shortfall]:
        """The criteria the whole arm misses, in the order of :data:`CRITERIA`."""
        values, out = factors.values(), []
        for criterion, required in self.thresholds().items():
            achieved = values[criterion]
            misses = (achieved > required if criterion == VARYING_DEFLECTION
                      else achieved < required)
            if misses:
                out.append(Shortfall(criterion, achieved, required))
        return out
