"""Timed joint trajectories of the weld: the chain rule on the planner's path q(phi).

The joint trajectory follows the planner's C² joint path ``q(phi)`` at the
seam angle ``phi(t)`` of the time law (:mod:`pipeweld.motion.time_law`), by the chain
rule, not by differencing::
    dq/dt   = q'(phi) phi_dot
    d2q/dt2 = q''(phi) phi_dot^2 + q'(phi) phi_ddot

:func:`weld_trajectory` adds the tip from the forward kinematics, its errors
against the seam, the clearances and the inverse dynamics;
:func:`trajectory_table` gives the columns of trajectory.csv.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.dynamics.rigid_body import TrajectoryDynamics, trajectory_dynamics
from pipeweld.geometry.clearance import chain_clearance
from pipeweld.geometry.kinematics import forward_kinematics, wrap_angle
from pipeweld.geometry.seam import Seam, seam_from_config, seam_points
from pipeweld.motion.time_law import SeamTimeLaw
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.robot.model import RobotModel

if TYPE_CHECKING:
    import pinocchio as pin

Array = NDArray[np.float64]

#: Columns of trajectory.csv, in order (SI units, world frame).
TRAJECTORY_COLUMNS: tuple[str, ...] = (
    "t", "phi", "tip_x", "tip_z", "tool_angle",
    *(f"q{i}" for i in range(1, 7)),
    *(f"dq{i}" for i in range(1, 7)),
    *(f"ddq{i}" for i in range(1, 7)),
    *(f"tau{i}" for i in range(1, 7)),
    *(f"fx{i}" for i in range(1, 7)),
    *(f"fz{i}" for i in range(1, 7)),
    "clearance",
)  # fmt: skip

class JointPathSampleLike(Protocol):
    """A joint path sampled at N seam angles (as pipeweld.planning.smoothing.JointPathSample)."""

    @property
    def q(self) -> Array:
        """(N, 6) joint positions [m, rad]."""
        ...

    @property
    def dq_dphi(self) -> Array:
        """(N, 6) first derivative in the seam angle [m/rad, 1]."""
        ...

    @property
    def d2q_dphi2(self) -> Array:
        """(N, 6) second derivative in the seam angle [m/rad^2, 1/rad]."""
        ...


class JointPathLike(Protocol):
    """What the weld job needs of the planner's joint path (see pipeweld.planning.planner).

    Read-only properties, so that frozen dataclasses (the planner's ``JointPath``) satisfy it.
    """

    @property
    def phi_start(self) -> float:
        """Seam angle of the first weld point [rad]."""
        ...

    @property
    def phi_end(self) -> float:
        """Seam angle of the last weld point [rad]."""
        ...

    def evaluate(self, phi: Array) -> JointPathSampleLike:
        """Return the path and its first two seam-angle derivatives at ``phi`` [rad]."""
        ...


class JointStates(Protocol):
    """Joint positions, velocities and accelerations at N times.

    :class:`JointTrajectory`, :class:`WeldTrajectory` (and the simulation's
    ``DesiredSample``) satisfy it.
    """

    @property
    def q(self) -> Array:
        """(N, 6) joint positions [m, rad]."""
        ...

    @property
    def dq(self) -> Array:
        """(N, 6) joint velocities [m/s, rad/s]."""
        ...

    @property
    def ddq(self) -> Array:
        """(N, 6) joint accelerations [m/s^2, rad/s^2]."""
        ...


class SampledMotion(JointStates, Protocol):
    """Joint states with their sample times: what the sizing reads of a trajectory."""

    @property
    def t(self) -> Array:
        """(N,) time [s]."""
        ...


@dataclass(frozen=True)
class JointTrajectory:
    """Joint positions, velocities and accelerations at the sample times.

    Attributes:
        t: (N,) time [s].
        phi: (N,) seam angle [rad]; dphi [rad/s] and ddphi [rad/s^2] its rates.
        q: (N, 6) q1 [m], q2..q6 [rad].
        dq: (N, 6) joint velocities [m/s, rad/s].
        ddq: (N, 6) joint accelerations [m/s^2, rad/s^2].
    """

    t: Array
    phi: Array
    dphi: Array
    ddphi: Array
    q: Array
    dq: Array
    ddq: Array


def joint_trajectory(joint_path: JointPathLike, law: SeamTimeLaw, t: Array) -> JointTrajectory:
    """Compose the joint path with the time law by the chain rule.

    Args:
        joint_path: smooth path q(phi) with analytic derivatives.
        law: the seam-angle time law.
        t: (N,) sample times [s].

    Returns:
        The joint trajectory at ``t``.
    """
    timed = law.evaluate(t)
    sample = joint_path.evaluate(timed.phi)
    dphi = timed.dphi[:, None]
    dq = sample.dq_dphi * dphi
    ddq = sample.d2q_dphi2 * dphi**2 + sample.dq_dphi * timed.ddphi[:, None]
    return JointTrajectory(
        t=timed.t,
        phi=timed.phi,
        dphi=timed.dphi,
        ddphi=timed.ddphi,
        q=np.asarray(sample.q, dtype=float),
        dq=dq,
        ddq=ddq,
    )


@dataclass(frozen=True)
class WeldTrajectory:
    """The timed weld: motion, tip, clearance and dynamics at every sample.

    Attributes:
        t: (N,) time [s].
        phi: (N,) seam angle [rad]; dphi [rad/s], ddphi [rad/s^2] its rates.
        q, dq, ddq: (N, 6) joint positions, velocities, accelerations (SI).
        tip_position_in_world: (N, 2) x, z of the electrode tip from the FK of q [m].
        tool_angle: (N,) absolute angle of link 6 from the FK of q [rad], from +x toward
            +z: continuous over the weld, starting in (-pi, pi], equal to ``phi + pi``
            modulo 2 pi on the seam (see :func:`seam_tool_angle`).
        tip_error: (N,) distance of the tip from its seam target [m].
        tool_angle_error: (N,) tool angle minus its target phi + pi, wrapped [rad].
        clearance: (N,) min surface distance of links 2..5 to the pipe [m].
        dynamics: inverse dynamics along the trajectory (pipeweld.dynamics).
        floor_clearance: (N,) lowest height of the arm above the floor [m], if known.
        plinth_clearance: (N,) min surface distance of a body to the plinth column [m]
            (+inf when the column shares no plane with the arm), if known.
        pair_slack: (N,) min distance less margin of the bodies that share a plane
            (links, torch) [m] (+inf when there are none), if known.
    """

    t: Array
    phi: Array
    dphi: Array
    ddphi: Array
    q: Array
    dq: Array
    ddq: Array
    tip_position_in_world: Array
    tool_angle: Array
    tip_error: Array
    tool_angle_error: Array
    clearance: Array
    dynamics: TrajectoryDynamics
    floor_clearance: Array | None = None
    plinth_clearance: Array | None = None
    pair_slack: Array | None = None

    @property
    def power(self) -> Array:
        """(N, 6) mechanical power of each joint actuator, effort * velocity [W]."""
        return self.dynamics.effort * self.dq


def weld_trajectory(
    joints: JointTrajectory, model: pin.Model | RobotModel, cfg: Config, seam: Seam | None = None
) -> WeldTrajectory:
    """Add the tip, the errors against the seam, the clearances and the dynamics.

    The clearances are computed from the forward kinematics of the sampled q
    (:func:`pipeweld.geometry.clearance.chain_clearance`, as the planner does), so they
    check the timed trajectory itself.

    Args:
        joints: joint trajectory from :func:`joint_trajectory`.
        model: ``pinocchio.Model`` of the robot, or the :class:`RobotModel` holding it.
        cfg: the configuration (link lengths, seam, obstacles).
        seam: the arc the tip follows (one pass of a procedure); ``None`` is the
            configured weld's (:func:`pipeweld.geometry.seam.seam_from_config`).

    Returns:
        The weld trajectory.
    """
    pose = forward_kinematics(joints.q, cfg.robot.lengths)
    seam = seam_from_config(cfg) if seam is None else seam
    target = seam_points(seam, joints.phi)
    tip = pose.tip_position_in_world
    obstacles = requirement_set(cfg).obstacles
    clear = chain_clearance(pose.joint_positions_in_world, obstacles, joints.q[:, 0])
    dynamics = trajectory_dynamics(model, joints.q, joints.dq, joints.ddq)
    tool_angle = seam_tool_angle(pose.tool_angle, target.tool_angle)
    return WeldTrajectory(
        t=joints.t,
        phi=joints.phi,
        dphi=joints.dphi,
        ddphi=joints.ddphi,
        q=joints.q,
        dq=joints.dq,
        ddq=joints.ddq,
        tip_position_in_world=tip,
        tool_angle=tool_angle,
        tip_error=np.linalg.norm(tip - target.tip_position_in_world, axis=-1),
        tool_angle_error=wrap_angle(pose.tool_angle - target.tool_angle),
        clearance=clear.pipe_min,
        dynamics=dynamics,
        floor_clearance=clear.floor_min,
        plinth_clearance=clear.plinth_min,
        pair_slack=clear.pair_slack_min,
    )


def seam_tool_angle(link6_angle: Array, target_tool_angle: Array) -> Array:
    """The tool angle of trajectory.csv: link 6's angle in the turns of the seam's target.

    The joint sum Θ6 = θ2+…+θ6 is the absolute angle of link 6, continuous in time, but
    it counts the arm's winding, which a joint path need not share with the seam. The
    seam's tool angle (:func:`pipeweld.geometry.seam.seam_points`: ``phi + pi`` plus the
    whole turns that start it in (-pi, pi]) fixes the count: one whole-turn shift, taken
    at the first sample, puts Θ6 on it. The planner's paths are already there (no
    shift); a path wound otherwise (a stand-in ``plan``) is brought there.

    Args:
        link6_angle: (N,) Θ6 from the forward kinematics [rad].
        target_tool_angle: (N,) the seam's tool angle at the same samples [rad].

    Returns:
        (N,) ``link6_angle - 2 pi k``, k the whole number of turns that brings the first
        sample nearest its target [rad]: continuous, starting in (-pi, pi] (up to the
        tool-angle error), equal to ``phi + pi`` modulo 2 pi on the seam.
    """
    link6_angle = np.asarray(link6_angle, dtype=float)
    turn = 2.0 * np.pi
    turns = np.round((link6_angle[0] - float(np.asarray(target_tool_angle)[0])) / turn)
    if turns == 0.0:
        return link6_angle  # bit for bit what the FK gave (every planned path)
    return link6_angle - turn * turns


def trajectory_table(traj: WeldTrajectory) -> tuple[tuple[str, ...], list[Array]]:
    """Columns of trajectory.csv: the names of :data:`TRAJECTORY_COLUMNS` and their arrays."""
    force = traj.dynamics.force_in_world
    columns = [
        traj.t,
        traj.phi,
        traj.tip_position_in_world[:, 0],
        traj.tip_position_in_world[:, 1],
        traj.tool_angle,
        *traj.q.T,
        *traj.dq.T,
        *traj.ddq.T,
        *np.asarray(traj.dynamics.effort).T,
        *force[:, :, 0].T,
        *force[:, :, 2].T,
        traj.clearance,
    ]
    return TRAJECTORY_COLUMNS, columns
