"""One candidate of ``pipeweld design --optimize``: the screen, then the sizing loop.

:func:`evaluate_candidate` runs on a Dask worker. It builds the candidate's configuration
(:func:`~pipeweld.design.search_space.candidate_config`), screens it
(:func:`~pipeweld.design.screen.screen`, microseconds) and, when it passes, runs the whole
fixed-point loop (:func:`~pipeweld.design.design_job.design_loop`), which picks the parts.

**Constraint values** (Optuna's: feasible when every one is <= 0), two per candidate:

1. ``reach``: the screen's miss [m] (0 when the screen passes);
2. ``excess``: ``log(shortfall)`` of the loop's :class:`~pipeweld.design.evaluation.Binding`
   (0 when the design works; at least :data:`LEAST_EXCESS` when it fails, and
   :data:`UNKNOWN_EXCESS` when the binding has no number: no path, no convergence, an
   invalid configuration, a screened-out candidate).

so a candidate that misses the seam by less, or whose binding constraint is off by a
smaller factor, counts as nearer feasible. The objective is the moving mass [kg] of the
loop's last round (the parts mounted); without one, the bare arm's mass.
:func:`with_merit` adds a working design's price [USD] (``design.objective: pareto``'s
second objective) and the last round's least safety margin (:mod:`pipeweld.design.merit`).
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass

from pipeweld.config.job_config import Config
from pipeweld.design.design_job import design_loop
from pipeweld.design.evaluation import design_limits
from pipeweld.design.fixed_point import DesignOutcome
from pipeweld.design.merit import design_price, least_margin
from pipeweld.design.screen import ScreenVerdict, screen
from pipeweld.design.search_space import Variables, candidate_config
from pipeweld.exceptions import ConfigError
from pipeweld.robot.mass_properties import mass_properties

__all__ = [
    "LEAST_EXCESS",
    "UNKNOWN_EXCESS",
    "CandidateResult",
    "CandidateTask",
    "evaluate_candidate",
    "light_outcome",
    "with_merit",
]

#: The excess of a binding without a number (no path, no convergence, screened out):
#: log(22000), beyond any sized design's, so that an arm that was planned and sized ranks
#: nearer feasible than one that was not (the paper's arm at full length is off by ~280x).
UNKNOWN_EXCESS = 10.0
#: The least excess of a failing design (its shortfall rounds to 1).
LEAST_EXCESS = 1e-6


@dataclass(frozen=True)
class CandidateTask:
    """What a worker needs to evaluate one candidate.

    Attributes:
        number: the trial's number (0, 1, ...).
        cfg: the configuration the search starts from.
        variables: the candidate's variables.
    """

    number: int
    cfg: Config
    variables: Variables


@dataclass(frozen=True)
class CandidateResult:
    """One candidate's verdict (history.csv's row).

    Attributes:
        number: the trial's number.
        variables: the candidate's variables.
        screen: the screen's verdict (None when its configuration is invalid).
        feasible: the loop converged and every check passed.
        moving_mass: the last round's moving mass [kg] (None when nothing was planned).
        bare_mass: the arm's mass without parts [kg] (None when invalid).
        binding: the binding constraint's message ("" when feasible).
        shortfall: its factor (>= 1; None without a number or when feasible).
        seconds: wall time of the evaluation [s].
        outcome: the loop's outcome without models and trajectories (None when the
            candidate was not planned).
        price: the working design's parts' list price [USD]
            (:func:`~pipeweld.design.merit.design_price`; None when it fails or a part
            has no list price).
        price_estimated: that price holds an estimate (or a converted EUR price).
        least_margin: the last round's least safety margin [-]
            (:func:`~pipeweld.design.merit.least_margin`; None when not sized).
        margin_check: the criterion that gives it, e.g. ``motor_factor`` ("" when none).
    """

    number: int
    variables: Variables
    screen: ScreenVerdict | None
    feasible: bool
    moving_mass: float | None
    bare_mass: float | None
    binding: str
    shortfall: float | None
    seconds: float
    outcome: DesignOutcome | None = None
    price: float | None = None
    price_estimated: bool = False
    least_margin: float | None = None
    margin_check: str = ""

    @property
    def constraints(self) -> tuple[float, float]:
        """(reach [m], excess [-]), each <= 0 when satisfied (see the module doc)."""
        reach = 0.0 if self.screen is None else self.screen.miss
        if self.feasible:
            return (reach, 0.0)
        s = self.shortfall
        excess = UNKNOWN_EXCESS if s is None or not math.isfinite(s) else math.log(s)
        return (reach, max(excess, LEAST_EXCESS))

    @property
    def objective(self) -> float:
        """The moving mass [kg]; the bare arm's when nothing was planned; inf when invalid."""
        for mass in (self.moving_mass, self.bare_mass):
            if mass is not None:
                return mass
        return math.inf

    @property
    def verdict(self) -> str:
        """``works``, ``fails``, ``screened: <condition>`` or ``invalid``."""
        if self.screen is None:
            return "invalid"
        if not self.screen.passed:
            return f"screened: {self.screen.condition}"
        return "works" if self.feasible else "fails"


def light_outcome(outcome: DesignOutcome) -> DesignOutcome:
    """``outcome`` without its rounds' models and trajectories (small to send back)."""
    rounds = tuple(r if r.evaluation is None else dataclasses.replace(
        r, evaluation=dataclasses.replace(r.evaluation, trajectory=None, model=None))
        for r in outcome.rounds)
    return dataclasses.replace(outcome, rounds=rounds)


def evaluate_candidate(task: CandidateTask) -> CandidateResult:
    """Screen the candidate of ``task``, then run the sizing loop on it (see the module doc)."""
    start = time.perf_counter()
    v = task.variables
    try:
        cfg = candidate_config(task.cfg, v)
    except ConfigError as exc:
        return CandidateResult(task.number, v, None, False, None, None,
                               f"invalid configuration: {exc}", None,
                               time.perf_counter() - start)
    verdict = screen(cfg)
    bare = float(sum(b.mass for b in mass_properties(cfg).bars))
    if not verdict.passed:
        message = f"pose-free {verdict.condition} limit missed by {verdict.miss:.4g} m"
        return CandidateResult(task.number, v, verdict, False, None, bare, message, None,
                               time.perf_counter() - start)
    outcome = light_outcome(design_loop(cfg))
    ev = outcome.final.evaluation if outcome.rounds else None
    b = outcome.binding
    shortfall = None if b is None or outcome.feasible else b.shortfall
    result = CandidateResult(
        task.number, v, verdict, outcome.feasible, None if ev is None else ev.moving_mass,
        bare, "" if outcome.feasible or b is None else b.message(), shortfall,
        time.perf_counter() - start, outcome)
    return with_merit(result)


def with_merit(result: CandidateResult) -> CandidateResult:
    """``result`` with its price (when it works) and its last round's least margin.

    Both from its outcome (:mod:`pipeweld.design.merit`); unchanged without one.
    """
    outcome = result.outcome
    ev = None if outcome is None or not outcome.rounds else outcome.final.evaluation
    if outcome is None or ev is None:
        return result
    margin = least_margin(ev.checks, design_limits(outcome.final.cfg))
    price = design_price(outcome.final.cfg) if result.feasible else None
    return dataclasses.replace(
        result, price=None if price is None else price.usd,
        price_estimated=price is not None and price.estimated,
        least_margin=None if margin is None else margin.value,
        margin_check="" if margin is None else margin.check)
