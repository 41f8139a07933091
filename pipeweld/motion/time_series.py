"""Statistics of quantities sampled in time along a trajectory.

:func:`rms_in_time` is the time-weighted root mean square (trapezoid rule) of
efforts, motor torques, powers... sampled at (possibly uneven) times: the RMS
the motor sizing (:mod:`pipeweld.sizing.motors`) and the weld report use. It is
here, in the motion layer (the lowest one with time-sampled quantities), so both
take the same guarded function.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]


def rms_in_time(t: ArrayLike, values: ArrayLike) -> Array:
    """Time-weighted RMS of each column of ``values`` over ``t``, by the trapezoid rule.

    ``sqrt(int (v(t))^2 dt / (t[-1] - t[0]))`` with ``v^2`` integrated by trapezoids,
    so samples are weighted by the time they stand for (an uneven last step counts
    for its length only).

    Degenerate input: with a single sample, or when ``t`` does not advance
    (``t[-1] <= t[0]``), there is no time to weight by and the plain RMS of the
    samples is returned.

    Args:
        t: (N,) sample times [s], increasing.
        values: (N,) or (N, k) samples, in any unit.

    Returns:
        () or (k,) RMS of each column, in the unit of ``values``.

    Raises:
        ValueError: when there is no sample or ``values`` does not have N rows.
    """
    t = np.asarray(t, dtype=float)
    v = np.asarray(values, dtype=float)
    if t.ndim != 1 or v.ndim == 0 or v.shape[0] != t.shape[0] or t.size == 0:
        raise ValueError(
            f"rms_in_time: t of shape {t.shape} and values of shape {v.shape}; "
            "expected N >= 1 times and values with N rows"
        )
    if t.size < 2 or t[-1] <= t[0]:
        return np.sqrt(np.mean(v**2, axis=0))
    sq = v**2
    dt = np.diff(t).reshape((-1,) + (1,) * (v.ndim - 1))
    integral = np.sum(0.5 * (sq[1:] + sq[:-1]) * dt, axis=0)
    return np.sqrt(integral / (t[-1] - t[0]))
