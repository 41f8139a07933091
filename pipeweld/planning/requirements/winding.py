"""The winding: the chain keeps one winding number about the pipe along the path.

The chain's winding angle about the pipe centre is ``phi - angle(joint 2) + 2 pi k``
with k fixed: a chain wound otherwise has a link that jumped through the pipe. The
search keeps k per candidate (:attr:`pipeweld.planning.nodes.Nodes.winding`); the
smoother penalises any departure (so that no step tunnels through the pipe); the path
check allows :attr:`Winding.tolerance`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.planning.requirements.requirement import (
    WINDING,
    Check,
    Hinge,
    HingeSample,
    PathSample,
    Requirement,
)


@dataclass(frozen=True)
class Winding(Requirement):
    """The path's winding angle about the pipe as its winding number says."""

    name: ClassVar[str] = "winding"
    keys: ClassVar[tuple[str, ...]] = ()
    #: Largest departure of a checked path's winding angle [rad].
    tolerance: ClassVar[float] = 1e-6

    @classmethod
    def from_config(cls, cfg: Config) -> Winding:
        """No config key: the winding number is the path's."""
        return cls()

    def hinges(self, h: HingeSample) -> list[Hinge]:
        """(N, 1) stiffness times the departure of the winding angle."""
        return [Hinge(WINDING, (np.abs(h.winding_error) * h.stiffness)[:, None])]

    def path_checks(self, p: PathSample) -> list[Check]:
        """The winding angle within :attr:`tolerance` of the path's."""
        err = p.winding_error
        return [Check("arm wound about the pipe inconsistently (a link passed through it)", err,
                      np.abs(err) < self.tolerance, "0 rad")]
