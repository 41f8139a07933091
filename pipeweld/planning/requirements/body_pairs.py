"""Clearance between bodies that share a plane: links, the torch and the column.

Which bodies share a plane is the construction's (:mod:`pipeweld.geometry.construction`);
each such pair keeps its margin (:meth:`RequirementSet.pair_margin
<pipeweld.planning.requirements.requirement_set.RequirementSet.pair_margin>`): two links
``planner.link_margin`` (this requirement's), a pair with the column or the torch that
body's margin (:mod:`.column_clearance`, :mod:`.torch_clearance`). This is the search's
``bodies`` constraint, over every in-plane pair; the checks report the pairs without the
column here and the column's on its own.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.planning.requirements import column_clearance, torch_clearance
from pipeweld.planning.requirements.requirement import (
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
    at_least,
    clearance_hinges,
)

#: The margin's config key.
KEY = "planner.link_margin"
#: The pairs' slack in the smoother is capped here [m] (+inf: no pairs).
SMOOTHING_CAP = 1e3


@dataclass(frozen=True)
class BodyPairs(Requirement):
    """Every pair of bodies that share a plane at least its margin apart.

    Attributes:
        margin: ``planner.link_margin``, between two links [m].
    """

    name: ClassVar[str] = "bodies"
    keys: ClassVar[tuple[str, ...]] = (KEY,)
    explanation: ClassVar[str | None] = (
        f"column/bodies sharing a plane: closer than {column_clearance.KEY}, "
        "link_margin or torch_margin"
    )
    decides_nodes: ClassVar[bool] = True

    margin: float

    @classmethod
    def from_config(cls, cfg: Config) -> BodyPairs:
        """The margin of ``cfg.planner``."""
        return cls(cfg.planner.link_margin)

    def node_pass(self, m: NodeMeasures) -> Mask:
        """Nodes where every in-plane pair keeps its margin."""
        return m.pair_slack >= 0.0

    def node_slack(self, m: NodeMeasures) -> Array:
        """The nodes' least pair distance less its margin [m]."""
        return m.pair_slack

    def pair_margin(self, a: str, b: str) -> tuple[float, str] | None:
        """The margin of two links."""
        return (self.margin, KEY) if a.startswith("link") and b.startswith("link") else None

    def hinges(self, h: HingeSample) -> list[Hinge]:
        """Hard hinge on the pairs' slack without the column (no soft barrier)."""
        value = np.minimum(h.clearance.pair_slack_min, SMOOTHING_CAP)
        return clearance_hinges(value, 0.0, h, False)

    def path_checks(self, p: PathSample) -> list[Check]:
        """The pairs without the column keep their margins along the path."""
        return [at_least("two bodies that share a plane too close (links, torch, column)",
                         p.clearance.pair_slack_min, 0.0,
                         f"{KEY} / {torch_clearance.KEY} or more apart")]

    def cycle_checks(self, c: CycleSample) -> list[Check]:
        """The pairs without the column keep their margins in every phase."""
        return [at_least("two bodies in one plane too close", c.clearance.pair_slack_min, 0.0,
                         f"{KEY} / torch_margin or more apart")]

    def sampled_margin(self, s: SampledClearance) -> SampledMargin | None:
        """The pairs keep their margins at every sample (when there are pairs)."""
        if s.pair_slack is None or not np.isfinite(s.pair_slack).any():
            return None
        return SampledMargin("body_pair_clearance", "bodies that share a plane, less their margin",
                             s.pair_slack, 0.0, f"{KEY}, {torch_clearance.KEY}")
