"""The weld's requirements as one set, in the order every stage reports them.

:data:`REGISTRY` lists the requirement classes; :func:`requirement_set` builds each from
a configuration. The stages iterate over the set and only gather what each requirement
answers (:mod:`.requirement`): the node constraints, the pairs' margins, the smoother's
hinges, the path, cycle and trajectory checks. Adding a requirement is adding its class
in a module of its own and listing it here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TypeVar

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.geometry.clearance import ObstacleModel, obstacle_model
from pipeweld.planning.requirements.body_pairs import BodyPairs
from pipeweld.planning.requirements.column_clearance import ColumnClearance
from pipeweld.planning.requirements.floor_clearance import FloorClearance
from pipeweld.planning.requirements.joint_limits import JointLimits
from pipeweld.planning.requirements.joint_rate import JointRate
from pipeweld.planning.requirements.pipe_clearance import PipeClearance
from pipeweld.planning.requirements.reach import Reach
from pipeweld.planning.requirements.requirement import (
    SOFT,
    Array,
    Check,
    CycleSample,
    Hinge,
    HingeSample,
    Mask,
    NodeMeasures,
    PathSample,
    Requirement,
    SampledClearance,
    SampledMargin,
)
from pipeweld.planning.requirements.singularity import ElbowSingularity
from pipeweld.planning.requirements.torch_clearance import TorchClearance
from pipeweld.planning.requirements.winding import Winding
from pipeweld.robot.collision_pairs import PairSpec, collision_pairs

R = TypeVar("R", bound=Requirement)

#: The requirement classes, in the order the stages report them (a refusal names the
#: first that fails).
REGISTRY: tuple[type[Requirement], ...] = (
    Reach,
    ElbowSingularity,
    PipeClearance,
    FloorClearance,
    ColumnClearance,
    BodyPairs,
    TorchClearance,
    Winding,
    JointLimits,
    JointRate,
)

#: The search nodes' constraints, in :data:`REGISTRY` order (a refusal names them so).
NODE_CONSTRAINTS = tuple(cls.name for cls in REGISTRY if cls.decides_nodes)


def _pair_margin(requirements: tuple[Requirement, ...], a: str, b: str) -> tuple[float, str]:
    """The largest margin the requirements claim for bodies ``a``, ``b``, and its key(s)."""
    claims = [m for r in requirements if (m := r.pair_margin(a, b)) is not None]
    if not claims:
        raise KeyError(f"no requirement sets the margin of {a} and {b}")
    if len(claims) == 1:
        return claims[0]
    margin = max(m for m, _ in claims)
    return margin, "max(" + ", ".join(s for _, s in claims) + ")"


@dataclass(frozen=True)
class RequirementSet:
    """The requirements of one configuration, and the obstacles with their margins.

    Attributes:
        requirements: one of each :data:`REGISTRY` class, in its order.
        obstacles: the pipe, the floor and the in-plane pairs with their margins.
    """

    requirements: tuple[Requirement, ...]
    obstacles: ObstacleModel

    def of(self, kind: type[R]) -> R:
        """The requirement of class ``kind``."""
        for r in self.requirements:
            if isinstance(r, kind):
                return r
        raise KeyError(kind.__name__)

    def pair_margin(self, a: str, b: str) -> tuple[float, str]:
        """Surface margin [m] of two bodies and its key(s): the largest that any claims.

        Raises:
            KeyError: when no requirement claims the pair.
        """
        return _pair_margin(self.requirements, a, b)

    def node_passes(self, m: NodeMeasures) -> dict[str, Mask]:
        """Constraint name -> where the nodes meet it, in :data:`NODE_CONSTRAINTS` order."""
        out = {}
        for r in self.requirements:
            mask = r.node_pass(m)
            if mask is not None:
                out[r.name] = mask
        return out

    def node_clearance(self, m: NodeMeasures) -> Array:
        """The nodes' smallest clearance less its margin over every obstacle [m]."""
        slacks = [s for r in self.requirements if (s := r.node_slack(m)) is not None]
        least = slacks[0]
        for s in slacks[1:]:
            least = np.minimum(least, s)
        return least

    def hinges(self, h: HingeSample) -> list[Array]:
        """Every requirement's hinge blocks, group by group (set order within a group).

        The soft group holds a zero column when no soft barrier acts.
        """
        blocks: list[Hinge] = [b for r in self.requirements for b in r.hinges(h)]
        if not any(b.group == SOFT for b in blocks):
            blocks.append(Hinge(SOFT, np.zeros((len(h.elbow_sine), 1))))
        return [b.values for b in sorted(blocks, key=lambda b: b.group)]

    def path_checks(self, p: PathSample) -> list[Check]:
        """Every requirement's checks of a smooth joint path, in set order."""
        return [c for r in self.requirements for c in r.path_checks(p)]

    def cycle_checks(self, c: CycleSample) -> list[Check]:
        """Every requirement's checks of a cycle phase, in set order."""
        return [k for r in self.requirements for k in r.cycle_checks(c)]

    def sampled_margins(self, s: SampledClearance) -> list[SampledMargin]:
        """The margins to check on a timed trajectory, in set order."""
        return [m for r in self.requirements if (m := r.sampled_margin(s)) is not None]


def requirement_set(cfg: Config) -> RequirementSet:
    """Every requirement of :data:`REGISTRY` with its thresholds from ``cfg``."""
    reqs = tuple(cls.from_config(cfg) for cls in REGISTRY)

    def margin(a: str, b: str) -> float:
        return _pair_margin(reqs, a, b)[0]

    return RequirementSet(reqs, obstacle_model(cfg, margin))


def workcell_pairs(cfg: Config) -> tuple[PairSpec, ...]:
    """The 3-D check's pairs of bodies with the margins of the requirements of ``cfg``."""
    return collision_pairs(cfg, requirement_set(cfg).pair_margin)
