"""Shared helpers of the simulation tests: a smooth desired trajectory, holds and zero torque."""

from __future__ import annotations

import numpy as np

Q0 = np.array([3.45, 0.4, -0.8, 1.2, 0.5, -0.3])  # a stretched-out pose [m, rad]
AMP = np.array([0.0, 0.2, 0.3, -0.2, 0.1, 0.3])  # [m, rad]
OMEGA = 1.3  # [rad/s]


def sine_desired(t):
    """A smooth desired trajectory q0 + A sin(w t) with exact rates."""
    t = np.asarray(t)[:, None]
    return (
        Q0 + AMP * np.sin(OMEGA * t),
        AMP * OMEGA * np.cos(OMEGA * t),
        -AMP * OMEGA**2 * np.sin(OMEGA * t),
    )


def hold(q):
    n = q.size
    return lambda t: (np.tile(q, (t.size, 1)), np.zeros((t.size, n)), np.zeros((t.size, n)))


def zero_torque(n):
    return lambda t: np.zeros((t.size, n))
