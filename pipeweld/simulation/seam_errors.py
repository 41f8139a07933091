"""The simulated electrode against the seam circle: standoff, tool-angle and tracking errors.

* standoff error: ``|tip - centre| - (R + standoff)`` [m], positive = too far;
* tool-angle error: the tool angle minus the direction from the simulated tip
  to the pipe centre, wrapped [rad] (the electrode must point at the axis);
* tracking error: distance of the simulated tip from the planned tip at the
  same time [m] (includes any lag along the seam).

The tip and the tool angle come from the closed-form kinematics
(:func:`pipeweld.geometry.kinematics.forward_kinematics`), the circle from
:func:`pipeweld.geometry.seam.seam_from_config`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.geometry.kinematics import forward_kinematics, wrap_angle
from pipeweld.geometry.seam import seam_from_config
from pipeweld.simulation.simulator import SimulationResult

Array = NDArray[np.float64]

#: Issue 8's acceptance limits on the simulated weld.
STANDOFF_TOLERANCE = 1e-4  # peak |standoff error| [m] (0.1 mm)
TOOL_ANGLE_TOLERANCE = math.radians(0.1)  # peak |tool-angle error| [rad] (0.1 deg)


@dataclass(frozen=True)
class SeamCircle:
    """The circle the electrode tip must trace.

    Attributes:
        centre_in_world: (2,) x, z of the pipe centre [m].
        radius: R + standoff [m].
    """

    centre_in_world: Array
    radius: float

    @classmethod
    def from_config(cls, cfg: Config) -> SeamCircle:
        """The seam circle of a :class:`~pipeweld.config.job_config.Config`."""
        seam = seam_from_config(cfg)
        return cls(centre_in_world=seam.centre_in_world, radius=seam.radius)


@dataclass(frozen=True)
class SeamErrors:
    """A simulated weld measured against the seam: its standoff, tool-angle and tracking errors.

    Attributes:
        simulation: the forward-dynamics run.
        seam: the seam circle.
        tip_position_in_world: (N, 2) simulated electrode tip x, z [m].
        tool_angle: (N,) simulated tool angle Theta_6 [rad].
        standoff_error: (N,) radial deviation |tip - centre| - (R + standoff) [m];
            positive = too far from the pipe.
        tool_angle_error: (N,) tool angle minus the direction from the simulated
            tip to the pipe centre, wrapped to [-pi, pi) [rad].
        tracking_error: (N,) distance of the simulated tip from the planned tip
            at the same time [m] (lag along the seam included).
        peak_standoff_error: max |standoff_error| [m].
        peak_tool_angle_error: max |tool_angle_error| [rad].
        peak_tracking_error: max tracking_error [m].
    """

    simulation: SimulationResult
    seam: SeamCircle
    tip_position_in_world: Array
    tool_angle: Array
    standoff_error: Array
    tool_angle_error: Array
    tracking_error: Array
    peak_standoff_error: float = field(init=False)
    peak_tool_angle_error: float = field(init=False)
    peak_tracking_error: float = field(init=False)

    def __post_init__(self) -> None:
        """Compute the peak values."""
        object.__setattr__(self, "peak_standoff_error", float(np.max(np.abs(self.standoff_error))))
        object.__setattr__(
            self, "peak_tool_angle_error", float(np.max(np.abs(self.tool_angle_error)))
        )
        object.__setattr__(self, "peak_tracking_error", float(np.max(self.tracking_error)))

    @property
    def t(self) -> Array:
        """(N,) step times [s]."""
        return self.simulation.t

    @property
    def q(self) -> Array:
        """(N, 6) simulated joint positions."""
        return self.simulation.q

    @property
    def dq(self) -> Array:
        """(N, 6) simulated joint velocities."""
        return self.simulation.dq

    @property
    def tau(self) -> Array:
        """(N, 6) applied torques [N, N m]."""
        return self.simulation.tau

    def first_time_exceeding(self, standoff: float) -> float | None:
        """First time [s] the |standoff error| exceeds ``standoff`` [m], or None."""
        idx = np.flatnonzero(np.abs(self.standoff_error) > standoff)
        return float(self.t[idx[0]]) if idx.size else None


def seam_errors(
    simulation: SimulationResult, seam: SeamCircle, link_lengths: ArrayLike
) -> SeamErrors:
    """Measure the simulated electrode against the seam circle (closed-form FK).

    Args:
        simulation: a forward-dynamics run.
        seam: the seam circle.
        link_lengths: L2..L6 [m].
    """
    pose = forward_kinematics(simulation.q, link_lengths)
    tip = pose.tip_position_in_world
    rel = tip - seam.centre_in_world
    standoff = np.hypot(rel[:, 0], rel[:, 1]) - seam.radius
    pointing = np.arctan2(-rel[:, 1], -rel[:, 0])
    tool_err = wrap_angle(pose.tool_angle - pointing)
    planned = forward_kinematics(simulation.q_desired, link_lengths).tip_position_in_world
    return SeamErrors(
        simulation=simulation,
        seam=seam,
        tip_position_in_world=tip,
        tool_angle=pose.tool_angle,
        standoff_error=standoff,
        tool_angle_error=tool_err,
        tracking_error=np.linalg.norm(tip - planned, axis=1),
    )
