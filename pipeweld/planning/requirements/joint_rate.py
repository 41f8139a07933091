"""The joint rate: |dq/dphi| of joints 2..6 along the seam at most ``planner.max_joint_rate``.

The smoother's hinge acts from ``(1 - headroom)`` of the limit; the path check measures
the rate by finite steps on its fine grid. The ladder search's edges take the limit from
here and resolve it on their grids (:data:`pipeweld.planning.search.COARSE_RATE`,
:data:`pipeweld.planning.search.WINDOW_RATE`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.planning.requirements.requirement import (
    FAST,
    Check,
    Hinge,
    HingeSample,
    PathSample,
    Requirement,
)

#: The config key.
KEY = "planner.max_joint_rate"


@dataclass(frozen=True)
class JointRate(Requirement):
    """|dq/dphi| of joints 2..6 at most :attr:`limit`.

    Attributes:
        limit: ``planner.max_joint_rate`` [rad/rad].
    """

    name: ClassVar[str] = "joint rate"
    keys: ClassVar[tuple[str, ...]] = (KEY,)
    explanation: ClassVar[str | None] = f"joint rate: |dq/dphi| above {KEY}"

    limit: float

    @classmethod
    def from_config(cls, cfg: Config) -> JointRate:
        """The limit of ``cfg.planner``."""
        return cls(cfg.planner.max_joint_rate)

    def hinges(self, h: HingeSample) -> list[Hinge]:
        """(N, 5) stiffness times the rates' excess over (1 - headroom) of the limit."""
        excess = np.abs(h.joint_rate) - (1.0 - h.headroom) * self.limit
        return [Hinge(FAST, np.maximum(excess, 0.0) * h.stiffness)]

    def path_checks(self, p: PathSample) -> list[Check]:
        """The rates within the limit along the path."""
        rate = p.joint_rate
        return [Check("joint moves too fast along the seam", rate, rate <= self.limit,
                      f"|dq/dphi| <= {KEY} {self.limit:g}")]
