"""What a weld requirement is: the base class, and the poses each stage hands it.

A requirement (reach, the elbow singularity, a clearance, the winding, the joint limits,
the joint rate) is one class in a module of its own under
:mod:`pipeweld.planning.requirements`. It reads its config keys once
(:meth:`Requirement.from_config`) and names its thresholds; every stage of the planner
and every check after it asks each requirement of the set
(:class:`pipeweld.planning.requirements.requirement_set.RequirementSet`) for its part,
in the set's order, and only gathers the answers:

* the search's nodes: :meth:`Requirement.node_pass` (the constraint a refusal names) and
  :meth:`Requirement.node_slack` (the clearance less the margin, for the penalties);
* the margins of the pairs of bodies: :meth:`Requirement.pair_margin`;
* the smoother's hinge terms: :meth:`Requirement.hinges`;
* the path check, the cycle's check and the trajectory's reasons:
  :meth:`Requirement.path_checks`, :meth:`Requirement.cycle_checks`,
  :meth:`Requirement.sampled_margin`.

The default of each is "takes no part". The inputs are batches of poses as the stage
has evaluated them (numpy arrays over the samples or nodes), so that a requirement's
margin is one vectorised expression wherever it is used.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.geometry.clearance import ChainClearance

Array = NDArray[np.float64]
Mask = NDArray[np.bool_]

#: The smoother's residual groups, in the order its residual vector holds them.
FAST, SOFT, HARD, SINGULAR, WINDING = 1, 2, 3, 4, 5


@dataclass(frozen=True)
class NodeMeasures:
    """What the search measures at its nodes (:func:`pipeweld.planning.nodes.evaluate_nodes`).

    Attributes:
        reach: True where joint 6 is within reach of links 4 and 5.
        elbow_sine: sin(theta5).
        pipe: smallest surface distance of links 2..5 to the pipe [m].
        floor: lowest point of the arm above the floor [m].
        pair_slack: smallest distance less margin over the in-plane pairs [m] (+inf: none).
    """

    reach: Mask
    elbow_sine: Array
    pipe: Array
    floor: Array
    pair_slack: Array


@dataclass(frozen=True)
class HingeSample:
    """The smoother's samples of a candidate path, and the hinges' weights.

    Attributes:
        joint_rate: (N, 5) dq/dphi of joints 2..6 (non-finite rates replaced) [rad/rad].
        elbow_sine: (N,) sin(theta5).
        reach: (N,) True where the closed form has a solution.
        clearance: the clearances at the samples.
        winding_error: (N,) winding angle less the path's [rad].
        stiffness: weight of the hard hinges.
        headroom: fraction inside the limits from which the hard hinges act.
        clearance_target: clearance below which the soft barrier acts [m]; None: none.
    """

    joint_rate: Array
    elbow_sine: Array
    reach: Mask
    clearance: ChainClearance
    winding_error: Array
    stiffness: float
    headroom: float
    clearance_target: float | None


@dataclass(frozen=True)
class Hinge:
    """One block of the smoother's residuals.

    Attributes:
        group: where the block goes in the residual vector (:data:`FAST` .. :data:`WINDING`).
        values: (N,) or (N, k) residuals, zero where the requirement is met.
    """

    group: int
    values: Array


@dataclass(frozen=True)
class PathSample:
    """A smooth joint path on the path check's fine grid.

    Attributes:
        q: (N, 6) joint coordinates.
        tip_error: (N,) tip position error by forward kinematics [m].
        tool_error: (N,) tool-direction error by forward kinematics [rad].
        elbow_sine: (N,) sin(theta5).
        clearance: the clearances.
        winding_error: (N,) winding angle less the path's [rad].
        joint_rate: (N,) largest |dq/dphi| of joints 2..6 to the next sample (0 at the last).
    """

    q: Array
    tip_error: Array
    tool_error: Array
    elbow_sine: Array
    clearance: ChainClearance
    winding_error: Array
    joint_rate: Array


@dataclass(frozen=True)
class CycleSample:
    """A phase of the cycle, densely sampled.

    Attributes:
        q: (N, 6) joint coordinates.
        clearance: the clearances.
        torch: (N,) least surface distance of the electrode, torch and link 6 to the pipe [m].
    """

    q: Array
    clearance: ChainClearance
    torch: Array


@dataclass(frozen=True)
class Check:
    """A requirement's verdict on a batch of samples.

    Attributes:
        reason: what fails, for a person.
        value: (N,) the quantity checked.
        ok: (N,) True where it is met.
        valid: the valid range, for a person.
    """

    reason: str
    value: Array
    ok: Mask
    valid: str


@dataclass(frozen=True)
class SampledClearance:
    """The clearances a timed trajectory holds (None: not computed), each (N,) [m]."""

    pipe: Array
    floor: Array | None
    plinth: Array | None
    pair_slack: Array | None


@dataclass(frozen=True)
class SampledMargin:
    """A margin to check on a trajectory's samples (summary.json's ``reasons``).

    Attributes:
        check: the reason's ``check`` (e.g. ``pipe_clearance``).
        subject: what keeps the margin.
        values: (N,) the clearances [m].
        margin: the least allowed value [m].
        source: the config key(s) of the margin.
    """

    check: str
    subject: str
    values: Array
    margin: float
    source: str


def at_least(reason: str, value: Array, least: float, valid: str) -> Check:
    """The check ``value >= least`` (a NaN fails it)."""
    return Check(reason, value, value >= least, valid)


def keeps_margin(reason: str, clearance: Array, margin: float, key: str) -> Check:
    """The check ``clearance >= margin`` [m], its valid range naming the config ``key``."""
    return at_least(reason, clearance, margin, f">= {key} {margin:g} m")


class Requirement:
    """One requirement of a weld; the subclasses say which stages they take part in.

    Attributes:
        name: the requirement's name, as a refusal names it (``pipe``, ``joint rate``).
        keys: the config keys it reads.
        explanation: what a failure means, for the diagnosis report; None: not named there.
        decides_nodes: True when it is one of the search nodes' constraints.
    """

    name: ClassVar[str]
    keys: ClassVar[tuple[str, ...]]
    explanation: ClassVar[str | None] = None
    decides_nodes: ClassVar[bool] = False

    @classmethod
    def from_config(cls, cfg: Config) -> Requirement:
        """The requirement with its thresholds from ``cfg``."""
        raise NotImplementedError

    def node_pass(self, m: NodeMeasures) -> Mask | None:
        """Where the search's nodes meet it; None: not a node constraint."""
        return None

    def node_slack(self, m: NodeMeasures) -> Array | None:
        """The nodes' clearance less its margin [m]; None: not a clearance."""
        return None

    def pair_margin(self, a: str, b: str) -> tuple[float, str] | None:
        """Surface margin [m] of bodies ``a``, ``b`` and its key; None: not this one's pair."""
        return None

    def hinges(self, h: HingeSample) -> list[Hinge]:
        """Its terms of the smoother's residuals."""
        return []

    def path_checks(self, p: PathSample) -> list[Check]:
        """Its checks of a smooth joint path."""
        return []

    def cycle_checks(self, c: CycleSample) -> list[Check]:
        """Its checks of a cycle phase."""
        return []

    def sampled_margin(self, s: SampledClearance) -> SampledMargin | None:
        """Its margin on a timed trajectory's samples; None: not checked there."""
        return None


def clearance_hinges(value: Array, margin: float, h: HingeSample, soft: bool) -> list[Hinge]:
    """The smoother's terms of a clearance ``value`` (N,) [m] that must keep ``margin`` [m].

    The hard hinge acts from ``margin + 0.2 m * headroom``, weighted ten times the
    stiffness (safety first); with ``soft`` and a clearance target, the soft barrier acts
    below the target, relative to it.
    """
    out = []
    target = h.clearance_target
    if soft and target is not None:
        out.append(Hinge(SOFT, np.maximum(target - value, 0.0) / target))
    hard = np.maximum(margin + 0.2 * h.headroom - value, 0.0) * (10.0 * h.stiffness)
    out.append(Hinge(HARD, hard))
    return out
