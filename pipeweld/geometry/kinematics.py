"""Closed-form planar kinematics of the arm, the paper's Eq. (3)-(4), vectorised.

Conventions (the world frame of the whole project):

* x horizontal from the plinth axis toward the pipe, z up from the floor; the
  arm moves in the x-z plane and every revolute axis is normal to it (world -y,
  so that a positive angle turns a link's x axis toward +z).
* ``q = (q1, q2, ..., q6)``: q1 = d1 is the height of joint 2 above the floor
  [m] (the prismatic plinth), q2..q6 = theta2..theta6 are relative joint angles
  [rad].
* Link k (k = 2..6) has length L_k along its own x axis; its absolute angle is
  ``Theta_k = theta_2 + ... + theta_k``. The electrode tip is at L6 on link 6 and
  the tool angle is ``Theta_6``.

Eq. (4) of the paper, written with absolute angles::

    tip_x = sum_k L_k cos(Theta_k)
    tip_z = q1 + sum_k L_k sin(Theta_k)

The paper's Table 1 lists a_{i-1} one row off from its Eq. (3)/(4); Eq. (3)/(4)
are the intended kinematics and are what is implemented here and in the URDF.

All functions take ``q`` of shape (6,) or (N, 6) and return arrays with the
same leading shape.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]


def _as_q(q: ArrayLike) -> Array:
    q = np.asarray(q, dtype=float)
    if q.shape[-1] != 6:
        raise ValueError(f"q must have 6 columns (q1..q6), got shape {q.shape}")
    return q


def absolute_angles(q: ArrayLike) -> Array:
    """Absolute link angles Theta_2..Theta_6 [rad] from +x toward +z, shape (..., 5)."""
    return np.cumsum(_as_q(q)[..., 1:], axis=-1)


@dataclass(frozen=True)
class PlanarPose:
    """Forward kinematics of the arm at one or many configurations.

    Attributes:
        joint_positions_in_world: (..., 6, 2) x, z [m] of joints 2..6 and the
            electrode tip, in that order.
        link_angles: (..., 5) absolute angles Theta_2..Theta_6 [rad].
    """

    joint_positions_in_world: Array
    link_angles: Array

    @property
    def tip_position_in_world(self) -> Array:
        """(..., 2) x, z of the electrode tip [m]."""
        return self.joint_positions_in_world[..., 5, :]

    @property
    def tool_angle(self) -> Array:
        """(...) angle of link 6 (the electrode axis) from +x toward +z [rad]."""
        return self.link_angles[..., 4]


def forward_kinematics(q: ArrayLike, link_lengths: ArrayLike) -> PlanarPose:
    """Closed-form FK, Eq. (4): every joint position, the tip and the tool angle.

    Args:
        q: joint coordinates, shape (6,) or (N, 6): q1 [m], q2..q6 [rad].
        link_lengths: L2..L6 [m].

    Returns:
        The planar pose; positions are in the world frame.
    """
    q = _as_q(q)
    lengths = np.asarray(link_lengths, dtype=float)
    theta = absolute_angles(q)
    steps = np.stack([lengths * np.cos(theta), lengths * np.sin(theta)], axis=-1)  # (...,5,2)
    base = np.zeros(q.shape[:-1] + (1, 2))
    base[..., 0, 1] = q[..., 0]
    points = np.concatenate([base, base + np.cumsum(steps, axis=-2)], axis=-2)
    return PlanarPose(joint_positions_in_world=points, link_angles=theta)


def tip_pose(q: ArrayLike, link_lengths: ArrayLike) -> Array:
    """Task coordinates (tip_x [m], tip_z [m], tool_angle [rad]), shape (..., 3)."""
    pose = forward_kinematics(q, link_lengths)
    return np.concatenate([pose.tip_position_in_world, pose.tool_angle[..., None]], axis=-1)


def task_jacobian(q: ArrayLike, link_lengths: ArrayLike) -> Array:
    """Jacobian d(tip_x, tip_z, tool_angle)/dq, shape (..., 3, 6).

    Column 0 is the plinth (it moves the tip straight up); column j (j = 1..5) is
    revolute joint j+1, which moves every link outboard of it.
    """
    q = _as_q(q)
    lengths = np.asarray(link_lengths, dtype=float)
    theta = absolute_angles(q)
    dx = -lengths * np.sin(theta)  # d tip_x / d Theta_k
    dz = lengths * np.cos(theta)
    # d/d theta_j = sum over k >= j of d/d Theta_k: reverse cumulative sums.
    jx = np.flip(np.cumsum(np.flip(dx, -1), -1), -1)
    jz = np.flip(np.cumsum(np.flip(dz, -1), -1), -1)
    jac = np.zeros(q.shape[:-1] + (3, 6))
    jac[..., 1, 0] = 1.0
    jac[..., 0, 1:] = jx
    jac[..., 1, 1:] = jz
    jac[..., 2, 1:] = 1.0
    return jac


def wrap_angle(angle: ArrayLike) -> Array:
    """Wrap angles [rad] to [-pi, pi) (as float64): the one angle wrap of pipeweld."""
    return (np.asarray(angle, dtype=float) + np.pi) % (2.0 * np.pi) - np.pi


def wrap_angle_float32(angle: NDArray[np.float32]) -> NDArray[np.float32]:
    """Wrap float32 angles [rad] to [-pi, pi], staying in float32: the ladder search's fast path.

    The dynamic-programming search (:mod:`pipeweld.planning.ladder`) wraps millions of
    angle differences per rung in float32; :func:`wrap_angle` would upcast them to
    float64 (twice the memory traffic). This subtracts the nearest whole turn, so an
    odd multiple of pi may come out as +pi (``wrap_angle`` gives -pi), and the result
    carries float32 rounding (~1e-7 rad), which the search's costs tolerate.
    """
    return angle - np.float32(2.0 * np.pi) * np.rint(angle * np.float32(0.5 / np.pi))
