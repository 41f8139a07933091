"""The motions of the cycle's phases that are not TOPP-RA moves: dwells and radial moves.

Each is a :class:`pipeweld.export.controller_samples.TimedMotion` (``duration`` and
``states(t)`` for ``t`` from the start of the phase): a :class:`Dwell` holds a pose; a
:class:`RadialMove` (touch-down, lift-off) moves the tip along the seam's normal through
the lifted poses of :mod:`pipeweld.cycle.lifted`, a cubic spline in the lift ``d``, timed
by a quintic rest-to-rest law (zero velocity and acceleration at both ends), peak tip
speed ``cycle.touch_speed``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.motion.repositioning import MoveSample

if TYPE_CHECKING:
    from scipy.interpolate import CubicSpline

Array = NDArray[np.float64]

#: Peak rate of the quintic 10 u^3 - 15 u^4 + 6 u^5 over its mean rate.
QUINTIC_PEAK = 1.875
#: Lifted poses a radial move's spline passes through.
RADIAL_KNOTS = 41


@dataclass(frozen=True)
class Dwell:
    """The arm at rest at ``q`` for ``duration`` [s]."""

    q: Array
    duration: float

    def states(self, t: ArrayLike) -> MoveSample:
        """The pose and zero rates at ``t`` [s]."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        q = np.tile(np.asarray(self.q, dtype=float), (t.size, 1))
        return MoveSample(t=t, q=q, dq=np.zeros_like(q), ddq=np.zeros_like(q))


def quintic(u: Array) -> tuple[Array, Array, Array]:
    """The rest-to-rest quintic on u in [0, 1]: value, first and second derivative."""
    u = np.clip(u, 0.0, 1.0)
    return (u**3 * (10.0 - 15.0 * u + 6.0 * u**2), 30.0 * u**2 * (1.0 - u) ** 2,
            60.0 * u * (1.0 - u) * (1.0 - 2.0 * u))


@dataclass(frozen=True)
class RadialMove:
    """The tip along the seam normal from lift ``d_from`` to ``d_to`` [m], quintic in time.

    Attributes:
        path: cubic spline ``q(d)`` (scipy ``CubicSpline``) on [0, lift].
        d_from: lift at the start [m].
        d_to: lift at the end [m].
        duration: the move's time [s].
    """

    path: CubicSpline
    d_from: float
    d_to: float
    duration: float

    def states(self, t: ArrayLike) -> MoveSample:
        """Chain rule on ``q(d(t))``: dq = q' d', ddq = q'' d'^2 + q' d''."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        s, ds, dds = quintic(t / self.duration)
        span = self.d_to - self.d_from
        d = self.d_from + span * s
        rate, acc = span * ds / self.duration, span * dds / self.duration**2
        q1, q2 = self.path(d, 1), self.path(d, 2)
        return MoveSample(t=t, q=self.path(d), dq=q1 * rate[:, None],
                          ddq=q2 * rate[:, None] ** 2 + q1 * acc[:, None])


def radial_move(poses: Array, lift: float, lowering: bool, touch_speed: float) -> RadialMove:
    """The radial move through ``poses`` (lifted by ``linspace(0, lift, K)``).

    Args:
        poses: (K, 6) lifted poses at evenly spaced lifts from 0 to ``lift``.
        lift: cycle.lift [m].
        lowering: True for touch-down (from ``lift`` to 0), False for lift-off.
        touch_speed: peak tip speed [m/s].
    """
    # Here, not at the top: scipy 0.1-0.5 s more on `pipeweld --help`.
    from scipy.interpolate import CubicSpline

    d = np.linspace(0.0, lift, poses.shape[0])
    path = CubicSpline(d, poses, axis=0, bc_type="natural")
    duration = QUINTIC_PEAK * lift / touch_speed
    ends = (lift, 0.0) if lowering else (0.0, lift)
    return RadialMove(path=path, d_from=ends[0], d_to=ends[1], duration=duration)
