"""Clearance to the plinth column: ``planner.plinth_margin`` from every body in its planes.

The column (the segment x = 0, z in [0, q1] below joint 2, widened by half its width) is
an obstacle only when it shares the links' planes (``construction.column``). Its margin
is the margin of each in-plane pair that holds it (with the torch, the larger of this
and the torch's, :meth:`RequirementSet.pair_margin
<pipeweld.planning.requirements.requirement_set.RequirementSet.pair_margin>`); the
search counts those pairs among the ``bodies`` constraint
(:class:`~pipeweld.planning.requirements.body_pairs.BodyPairs`), the checks report the
column on its own. Link 6 must clear it whatever the pose when the tip faces the plinth.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.planning.requirements.requirement import (
    Check,
    CycleSample,
    Hinge,
    HingeSample,
    PathSample,
    Requirement,
    SampledClearance,
    SampledMargin,
    clearance_hinges,
    keeps_margin,
)

#: The margin's field of ``planner``.
FIELD = "plinth_margin"
#: What a check of this margin reports when it fails.
_TOO_CLOSE = "a body too close to the plinth column"
#: The margin's config key.
KEY = f"planner.{FIELD}"
#: The column's clearance in the smoother is capped here [m] (+inf: no body shares it).
SMOOTHING_CAP = 1e3


@dataclass(frozen=True)
class ColumnClearance(Requirement):
    """Every body in the column's planes at least :attr:`margin` from it.

    Attributes:
        margin: ``planner.plinth_margin`` [m].
        in_plane: True when the column shares the links' planes.
    """

    name: ClassVar[str] = "column"
    keys: ClassVar[tuple[str, ...]] = (KEY, "construction.column", "construction.kind")

    margin: float
    in_plane: bool

    @classmethod
    def from_config(cls, cfg: Config) -> ColumnClearance:
        """The margin of ``cfg.planner`` and where the column stands."""
        return cls(cfg.planner.plinth_margin, cfg.construction.column_in_plane)

    def pair_margin(self, a: str, b: str) -> tuple[float, str] | None:
        """The column's margin to another arm body."""
        if "column" in (a, b) and b not in ("pipe", "floor"):
            return self.margin, KEY
        return None

    def hinges(self, h: HingeSample) -> list[Hinge]:
        """Soft barrier and hard hinge on the column clearance."""
        value = np.minimum(h.clearance.plinth_min, SMOOTHING_CAP)
        return clearance_hinges(value, self.margin, h, True)

    def path_checks(self, p: PathSample) -> list[Check]:
        """The bodies keep the margin along the path."""
        return [keeps_margin(_TOO_CLOSE, p.clearance.plinth_min, self.margin, KEY)]

    def cycle_checks(self, c: CycleSample) -> list[Check]:
        """The bodies keep the margin in every phase."""
        return [keeps_margin(_TOO_CLOSE, c.clearance.plinth_min, self.margin, KEY)]

    def sampled_margin(self, s: SampledClearance) -> SampledMargin | None:
        """The bodies keep the margin at every sample, when the column is an obstacle."""
        if s.plinth is None or not self.in_plane:
            return None
        return SampledMargin("plinth_clearance", "the bodies in the column's plane to the column",
                             s.plinth, self.margin, KEY)
