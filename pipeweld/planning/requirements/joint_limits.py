"""Joint limits: revolute joints within ``robot.joint_limit``, the plinth within its travel."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.planning.requirements.requirement import (
    Check,
    CycleSample,
    PathSample,
    Requirement,
    at_least,
)

#: The revolute joints' config key.
KEY = "robot.joint_limit"


@dataclass(frozen=True)
class JointLimits(Requirement):
    """|q2..q6| at most :attr:`limit`, q1 within :attr:`travel`.

    Attributes:
        limit: ``robot.joint_limit`` [rad].
        travel: ``robot.plinth_travel``, (lowest, highest) q1 [m].
    """

    name: ClassVar[str] = "joint limit"
    keys: ClassVar[tuple[str, ...]] = (KEY, "robot.plinth_travel")
    explanation: ClassVar[str | None] = f"joint limit: |q| above {KEY}"

    limit: float
    travel: tuple[float, float]

    @classmethod
    def from_config(cls, cfg: Config) -> JointLimits:
        """The limits of ``cfg.robot``."""
        lo, hi = cfg.robot.plinth_travel
        return cls(cfg.robot.joint_limit, (lo, hi))

    def path_checks(self, p: PathSample) -> list[Check]:
        """The revolute joints within the limit along the path."""
        peak = np.abs(p.q[:, 1:]).max(axis=1)
        return [Check("joint limit exceeded", peak, peak <= self.limit,
                      f"|theta| <= {KEY} {self.limit:g} rad")]

    def cycle_checks(self, c: CycleSample) -> list[Check]:
        """The revolute joints within the limit and the plinth within its travel."""
        q = c.q
        lo, hi = self.travel
        return [
            at_least(f"revolute joint beyond {KEY}", self.limit - np.abs(q[:, 1:]).max(axis=1),
                     0.0, f"|q2..q6| <= {self.limit:.6g} rad"),
            at_least("plinth beyond robot.plinth_travel", np.minimum(q[:, 0] - lo, hi - q[:, 0]),
                     0.0, f"q1 in [{lo:g}, {hi:g}] m"),
        ]  # fmt: skip
