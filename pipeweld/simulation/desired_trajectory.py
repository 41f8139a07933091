"""The desired joint trajectory of a simulation: a callable of time, sampled at the stage times.

:func:`pipeweld.simulation.simulator.simulate` takes the desired state as ``desired(t)``,
vectorised in t [s], returning ``(q, dq, ddq)`` or an object with those
attributes; :func:`sample_desired` evaluates and checks it.
:func:`desired_from_plan` is the planned weld in that form: the planner's joint
path at the seam angle of the time law, with analytic rates.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.exceptions import ModelError
from pipeweld.motion.time_law import SeamTimeLaw
from pipeweld.motion.trajectory import (
    JointPathLike,
    JointStates,
    JointTrajectory,
    joint_trajectory,
)

Array = NDArray[np.float64]

#: ``desired(t) -> (q, dq, ddq)``, each (len(t), 6), or an object with ``q, dq, ddq``.
Desired = Callable[[Array], "JointStates | tuple[ArrayLike, ArrayLike, ArrayLike]"]


@dataclass(frozen=True)
class DesiredSample:
    """The desired joint trajectory at times ``t``.

    Attributes:
        t: (N,) [s].
        q: (N, 6) joint positions [m, rad].
        dq: (N, 6) joint velocities [m/s, rad/s].
        ddq: (N, 6) joint accelerations [m/s^2, rad/s^2].
    """

    t: Array
    q: Array
    dq: Array
    ddq: Array


def sample_desired(desired: Desired, t: ArrayLike, nv: int = 6) -> DesiredSample:
    """Evaluate a desired-trajectory callable at times ``t`` and check its shapes.

    Args:
        desired: ``desired(t)`` returning ``(q, dq, ddq)`` or an object with
            attributes ``q, dq, ddq``, each of shape (len(t), nv).
        t: (N,) times [s].
        nv: number of joints.

    Raises:
        ModelError: when the callable returns the wrong shapes or non-finite values.
    """
    t = np.asarray(t, dtype=float)
    out = desired(t)
    # mypy cannot narrow by hasattr: the casts state what the test found.
    q: ArrayLike
    dq: ArrayLike
    ddq: ArrayLike
    if all(hasattr(out, a) for a in ("q", "dq", "ddq")):
        states = cast(JointStates, out)
        q, dq, ddq = states.q, states.dq, states.ddq
    else:
        q, dq, ddq = cast("tuple[ArrayLike, ArrayLike, ArrayLike]", out)
    arrays = [np.ascontiguousarray(a, dtype=float) for a in (q, dq, ddq)]
    for name, a in zip(("q", "dq", "ddq"), arrays, strict=True):
        if a.shape != (t.size, nv):
            raise ModelError(f"desired(t).{name} has shape {a.shape}, expected {(t.size, nv)}")
        if not np.all(np.isfinite(a)):
            raise ModelError(f"desired(t).{name} has non-finite values")
    return DesiredSample(t=t, q=arrays[0], dq=arrays[1], ddq=arrays[2])


def desired_from_plan(joint_path: JointPathLike, time_law: SeamTimeLaw) -> Desired:
    """The planned weld as a function of time: q_d(phi(t)) and its analytic rates.

    Args:
        joint_path: the planner's C² joint path ``q(phi)`` (``evaluate(phi)`` with
            ``q, dq_dphi, d2q_dphi2``).
        time_law: the seam time law (:class:`pipeweld.motion.time_law.SeamTimeLaw`).

    Returns:
        ``desired(t) -> JointTrajectory`` (attributes ``q, dq, ddq``), vectorised in t [s].
    """

    def desired(t: Array) -> JointTrajectory:
        return joint_trajectory(joint_path, time_law, np.asarray(t, dtype=float))

    return desired
