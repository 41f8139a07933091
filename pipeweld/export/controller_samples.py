"""Joint states at a controller rate, resampled from the analytic motion.

A controller (or a ROS 2 ``joint_trajectory_controller``) reads the motion at its own
rate, 250 Hz by default (``export.rate``), not at the planning step of trajectory.csv.
The samples here come from the analytic motion itself (for the weld, the planner's
C² path ``q(phi)`` composed with the time law ``phi(t)`` by the chain rule,
:func:`pipeweld.motion.trajectory.joint_trajectory`), never from interpolating CSV
rows, so they are exact at every controller tick. The efforts are the inverse
dynamics (``pin.rnea``) at the same ticks: the feed-forward a controller may add.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np
from numpy.typing import NDArray

from pipeweld.dynamics.rigid_body import rnea_effort
from pipeweld.exceptions import ConfigError
from pipeweld.motion.time_law import SeamTimeLaw
from pipeweld.motion.trajectory import JointPathLike, JointStates, joint_trajectory
from pipeweld.robot.model import RobotModel

if TYPE_CHECKING:
    import pinocchio as pin

Array = NDArray[np.float64]


class TimedMotion(Protocol):
    """A joint motion that can be evaluated at any time in [0, duration]."""

    @property
    def duration(self) -> float:
        """Length of the motion [s]."""
        ...

    def states(self, t: Array) -> JointStates:
        """Joint positions, velocities and accelerations at the times ``t`` [s]."""
        ...


@dataclass(frozen=True)
class WeldMotion:
    """The weld as a :class:`TimedMotion`: the planner's path timed by the time law.

    Attributes:
        joint_path: the planner's C² joint path ``q(phi)``.
        law: the seam-angle time law ``phi(t)`` (one speed, or a procedure arc's sectors).
    """

    joint_path: JointPathLike
    law: SeamTimeLaw

    @property
    def duration(self) -> float:
        """Weld duration [s]."""
        return self.law.duration

    def states(self, t: Array) -> JointStates:
        """The chain rule on ``q(phi(t))`` (:func:`joint_trajectory`)."""
        return joint_trajectory(self.joint_path, self.law, t)


@dataclass(frozen=True)
class ControllerSamples:
    """Joint states and efforts at the ticks of a controller.

    Attributes:
        t: (N,) time since the start of the motion [s], ``k / rate`` and the end time.
        q: (N, 6) joint positions [m, rad].
        dq: (N, 6) joint velocities [m/s, rad/s].
        ddq: (N, 6) joint accelerations [m/s^2, rad/s^2].
        effort: (N, 6) inverse-dynamics efforts [N, N m].
    """

    t: Array
    q: Array
    dq: Array
    ddq: Array
    effort: Array

    def __post_init__(self) -> None:
        """Check the shapes, that the times increase and that every value is finite."""
        n = self.t.shape[0]
        for name in ("q", "dq", "ddq", "effort"):
            value = getattr(self, name)
            if value.shape != (n, 6) or not np.isfinite(value).all():
                raise ValueError(f"{name}: expected ({n}, 6) finite values, got {value.shape}")
        if n < 2 or not np.isfinite(self.t).all() or not (np.diff(self.t) > 0.0).all():
            raise ValueError("t: expected at least 2 finite, increasing times")

    @property
    def stamp_ns(self) -> NDArray[np.int64]:
        """(N,) the times in whole nanoseconds (ROS time stamps), rounded to the nearest."""
        return np.rint(self.t * 1e9).astype(np.int64)


def tick_times(duration: float, rate: float) -> Array:
    """The ticks ``k / rate`` in [0, duration] and the end time itself [s].

    There are ``floor(duration * rate) + 1`` ticks, and one more sample at ``duration``
    when it is not a tick (a tick within 1e-9 of a period of the end is moved onto it),
    so ``duration * rate + 1`` samples when the duration is a whole number of periods.
    """
    n = int(math.floor(duration * rate * (1.0 + 1e-12)))
    t = np.arange(n + 1, dtype=float) / rate
    if duration - t[-1] > 1e-9 / rate:
        return np.append(t, duration)
    t[-1] = duration
    return t


def check_sample_count(duration: float, rate: float, max_samples: int, field: str) -> None:
    """Refuse a resampling of more than ``max_samples`` samples, naming ``field``.

    Raises:
        ConfigError: naming ``field`` (e.g. ``export.rate``) when
            ``duration * rate + 2 > max_samples`` (``weld.max_samples``).
    """
    count = duration * rate + 2.0
    if not count <= max_samples:
        raise ConfigError(
            field,
            rate,
            f"at most {(max_samples - 2) / duration:.6g} Hz: {duration:.6g} s at this rate "
            f"is {count:.6g} samples, over weld.max_samples = {max_samples}",
        )


def controller_samples(
    motion: TimedMotion, rate: float, model: pin.Model | RobotModel
) -> ControllerSamples:
    """Sample ``motion`` at ``rate`` with its inverse-dynamics efforts.

    Args:
        motion: the analytic motion (e.g. :class:`WeldMotion`).
        rate: controller rate [Hz] (``export.rate``) or 1 / ``export.waypoint_step``.
        model: the robot's Pinocchio model, for the efforts.

    Returns:
        The samples at :func:`tick_times`.
    """
    t = tick_times(motion.duration, rate)
    states = motion.states(t)
    q, dq, ddq = (np.asarray(x, dtype=float) for x in (states.q, states.dq, states.ddq))
    return ControllerSamples(t=t, q=q, dq=dq, ddq=ddq, effort=rnea_effort(model, q, dq, ddq))
