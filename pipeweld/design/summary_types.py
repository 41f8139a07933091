"""The keys of design.json, as types mypy checks at every read.

:class:`DesignSummary` is the document (:func:`pipeweld.design.design_job.design_summary`
builds it; :mod:`pipeweld.design.design_report` renders design_report.md from it, so that
every number of the report is the number of the JSON). The two columns of the report are
:class:`ConfiguredColumn` (the arm as configured, round 1) and :class:`DesignColumn` (the
last round), each round is a :class:`RoundSummary`, each trial of the length search a
:class:`TrialSummary`. SI units throughout (m, kg, N, N·m, s).
"""

from __future__ import annotations

from typing import TypedDict

__all__ = [
    "BindingSummary",
    "ConfiguredColumn",
    "DesignColumn",
    "DesignSummary",
    "OptimizationSummary",
    "ParetoMemberSummary",
    "ParetoSummary",
    "PartsSummary",
    "RoundSummary",
    "TrialSummary",
    "WeldCheckSummary",
]


class BindingSummary(TypedDict):
    """The constraint that binds a round: what it achieved against what it needs.

    ``shortfall`` is the relative miss (None when the constraint holds or is unbounded);
    ``at_least`` tells whether the achieved value must be >= the required one.
    """

    constraint: str
    achieved: float | None
    required: float | None
    unit: str
    at_least: bool
    shortfall: float | None
    detail: str
    message: str


class PartsSummary(TypedDict):
    """Catalogue names of the parts of a round: an actuator per joint, a profile per link."""

    actuators: list[str]
    profiles: list[str]


class _ConfiguredColumnFirst(TypedDict):
    """The keys every configured column has (all required)."""

    link_lengths: list[float]
    sections: str
    actuators: list[str]
    moving_mass: float | None
    peak_efforts: list[float] | None
    checks: dict[str, float | None]


class ConfiguredColumn(_ConfiguredColumnFirst, total=False):
    """The configured arm's column: its lengths [m], sections, actuators and checks.

    ``moving_mass`` [kg] and ``peak_efforts`` (q1 [N], q2..q6 [N·m]) are None when its
    round found no path; ``checks`` holds the weld job's criteria of it (None: not
    finite), ``motors`` the motors the weld job would pick.
    """

    motors: list[str | None]


class DesignColumn(TypedDict):
    """The design's column: the last round's lengths [m], parts, masses [kg] and checks."""

    link_lengths: list[float]
    profiles: list[str]
    actuators: list[str]
    moving_mass: float | None
    parts_mass: float | None
    peak_efforts: list[float] | None
    checks: dict[str, float | None]


class RoundSummary(TypedDict):
    """One round of the sizing loop: the parts mounted, the parts picked, its checks.

    The evaluation's keys (``moving_mass`` [kg], ``peak_efforts``, ``checks``, ``ok``,
    ``binding``) are None when the round found no weld path (``refusal`` says why).
    """

    index: int
    seconds: float
    mounted: PartsSummary | None
    picked: PartsSummary | None
    moving_mass: float | None
    peak_efforts: list[float] | None
    checks: dict[str, float | None] | None
    ok: bool | None
    binding: BindingSummary | None
    failures: list[str]
    refusal: str | None
    changed: str
    checked: bool


class TrialSummary(TypedDict):
    """One trial of the length search: its factor, arm length [m], rounds and verdict."""

    scale: float
    arm_length: float
    rounds: int
    feasible: bool
    seconds: float
    binding: str | None


class WeldCheckSummary(TypedDict):
    """The weld job on the returned design: its verdict, and its refusal line or why not run.

    ``feasible`` is the weld job's: the path's joint limits, clearances and collisions.
    """

    feasible: bool
    reason: str


class ParetoMemberSummary(TypedDict):
    """One design on the Pareto front: its trial, mass [kg], price [USD], least margin [-].

    ``least_margin`` is None when the design has none; ``margin_check`` names the
    criterion that gives it ("" when none); ``variables`` are its distance and L2..L6 [m],
    ``side`` its construction side.
    """

    trial: int
    moving_mass: float
    price: float
    price_estimated: bool
    least_margin: float | None
    margin_check: str
    variables: dict[str, float]
    side: str


class ParetoSummary(TypedDict):
    """The Pareto front over moving mass and price of the working candidates.

    ``priced`` counts the working candidates with a price (the front is of them),
    ``unpriced`` those left out for a part without a list price; ``chosen`` is the
    member with the largest least margin (None when the front is empty);
    ``usd_per_eur`` the rate the profiles' EUR prices were converted at [USD/EUR].
    """

    members: list[ParetoMemberSummary]
    priced: int
    unpriced: int
    chosen: int | None
    usd_per_eur: float


class OptimizationSummary(TypedDict):
    """``design --optimize``: the search's ranges [m] and sides, budget and what it found.

    ``planned`` counts the candidates that passed the screen (the loop ran on them; its
    planner may still refuse). ``best`` is the trial number of the lightest working
    candidate (None when none works), ``nearest`` the trial reported instead;
    ``lighter_failures`` counts, per binding constraint, the candidates lighter than the
    returned one that failed; ``weld_check`` is the weld job's verdict on the returned
    design. ``objective`` is ``design.objective``; ``pareto`` the front over mass and
    price (with ``design.objective: pareto``, ``best`` is its chosen member when there is
    one).
    """

    objective: str
    trials: int
    batch: int
    seed: int
    workers: int
    seconds: float
    ranges: dict[str, list[float]]
    sides: list[str]
    screened_out: int
    planned: int
    feasible: int
    best: int | None
    nearest: int
    variables: dict[str, float]
    side: str
    moving_mass: float | None
    binding: str
    lighter_failures: dict[str, int]
    weld_check: WeldCheckSummary
    pareto: ParetoSummary


class _DesignSummaryFirst(TypedDict):
    """The keys every design.json has (all required)."""

    config_name: str
    feasible: bool
    path_found: bool
    converged: bool
    binding: BindingSummary | None
    objective: str
    seconds: float
    limits: dict[str, float]
    configured: ConfiguredColumn
    design: DesignColumn
    rounds: list[RoundSummary]
    length_scale: float | None
    reach_scale: float | None
    length_search: list[TrialSummary] | None


class DesignSummary(_DesignSummaryFirst, total=False):
    """design.json: the verdict, the limits, the two columns, every round and trial.

    ``path_found`` is false when no round found a weld path; ``length_scale`` is the
    factor of the design's lengths (1 without the length search) and ``reach_scale``
    the search's reach bound; ``limits`` holds each criterion's limit; ``optimization``
    is there only with ``design --optimize``.
    """

    optimization: OptimizationSummary
