"""Reach: joint 6 within reach of links 4 and 5, and the tip on the seam, the electrode radial.

The search's nodes solve joints 4..6 in closed form; a node out of reach has no solution
(:attr:`NodeMeasures.reach`). On a smooth path the closed form puts the tip on the seam
and the electrode on the pipe's radius by construction: the path check confirms it by
forward kinematics, to :attr:`Reach.tip_tolerance` and :attr:`Reach.tool_tolerance`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from pipeweld.config.job_config import Config
from pipeweld.planning.requirements.requirement import (
    Check,
    Mask,
    NodeMeasures,
    PathSample,
    Requirement,
)


@dataclass(frozen=True)
class Reach(Requirement):
    """Joint 6 within reach; the tip on the seam with the electrode radial.

    Attributes:
        tip_tolerance: largest tip position error by forward kinematics [m].
        tool_tolerance: largest tool-direction error by forward kinematics [rad].
    """

    name: ClassVar[str] = "reach"
    keys: ClassVar[tuple[str, ...]] = ("robot.link_lengths",)
    explanation: ClassVar[str | None] = (
        "reach: joint 6 beyond what links 2..5 can reach (or nearer than they fold)"
    )
    decides_nodes: ClassVar[bool] = True

    tip_tolerance: float = 1e-9
    tool_tolerance: float = 1e-9

    @classmethod
    def from_config(cls, cfg: Config) -> Reach:
        """Reach needs only the link lengths, which the stages hold."""
        return cls()

    def node_pass(self, m: NodeMeasures) -> Mask:
        """Where the closed form of joints 4..6 has a solution."""
        return m.reach

    def path_checks(self, p: PathSample) -> list[Check]:
        """The tip on the seam and the electrode radial, by forward kinematics."""
        return [
            Check("tip off the seam by forward kinematics", p.tip_error,
                  p.tip_error <= self.tip_tolerance, "<= 1e-9 m"),
            Check("electrode not radial by forward kinematics", p.tool_error,
                  p.tool_error <= self.tool_tolerance, "<= 1e-9 rad"),
        ]  # fmt: skip
