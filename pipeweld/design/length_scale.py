"""The link-length search of ``pipeweld design --scale-lengths``.

The paper's links give 13.8 m of arm for a 1 m pipe; an arm that long may not be
buildable (its own weight bends it more than the standoff allows). The search
scales L2..L6 by one factor ``s``, keeping the paper's ratios, and runs the whole
sizing loop (:func:`pipeweld.design.fixed_point.run_fixed_point`) at each trial
factor, to find the smallest factor whose design works.

**Why the smallest.** A shorter arm has lighter links, smaller moments about every
joint and much smaller deflections (a cantilever's tip deflection under its own
weight grows as L^4), so the lightest working arm is the shortest one that still
welds the seam. Below some factor the arm no longer reaches around the pipe from
the plinth; the planner refuses it. The search therefore looks for the lower edge
of the working factors:

1. ``s_reach = (pipe.distance + seam radius) / sum(L2..L6)``: below it the tip
   cannot reach the far side of the seam (a necessary condition, not sufficient).
2. A scan upward from ``max(s_reach, lo)`` to ``hi`` of ``design.length_scale_range``
   in geometric steps finds the first working factor.
3. Bisection between it and the last failing factor below it narrows the edge to
   ``design.scale_tolerance``.

It assumes the working factors form one interval near their lower edge (true when
reach is what fails below and loads and deflections grow with the length above);
every trial is reported, so a user can see when that does not hold.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from pipeweld.config.job_config import Config
from pipeweld.design.evaluation import Binding
from pipeweld.design.fixed_point import DesignOutcome
from pipeweld.exceptions import ConfigError

#: Trial factors of the upward scan, before the bisection.
SCAN_POINTS = 6

RunDesign = Callable[[Config], DesignOutcome]


@dataclass(frozen=True)
class ScaleTrial:
    """The design loop at one length factor.

    Attributes:
        scale: the factor on L2..L6 [-].
        cfg: the configuration with the scaled lengths (no parts mounted yet).
        outcome: the loop's outcome.
    """

    scale: float
    cfg: Config
    outcome: DesignOutcome


@dataclass(frozen=True)
class LengthSearch:
    """Every trial of the search and the one it picks.

    Attributes:
        trials: in the order they ran.
        reach_scale: the reach bound ``s_reach`` [-].
        best: the smallest working factor's trial, or None when none works.
    """

    trials: tuple[ScaleTrial, ...]
    reach_scale: float
    best: ScaleTrial | None

    @property
    def nearest(self) -> ScaleTrial:
        """The trial to report when none works: the one whose binding is least off."""
        def off(t: ScaleTrial) -> tuple[bool, float]:
            s = t.outcome.binding.shortfall if t.outcome.binding is not None else None
            return (not t.outcome.rounds, math.inf if s is None else s)
        return min(self.trials, key=off)


def refused_outcome(cfg: Config, exc: ConfigError) -> DesignOutcome:
    """The outcome of a length factor whose configuration is not valid (no round runs)."""
    binding = Binding("scaled configuration", None, None, "", True, str(exc))
    return DesignOutcome((), False, binding)


def scaled_config(cfg: Config, scale: float) -> Config:
    """``cfg`` with L2..L6 multiplied by ``scale``."""
    return cfg.replace(**{"robot.link_lengths": [scale * v for v in cfg.robot.link_lengths]})


def reach_scale(cfg: Config) -> float:
    """The factor below which the tip cannot reach the seam's far side [-]."""
    return (cfg.pipe.distance + cfg.seam_radius) / sum(cfg.robot.link_lengths)


def scan_factors(lo: float, hi: float, points: int = SCAN_POINTS) -> list[float]:
    """``points`` factors from ``lo`` to ``hi``, log-spaced (``[hi]`` when lo >= hi)."""
    if lo >= hi:
        return [hi]
    return [lo * (hi / lo) ** (i / (points - 1)) for i in range(points)]


def search_lengths(cfg: Config, run_design: RunDesign,
                   on_trial: Callable[[ScaleTrial], None] | None = None) -> LengthSearch:
    """Find the smallest factor on L2..L6 whose design works (see the module doc).

    Args:
        cfg: the configuration (its link lengths are the factor 1).
        run_design: runs the sizing loop on a configuration.
        on_trial: called after each trial (progress output).
    """
    lo, hi = cfg.design.length_scale_range
    s_reach = reach_scale(cfg)
    trials: list[ScaleTrial] = []

    def trial(scale: float) -> ScaleTrial:
        try:
            scaled = scaled_config(cfg, scale)
        except ConfigError as exc:  # e.g. the torch no longer fits on link 6
            done = ScaleTrial(scale, cfg, refused_outcome(cfg, exc))
        else:
            done = ScaleTrial(scale, scaled, run_design(scaled))
        trials.append(done)
        if on_trial is not None:
            on_trial(done)
        return done

    failing = None
    best = None
    for scale in scan_factors(max(lo, s_reach), hi):
        t = trial(scale)
        if t.outcome.feasible:
            best = t
            break
        failing = scale
    if best is not None and failing is not None:
        low, high = failing, best.scale
        while high - low > cfg.design.scale_tolerance:
            t = trial(0.5 * (low + high))
            if t.outcome.feasible:
                best, high = t, t.scale
            else:
                low = t.scale
    return LengthSearch(tuple(trials), s_reach, best)
