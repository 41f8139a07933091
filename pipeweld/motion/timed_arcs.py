"""Arcs of a weld timed one after another: each its own path, time law and trajectory.

The single weld is one arc; a procedure (``procedure:``) welds several, each at its
pass's radius and sector speeds, each starting and ending at rest. :class:`TimedArc`
holds one; :func:`join_arcs` lists their trajectories back to back in one
:class:`~pipeweld.motion.trajectory.WeldTrajectory`: arc k's samples follow arc k-1's
last one after ``gap`` seconds, the arm jumping between their poses (the moves between
arcs are the cycle's, :mod:`pipeweld.cycle`). The joined time ``t`` is the weld's
arc-on clock plus one ``gap`` per join: strictly increasing, so every per-sample stage
(3-D check, motors, structure, animation) reads the joined trajectory as it reads one weld.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.dynamics.rigid_body import TrajectoryDynamics
from pipeweld.geometry.kinematics import task_jacobian
from pipeweld.motion.time_law import SeamTimeLaw
from pipeweld.motion.trajectory import JointTrajectory, WeldTrajectory
from pipeweld.planning.planner import WeldPath

Array = NDArray[np.float64]


@dataclass(frozen=True)
class TimedArc:
    """One arc of the weld: the planner's path, its time law and its trajectory.

    Attributes:
        path: the planner's path along the arc.
        law: the arc's time law; its clock starts at 0.
        joints: the joint trajectory at the law's sample times (from t = 0).
        trajectory: the weld trajectory at the same times, measured against the arc.
    """

    path: WeldPath
    law: SeamTimeLaw
    joints: JointTrajectory
    trajectory: WeldTrajectory

    def max_tip_speed_error(self, lengths: Sequence[float]) -> float:
        """Largest |tip speed from J(q) dq - the law's speed| over the samples [m/s].

        Args:
            lengths: link lengths L2..L6 [m].
        """
        traj = self.trajectory
        twist = np.einsum("nij,nj->ni", task_jacobian(traj.q, lengths), traj.dq)
        speed = np.linalg.norm(twist[:, :2], axis=1)
        return float(np.max(np.abs(speed - self.law.evaluate(traj.t).speed)))


def arc_offsets(arcs: Sequence[TimedArc], gap: float) -> Array:
    """(K,) the time [s] at which each arc starts in the joined trajectory.

    Args:
        arcs: the arcs in welding order.
        gap: time between one arc's last sample and the next one's first [s], > 0.
    """
    ends = np.array([float(a.trajectory.t[-1]) for a in arcs])
    return np.concatenate(([0.0], np.cumsum(ends[:-1] + gap)))


def _cat(parts: Sequence[Array | None]) -> Array | None:
    """Concatenate along the samples; None when any part lacks the column."""
    if any(p is None for p in parts):
        return None
    return np.concatenate([np.asarray(p) for p in parts], axis=0)


def _need(parts: Sequence[Array]) -> Array:
    return np.concatenate([np.asarray(p) for p in parts], axis=0)


def join_joints(arcs: Sequence[TimedArc], gap: float) -> JointTrajectory:
    """The arcs' joint trajectories back to back (times as :func:`join_arcs`')."""
    if len(arcs) == 1:
        return arcs[0].joints
    offsets = arc_offsets(arcs, gap)
    parts = [a.joints for a in arcs]
    return JointTrajectory(
        t=_need([p.t + o for p, o in zip(parts, offsets, strict=True)]),
        phi=_need([p.phi for p in parts]), dphi=_need([p.dphi for p in parts]),
        ddphi=_need([p.ddphi for p in parts]), q=_need([p.q for p in parts]),
        dq=_need([p.dq for p in parts]), ddq=_need([p.ddq for p in parts]),
    )


def join_arcs(arcs: Sequence[TimedArc], gap: float) -> WeldTrajectory:
    """The arcs' weld trajectories back to back, arc k starting ``gap`` after arc k-1.

    One arc is returned as it is (the single weld, bit for bit).

    Args:
        arcs: the arcs in welding order, at least one.
        gap: time between one arc's last sample and the next one's first [s], > 0.

    Raises:
        ValueError: with no arc, or a gap that is not a finite number > 0.
    """
    if not arcs:
        raise ValueError("join_arcs needs at least one arc")
    if not (np.isfinite(gap) and gap > 0.0):
        raise ValueError(f"the gap between arcs must be a finite number > 0 s, got {gap!r}")
    if len(arcs) == 1:
        return arcs[0].trajectory
    joints = join_joints(arcs, gap)
    parts = [a.trajectory for a in arcs]
    dyn = [p.dynamics for p in parts]
    dynamics = TrajectoryDynamics(
        effort=_need([d.effort for d in dyn]),
        force_in_world=_need([d.force_in_world for d in dyn]),
        moment_in_world=_need([d.moment_in_world for d in dyn]),
        spatial_force_local=_need([d.spatial_force_local for d in dyn]),
        joint_names=dyn[0].joint_names,
    )
    return WeldTrajectory(
        t=joints.t, phi=joints.phi, dphi=joints.dphi, ddphi=joints.ddphi, q=joints.q,
        dq=joints.dq, ddq=joints.ddq,
        tip_position_in_world=_need([p.tip_position_in_world for p in parts]),
        tool_angle=_need([p.tool_angle for p in parts]),
        tip_error=_need([p.tip_error for p in parts]),
        tool_angle_error=_need([p.tool_angle_error for p in parts]),
        clearance=_need([p.clearance for p in parts]),
        dynamics=dynamics,
        floor_clearance=_cat([p.floor_clearance for p in parts]),
        plinth_clearance=_cat([p.plinth_clearance for p in parts]),
        pair_slack=_cat([p.pair_slack for p in parts]),
    )
