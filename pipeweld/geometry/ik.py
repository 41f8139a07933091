"""Closed-form inverse kinematics of joints 4..6 (the paper's Eq. (6)-(16), corrected).

The arm has five revolute joints for three task coordinates (tip x, z and the
tool angle). Given the absolute angles of links 2 and 3 (Theta2, Theta3), joint 4
is at ``P4 = J2 + L2 u(Theta2) + L3 u(Theta3)`` with ``u(a) = (cos a, sin a)``.
The tool angle Theta6 fixes joint 6: ``P6 = tip - L6 u(Theta6)``. Links 4 and 5
then form a planar 2R chain from P4 to P6::

    B = P6 - P4 = L4 u(Theta4) + L5 u(Theta5),   theta5 = Theta5 - Theta4
    |B|^2 = K = L4^2 + L5^2 + 2 L4 L5 cos(theta5)                       (9), (10)
    sin(theta5) = sigma * sqrt(1 - cos^2(theta5)),  sigma = +-1          (11)
    Theta4 = theta2 + theta3 + theta4
           = atan2(B_z, B_x) - atan2(L5 sin theta5, L4 + L5 cos theta5)  (13)-(15)
    theta6 = Theta6 - Theta4 - theta5                                     (16)

Corrections to the paper: its K reads ``2 L2 L5 C5`` (should be ``2 L4 L5 C5``);
its Eq. (15) reads ``Atan2(S234, S234)`` (should be ``Atan2(S234, C234)``); and
(13)/(14) as printed do not follow from (7)/(8) -- the form above is derived
directly. Branches: ``elbow='up'`` is sigma = -1 (joint 5 to the left of the
directed line joint 4 -> joint 6, i.e. above it when the line points along +x),
``'down'`` is sigma = +1.

All functions are vectorised over a leading sample axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]

#: sin(theta5) sign of each elbow branch.
ELBOW_SIGN = {"up": -1.0, "down": 1.0}


def unit(angle: ArrayLike) -> Array:
    """Unit vectors (cos a, sin a), shape (..., 2)."""
    angle = np.asarray(angle, dtype=float)
    return np.stack([np.cos(angle), np.sin(angle)], axis=-1)


def normal(angle: ArrayLike) -> Array:
    """Derivative of :func:`unit` with respect to the angle: (-sin a, cos a), shape (..., 2)."""
    angle = np.asarray(angle, dtype=float)
    return np.stack([-np.sin(angle), np.cos(angle)], axis=-1)


@dataclass(frozen=True)
class TwoLinkSolution:
    """Solution of the planar 2R chain of links 4 and 5.

    Attributes:
        theta4_abs: (...) absolute angle Theta4 of link 4 [rad], in (-2 pi, 2 pi).
        theta5_rel: (...) relative elbow angle theta5 [rad], in [-pi, pi].
        elbow_sine: (...) sin(theta5); near 0 means a singular (stretched or folded) elbow.
        valid: (...) True where |B| is within the reach [|L4 - L5|, L4 + L5].
    """

    theta4_abs: Array
    theta5_rel: Array
    elbow_sine: Array
    valid: NDArray[np.bool_]


def solve_two_link(b: ArrayLike, l4: float, l5: float, sigma: float) -> TwoLinkSolution:
    """Solve ``b = L4 u(Theta4) + L5 u(Theta4 + theta5)`` for one elbow branch.

    Args:
        b: (..., 2) vector from joint 4 to joint 6 [m].
        l4: L4 [m].
        l5: L5 [m].
        sigma: +1 (elbow 'down') or -1 (elbow 'up'), the sign of sin(theta5).

    Returns:
        The angles, always finite. An out-of-reach sample is clamped to the boundary
        of the reach (stretched, theta5 = 0, when |b| > L4 + L5; folded, theta5 = +-pi,
        when |b| < |L4 - L5|), so the chain points at the nearest reachable point along
        ``b``, and is flagged invalid; so is a non-finite ``b`` (a NaN gives the angles of
        ``b = (1, 0)``; an infinite one is stretched along its direction).

    Raises:
        ValueError: when ``l4`` or ``l5`` is not a finite length > 0.
    """
    if not (l4 > 0.0 and l5 > 0.0 and np.isfinite(l4) and np.isfinite(l5)):
        raise ValueError(f"link lengths L4, L5 must be finite and > 0, got {l4!r}, {l5!r}")
    b = np.asarray(b, dtype=float)
    with np.errstate(over="ignore", invalid="ignore"):  # |b| ~ 1e200 -> k = inf: stretched
        k = b[..., 0] ** 2 + b[..., 1] ** 2
        c5 = (k - l4 * l4 - l5 * l5) / (2.0 * l4 * l5)
        valid = np.abs(c5) <= 1.0  # False where c5 is NaN (a NaN in b)
        c5 = np.clip(c5, -1.0, 1.0)
        s5 = sigma * np.sqrt(1.0 - c5 * c5)
        theta5 = np.arctan2(s5, c5)
        theta4 = np.arctan2(b[..., 1], b[..., 0]) - np.arctan2(l5 * s5, l4 + l5 * c5)
    undefined = np.isnan(theta4)  # only from a NaN in b (an inf in b has a direction)
    if undefined.any():
        theta4, theta5, s5 = (np.where(undefined, 0.0, v) for v in (theta4, theta5, s5))
    return TwoLinkSolution(theta4_abs=theta4, theta5_rel=theta5, elbow_sine=s5, valid=valid)


def joint4_position(
    joint2_in_world: ArrayLike, theta2: ArrayLike, theta3: ArrayLike, l2: float, l3: float
) -> Array:
    """x, z of joint 4 [m] from the absolute angles of links 2 and 3 [rad], shape (..., 2)."""
    return np.asarray(joint2_in_world, dtype=float) + l2 * unit(theta2) + l3 * unit(theta3)


@dataclass(frozen=True)
class ArmIK:
    """Inverse kinematics of the whole arm for given Theta2, Theta3 and tip pose.

    Attributes:
        link_angles: (N, 5) absolute angles Theta2..Theta6 [rad]; Theta4 and
            Theta5 are raw (within 2 pi of the true continuous value), Theta6 is the
            tool angle as given.
        elbow_sine: (N,) sin(theta5).
        valid: (N,) the tip pose is reachable with this Theta2, Theta3.
    """

    link_angles: Array
    elbow_sine: Array
    valid: NDArray[np.bool_]


def arm_ik(
    theta2: ArrayLike,
    theta3: ArrayLike,
    joint6_in_world: ArrayLike,
    tool_angle: ArrayLike,
    link_lengths: ArrayLike,
    joint2_in_world: ArrayLike,
    sigma: float,
) -> ArmIK:
    """Solve joints 4..6 in closed form for given absolute angles of links 2 and 3.

    Args:
        theta2: (N,) Theta2 [rad].
        theta3: (N,) Theta3 [rad].
        joint6_in_world: (N, 2) required position of joint 6 [m] (tip - L6 u(tool)).
        tool_angle: (N,) required Theta6 [rad].
        link_lengths: L2..L6 [m].
        joint2_in_world: (2,) x, z of joint 2 [m].
        sigma: elbow sign, see :data:`ELBOW_SIGN`.

    Returns:
        The absolute link angles and validity.
    """
    l2, l3, l4, l5, _ = (float(v) for v in np.asarray(link_lengths, dtype=float))
    theta2 = np.asarray(theta2, dtype=float)
    theta3 = np.asarray(theta3, dtype=float)
    p4 = joint4_position(joint2_in_world, theta2, theta3, l2, l3)
    sol = solve_two_link(np.asarray(joint6_in_world, dtype=float) - p4, l4, l5, sigma)
    tool = np.broadcast_to(np.asarray(tool_angle, dtype=float), theta2.shape)
    angles = np.stack(
        [theta2, theta3, sol.theta4_abs, sol.theta4_abs + sol.theta5_rel, tool], axis=-1
    )
    return ArmIK(link_angles=angles, elbow_sine=sol.elbow_sine, valid=sol.valid)


@dataclass(frozen=True)
class AngleDerivatives:
    """First and second derivatives of the absolute link angles along a path parameter.

    Attributes:
        d1: (N, 5) dTheta2..dTheta6 / ds.
        d2: (N, 5) d2Theta2..d2Theta6 / ds2.
    """

    d1: Array
    d2: Array


def wrist_derivatives(
    link_angles: ArrayLike,
    d_theta23: ArrayLike,
    d2_theta23: ArrayLike,
    d_joint6: ArrayLike,
    d2_joint6: ArrayLike,
    d_tool: ArrayLike,
    d2_tool: ArrayLike,
    link_lengths: ArrayLike,
) -> AngleDerivatives:
    """Analytic path derivatives of Theta4, Theta5 by implicit differentiation of the 2R chain.

    Differentiating ``P6 - P4 = L4 u(Theta4) + L5 u(Theta5)`` once and twice gives
    a 2x2 linear system ``[L4 n4, L5 n5] x = rhs`` with determinant
    ``L4 L5 sin(theta5)``.

    Args:
        link_angles: (N, 5) Theta2..Theta6 [rad] on the path.
        d_theta23: (N, 2) dTheta2/ds, dTheta3/ds.
        d2_theta23: (N, 2) second derivatives.
        d_joint6: (N, 2) dP6/ds [m].
        d2_joint6: (N, 2) d2P6/ds2 [m].
        d_tool: (N,) dTheta6/ds.
        d2_tool: (N,) d2Theta6/ds2.
        link_lengths: L2..L6 [m].

    Returns:
        Derivatives of all five absolute angles.
    """
    l2, l3, l4, l5, _ = (float(v) for v in np.asarray(link_lengths, dtype=float))
    th = np.asarray(link_angles, dtype=float)
    d23 = np.asarray(d_theta23, dtype=float)
    dd23 = np.asarray(d2_theta23, dtype=float)
    u2, u3, u4, u5 = (unit(th[:, k]) for k in range(4))
    n2, n3, n4, n5 = (normal(th[:, k]) for k in range(4))
    w2, w3 = d23[:, :1], d23[:, 1:2]
    dp4 = l2 * n2 * w2 + l3 * n3 * w3
    ddp4 = l2 * (n2 * dd23[:, :1] - u2 * w2**2) + l3 * (n3 * dd23[:, 1:2] - u3 * w3**2)
    a_col, b_col = l4 * n4, l5 * n5
    det = a_col[:, 0] * b_col[:, 1] - a_col[:, 1] * b_col[:, 0]  # = L4 L5 sin(theta5)

    def solve(rhs: Array) -> tuple[Array, Array]:
        # Singular elbow (det = 0): +-inf/nan, flagged by the caller's elbow-sine check.
        with np.errstate(divide="ignore", invalid="ignore"):
            x4 = (rhs[:, 0] * b_col[:, 1] - rhs[:, 1] * b_col[:, 0]) / det
            x5 = (a_col[:, 0] * rhs[:, 1] - a_col[:, 1] * rhs[:, 0]) / det
        return x4, x5

    w4, w5 = solve(np.asarray(d_joint6, dtype=float) - dp4)
    rhs2 = np.asarray(d2_joint6, dtype=float) - ddp4 + l4 * u4 * w4[:, None] ** 2
    rhs2 = rhs2 + l5 * u5 * w5[:, None] ** 2
    a4, a5 = solve(rhs2)
    n = th.shape[0]
    d_tool = np.broadcast_to(np.asarray(d_tool, dtype=float), (n,))
    d2_tool = np.broadcast_to(np.asarray(d2_tool, dtype=float), (n,))
    d1 = np.column_stack([d23[:, 0], d23[:, 1], w4, w5, d_tool])
    d2 = np.column_stack([dd23[:, 0], dd23[:, 1], a4, a5, d2_tool])
    return AngleDerivatives(d1=d1, d2=d2)


def relative_from_absolute(link_angles: ArrayLike) -> Array:
    """Relative joint angles theta2..theta6 from absolute Theta2..Theta6 (also for derivatives)."""
    th = np.asarray(link_angles, dtype=float)
    return np.concatenate([th[..., :1], np.diff(th, axis=-1)], axis=-1)
