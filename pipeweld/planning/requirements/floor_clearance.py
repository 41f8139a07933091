"""Clearance to the floor: the arm at least ``planner.floor_margin`` above z = 0.

The lowest point of a straight link is at one of its ends, less half the link width.
It is also the margin of the 3-D check's pairs of the floor with every arm body, and the
wrist circle (where joint 6 goes, whatever the pose) must keep it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from pipeweld.config.job_config import Config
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
    clearance_hinges,
    keeps_margin,
)

#: The margin's config key.
KEY = "planner.floor_margin"


@dataclass(frozen=True)
class FloorClearance(Requirement):
    """The arm at least :attr:`margin` above the floor.

    Attributes:
        margin: ``planner.floor_margin`` [m].
    """

    name: ClassVar[str] = "floor"
    keys: ClassVar[tuple[str, ...]] = (KEY,)
    explanation: ClassVar[str | None] = f"floor: the arm below {KEY}"
    decides_nodes: ClassVar[bool] = True

    margin: float

    @classmethod
    def from_config(cls, cfg: Config) -> FloorClearance:
        """The margin of ``cfg.planner``."""
        return cls(cfg.planner.floor_margin)

    def node_pass(self, m: NodeMeasures) -> Mask:
        """Nodes whose arm keeps the margin above the floor."""
        return m.floor >= self.margin

    def node_slack(self, m: NodeMeasures) -> Array:
        """The nodes' height above the floor less the margin [m]."""
        return m.floor - self.margin

    def pair_margin(self, a: str, b: str) -> tuple[float, str] | None:
        """The 3-D margin of an arm body to the floor."""
        return (self.margin, KEY) if b == "floor" else None

    def hinges(self, h: HingeSample) -> list[Hinge]:
        """Soft barrier and hard hinge on the height above the floor."""
        return clearance_hinges(h.clearance.floor_min, self.margin, h, True)

    def path_checks(self, p: PathSample) -> list[Check]:
        """The arm keeps the margin along the path."""
        return [keeps_margin("joint too close to the floor",
                             p.clearance.floor_min, self.margin, KEY)]

    def cycle_checks(self, c: CycleSample) -> list[Check]:
        """The arm keeps the margin in every phase."""
        return [keeps_margin("a link too close to the floor",
                             c.clearance.floor_min, self.margin, KEY)]

    def sampled_margin(self, s: SampledClearance) -> SampledMargin | None:
        """The arm keeps the margin at every sample (when the trajectory has the heights)."""
        if s.floor is None:
            return None
        return SampledMargin("floor_clearance", "the arm above the floor", s.floor, self.margin,
                             KEY)
