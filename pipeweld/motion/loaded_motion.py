"""A sampled motion with the loads it needs: what the sizing, structure and motors take.

:class:`LoadedMotion` holds the joint states at N sample times and the joint efforts
that produce them, and optionally the wrench each joint transmits (Pinocchio's
``data.f``). It is built from the weld trajectory (:meth:`LoadedMotion.of_weld`, the
inverse dynamics of :mod:`pipeweld.dynamics.rigid_body`), or from any sampled motion
and its efforts (:meth:`LoadedMotion.of_states`: the cycle's samples, the same path
re-computed with the motors mounted). The sizing (:mod:`pipeweld.sizing`) reads only
this type, so every field it reads is there and typed.

Frames and units: q1 is the prismatic plinth (position [m], effort = force [N]),
q2..q6 are revolute (angles [rad], efforts = torques [N m]); SI throughout.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.motion.trajectory import SampledMotion, WeldTrajectory

Array = NDArray[np.float64]


@dataclass(frozen=True)
class LoadedMotion:
    """Joint states and their loads at N samples.

    Attributes:
        t: (N,) sample times [s].
        q: (N, nv) joint positions: q1 [m], q2..q6 [rad].
        dq: (N, nv) joint velocities [m/s, rad/s].
        ddq: (N, nv) joint accelerations [m/s^2, rad/s^2].
        effort: (N, nv) joint efforts that produce the motion: q1 force [N], q2..q6
            torques [N m] (the inverse dynamics of the model the motion runs on).
        wrench_local: (N, nv, 6) the wrench joint i transmits from link i-1 to link i,
            in the joint frame, force [N] then moment [N m] (Pinocchio's ``data.f[1:]``,
            :attr:`pipeweld.dynamics.rigid_body.TrajectoryDynamics.spatial_force_local`);
            None when not computed.

    Raises:
        ValueError: when the shapes do not agree (checked on construction).
    """

    t: Array
    q: Array
    dq: Array
    ddq: Array
    effort: Array
    wrench_local: Array | None = None

    def __post_init__(self) -> None:
        q = self.q
        if q.ndim != 2:
            raise ValueError(f"LoadedMotion: q has shape {q.shape}; expected (N, nv)")
        expected = (("t", self.t, (q.shape[0],)), ("dq", self.dq, q.shape),
                    ("ddq", self.ddq, q.shape), ("effort", self.effort, q.shape),
                    ("wrench_local", self.wrench_local, (*q.shape, 6)))
        for name, x, shape in expected:
            if x is not None and x.shape != shape:
                raise ValueError(f"LoadedMotion: {name} has shape {x.shape}; expected {shape} "
                                 f"(q has {q.shape})")

    @classmethod
    def of_states(cls, motion: SampledMotion, effort: ArrayLike,
                  wrench_local: ArrayLike | None = None) -> LoadedMotion:
        """A sampled motion (``t``, ``q``, ``dq``, ``ddq``) with its efforts (and wrenches).

        Args:
            motion: the joint states and their times.
            effort: (N, nv) joint efforts [N, N m].
            wrench_local: (N, nv, 6) joint wrenches in the joint frames [N, N m], or None.

        Returns:
            The loaded motion (float arrays; q, dq, ddq, effort at least 2-D).
        """
        def states(x: ArrayLike) -> Array:
            return np.atleast_2d(np.asarray(x, dtype=float))

        return cls(t=np.asarray(motion.t, dtype=float).reshape(-1), q=states(motion.q),
                   dq=states(motion.dq), ddq=states(motion.ddq), effort=states(effort),
                   wrench_local=None if wrench_local is None
                   else np.asarray(wrench_local, dtype=float))

    @classmethod
    def of_weld(cls, traj: WeldTrajectory) -> LoadedMotion:
        """The weld trajectory with its inverse dynamics' efforts and joint wrenches."""
        return cls.of_states(traj, traj.dynamics.effort, traj.dynamics.spatial_force_local)
