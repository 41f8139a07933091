"""Joint efforts of the planar arm in closed form, vectorised over many poses.

Every joint axis of links 2..6 is normal to the arm plane, so the efforts about
the axes are those of a planar chain (offsets along the axes, as in a stacked
construction, change only the loads about the in-plane axes). With absolute link
angles Theta_k, angular rates w_k and accelerations a_k, joint k at J_k, link k a
uniform bar of mass m_k, centre of mass c_k = J_k + (L_k / 2) u(Theta_k) and
inertia I_k about it (plus the axial inertia of the housing it carries), the housing
of joint k+1 a point mass h_k at J_{k+1} on link k, the armature A_j of joint j
(:mod:`pipeweld.robot.mass_properties`) and a point mass m_t at the tip, the effort at
joint j is::

    tau_j = sum_{k >= j} [ (c_k - J_j) x m_k (acc(c_k) + g z) + I_k a_k
                           + (J_{k+1} - J_j) x h_k (acc(J_{k+1}) + g z) ]
            + (tip - J_j) x m_t (acc(tip) + g z) + A_j (a_j - a_{j-1})

with the planar cross product ``r x F = r_x F_z - r_z F_x`` (positive from x toward
z, the joints' positive sense) and ``acc(J_{k+1}) = acc(J_k) + L_k (n_k a_k - u_k w_k^2)``.
At rest this is the gravity effort ``tau_j = g [sum_{k>=j} m_k (x(c_k) - x(J_j)) +
h_k (x(J_{k+1}) - x(J_j)) + m_t (x(tip) - x(J_j))]``, which needs only the joints' x
(:func:`gravity_efforts`, :func:`gravity_efforts_by_joint`).

Along the weld, ``w = Theta'(phi) phi_dot`` and ``a = Theta''(phi) phi_dot^2 +
Theta'(phi) phi_ddot``. The tests check both forms against Pinocchio's RNEA.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.robot.link_sections import link_sections
from pipeweld.robot.mass_properties import mass_properties
from pipeweld.robot.model import STANDARD_GRAVITY as GRAVITY

Array = NDArray[np.float64]


@dataclass(frozen=True)
class PlanarArm:
    """Mass properties of links 2..6 (bars with their COM at mid-length), housings, tip.

    Attributes:
        lengths: (5,) L2..L6 [m].
        masses: (5,) m2..m6 of the bars [kg].
        inertias: (5,) rotary inertia of each link normal to the plane: its bar's about the
            bar's centre of mass plus the axial inertia of the housing it carries at its far
            end [kg m^2].
        tip_mass: point mass at the electrode tip [kg].
        end_masses: (5,) point mass link k carries at its far end J_{k+1}: the housing of
            joint k+1 (joints 3..6; 0 for link 6) [kg]. Default none.
        armature: (5,) armature of joints 2..6, tau_j += armature_j * q''_j [kg m^2].
    """

    lengths: Array
    masses: Array
    inertias: Array
    tip_mass: float
    end_masses: Array = field(default_factory=lambda: np.zeros(5))
    armature: Array = field(default_factory=lambda: np.zeros(5))


def planar_arm(cfg: Config) -> PlanarArm:
    """The arm of ``cfg`` from its mass model (:func:`pipeweld.robot.mass_properties`)."""
    mp = mass_properties(cfg)
    lengths = np.array([b.length for b in mp.bars])
    masses = np.array([b.mass for b in mp.bars])
    end_masses = np.append(mp.housing_masses[2:], 0.0)
    inertias = np.array([b.inertia[2] for b in mp.bars]) + np.append(
        mp.housing_axial_inertias[2:], 0.0)
    return PlanarArm(lengths=lengths, masses=masses, inertias=inertias, tip_mass=mp.tip_mass,
                     end_masses=end_masses, armature=mp.armature[1:])


def effort_weights(cfg: Config) -> Array:
    """Weights of the efforts of joints 2..6 in the least-effort objective, (5,) [-].

    ``planner.effort_weights`` when given; otherwise each joint's weight is the
    link-root section modulus of link 2 over that of the link it drives, so the
    weighted effort is the link-root bending stress in units of joint 2's effort.
    With robot.profiles = [] all links share one section, so the weights are all 1.
    """
    given = cfg.planner.effort_weights
    if given:
        return np.asarray(given, dtype=float)
    if not cfg.robot.profiles:
        return np.ones(5)
    modulus = link_sections(cfg).z_strong  # Z = I / (h/2) per link
    return modulus[0] / modulus


def gravity_efforts(arm: PlanarArm, joints_x: ArrayLike) -> Array:
    """Static efforts of joints 2..6 [N m] from the x of joints 2..6 and the tip.

    Args:
        arm: the mass properties.
        joints_x: (..., 6) x of joints 2..6 and of the tip [m].

    Returns:
        (..., 5) efforts tau_2..tau_6 holding the arm against gravity.
    """
    x = np.asarray(joints_x, dtype=float)
    tau = gravity_efforts_by_joint(arm, [x[..., k] for k in range(6)], x.shape[:-1], float)
    return np.moveaxis(tau, 0, -1)


def gravity_efforts_by_joint(
    arm: PlanarArm, joints_x: Sequence[ArrayLike], shape: tuple[int, ...], dtype: type
) -> NDArray[Any]:
    """(5, ...) gravity efforts of joints 2..6 [N m], each joint's x at its own shape.

    tau_j = g (A_j - M_j x_j), with A_j = sum_{k>=j} m_k x(c_k) + m_t x_tip and
    M_j = sum_{k>=j} m_k + m_t, summed from the tip inward. Each term is evaluated at the
    shape its x has and broadcast only into the result, so a grid of poses whose inner
    links do not change along one axis is cheap (the planner's ladder).

    Args:
        arm: the mass properties.
        joints_x: six arrays, x of joints 2..6 and of the tip [m], broadcastable to shape.
        shape: the poses' shape.
        dtype: the result's dtype (the planner's nodes are float32).
    """
    x = [np.asarray(v, dtype=float) for v in joints_x]
    out: NDArray[Any] = np.empty((5,) + tuple(shape), dtype=dtype)
    moment: Any = arm.tip_mass * x[5]
    mass = arm.tip_mass
    for j in range(4, -1, -1):
        moment = moment + arm.masses[j] * 0.5 * (x[j] + x[j + 1])
        mass = mass + arm.masses[j]
        if arm.end_masses[j] != 0.0:  # a housing at J_{j+3} (skipped: the ladder's grids)
            moment = moment + arm.end_masses[j] * x[j + 1]
            mass = mass + arm.end_masses[j]
        out[j] = GRAVITY * (moment - mass * x[j])
    return out


def _cross(r: Array, f: Array) -> Array:
    return r[..., 0] * f[..., 1] - r[..., 1] * f[..., 0]


def planar_efforts(
    arm: PlanarArm, joint2_in_world: ArrayLike, angles: ArrayLike, rates: ArrayLike,
    accelerations: ArrayLike,
) -> Array:  # fmt: skip
    """Efforts of joints 2..6 [N m] of the moving arm (inverse dynamics in closed form).

    Args:
        arm: the mass properties.
        joint2_in_world: (2,) x, z of joint 2 [m] (fixed: q1 does not move on the weld).
        angles: (N, 5) absolute angles Theta2..Theta6 [rad].
        rates: (N, 5) their rates [rad/s].
        accelerations: (N, 5) their accelerations [rad/s^2].

    Returns:
        (N, 5) efforts tau_2..tau_6.
    """
    th = np.asarray(angles, dtype=float)
    w = np.asarray(rates, dtype=float)
    a = np.asarray(accelerations, dtype=float)
    u = np.stack([np.cos(th), np.sin(th)], axis=-1)  # (N, 5, 2)
    n = np.stack([-u[..., 1], u[..., 0]], axis=-1)
    tangential = n * a[..., None] - u * (w**2)[..., None]  # acc. per unit length
    length = arm.lengths[:, None]
    steps = u * length
    joints = np.concatenate(
        [np.zeros(th.shape[:-1] + (1, 2)), np.cumsum(steps, axis=-2)], axis=-2
    ) + np.asarray(joint2_in_world, dtype=float)  # (N, 6, 2): joints 2..6, tip
    acc_joint = np.concatenate(
        [np.zeros(th.shape[:-1] + (1, 2)), np.cumsum(tangential * length, axis=-2)], axis=-2
    )
    com = joints[..., :5, :] + 0.5 * steps
    acc_com = acc_joint[..., :5, :] + 0.5 * tangential * length
    up = np.array([0.0, GRAVITY])
    force_com = arm.masses[:, None] * (acc_com + up)  # (N, 5, 2)
    force_tip = arm.tip_mass * (acc_joint[..., 5, :] + up)  # (N, 2)
    force_end = arm.end_masses[:, None] * (acc_joint[..., 1:, :] + up)  # (N, 5, 2) at J_{k+1}
    relative = a - np.concatenate([np.zeros(a.shape[:-1] + (1,)), a[..., :-1]], axis=-1)
    tau = np.empty(th.shape)
    for j in range(5):
        r_com = com[..., j:, :] - joints[..., j : j + 1, :]
        r_end = joints[..., j + 1 :, :] - joints[..., j : j + 1, :]
        r_tip = joints[..., 5, :] - joints[..., j, :]
        tau[..., j] = (
            _cross(r_com, force_com[..., j:, :]).sum(axis=-1)
            + _cross(r_end, force_end[..., j:, :]).sum(axis=-1)
            + (arm.inertias[j:] * a[..., j:]).sum(axis=-1)
            + _cross(r_tip, force_tip)
            + arm.armature[j] * relative[..., j]
        )
    return tau


def weighted_peak(efforts: ArrayLike, weights: ArrayLike) -> Array:
    """(...) the largest weighted effort max_j w_j |tau_j| over joints 2..6 [N m]."""
    return np.max(np.abs(np.asarray(efforts, dtype=float)) * np.asarray(weights), axis=-1)
