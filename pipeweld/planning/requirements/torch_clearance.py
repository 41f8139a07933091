"""Torch clearance: the torch body ``planner.torch_margin`` from the pipe and its plane's links.

On the seam the electrode is at ``weld.standoff`` from the pipe (a pass of a procedure:
its own radius less the pipe's, below the surface in the groove) and the nozzle
``torch.stickout`` behind it; away from the seam (the cycle's moves) link 6, the torch
and the electrode keep at least that (:func:`torch_pipe_clearance` against
:attr:`TorchClearance.seam_clearance`, to :attr:`TorchClearance.tolerance`). The torch's
margin is the 3-D check's margin of the torch and the pipe, and of each in-plane pair
that holds the torch.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.geometry.clearance import ObstacleModel, body_segments, pipe_distance
from pipeweld.planning.requirements.requirement import (
    Array,
    Check,
    CycleSample,
    Requirement,
    at_least,
)

#: The margin's config key.
KEY = "planner.torch_margin"


def torch_pipe_clearance(pts: Array, model: ObstacleModel) -> Array:
    """(N,) least surface distance [m] of the electrode, the torch body and link 6 to the pipe.

    Args:
        pts: (N, 6, 2) joints 2..6 and the tip (forward kinematics).
        model: the obstacles (the torch's span and radius, link 6's half-width).
    """
    seg = body_segments([pts[:, k] for k in range(6)], model.torch_span)
    c, radius = model.pipe_centre, model.pipe_radius
    electrode = np.hypot(*(pts[:, 5] - c).T) - radius
    body = pipe_distance(*seg["torch"], c, radius) - model.torch_radius
    link6 = pipe_distance(*seg["link6"], c, radius) - model.half_width
    return np.minimum(electrode, np.minimum(body, link6))


@dataclass(frozen=True)
class TorchClearance(Requirement):
    """The torch clear of the pipe and of the links in its plane.

    Attributes:
        margin: ``planner.torch_margin`` [m].
        seam_clearance: the least clearance of the torch to the pipe on the seam [m].
    """

    name: ClassVar[str] = "torch"
    keys: ClassVar[tuple[str, ...]] = (KEY, "weld.standoff", "torch.stickout", "torch.radius")
    #: Tolerance of the standoff check [m] (the weld holds it exactly).
    tolerance: ClassVar[float] = 1e-6

    margin: float
    seam_clearance: float

    @classmethod
    def from_config(cls, cfg: Config, standoff: float | None = None) -> TorchClearance:
        """The margin and the weld pose's own clearance: the electrode at the standoff.

        Args:
            cfg: the configuration.
            standoff: the electrode tip's distance from the pipe surface on the seam [m]
                (a pass's: its radius less the pipe's, negative inside the groove); None:
                ``weld.standoff``.
        """
        t = cfg.torch
        s = cfg.weld.standoff if standoff is None else standoff
        return cls(cfg.planner.torch_margin, min(s, s + t.stickout - t.radius))

    def pair_margin(self, a: str, b: str) -> tuple[float, str] | None:
        """The torch's margin to the pipe and to the arm bodies in its plane."""
        return (self.margin, KEY) if "torch" in (a, b) and b != "floor" else None

    def cycle_checks(self, c: CycleSample) -> list[Check]:
        """Link 6 and the torch no closer to the pipe than on the seam."""
        least = self.seam_clearance
        return [at_least("link 6 or the torch closer to the pipe than on the seam", c.torch,
                         least - self.tolerance, f">= {least:.6g} m, as in the weld")]
