"""Recursive Newton-Euler inverse dynamics written by hand, vectorised over samples.

This is the paper's §3.3, Eq. (17)-(18): Craig's outward recursion of angular
velocity, angular acceleration and linear acceleration from the base to the
tip, followed by the inward recursion of the force and moment that each joint
transmits, from the tip to the base. It is independent of Pinocchio's
``rnea`` (the tests hold the two together) and reads only the model's
constants: joint placements, joint types and axes, and link inertias.

The paper's equations have typos; what is implemented is Craig's algorithm
(Introduction to Robotics, §6.5). Deviations from the printed Eq. (17)-(18):

* (17), line 1: the paper writes the angular velocity as ``Š``; it is ω here.
* (17), line 2: the left-hand side lacks the subscript i+1; the cross term is
  ``(R ω_i) × θ̇_{i+1} Ẑ``, as printed.
* (17), line 3: the first term is printed ``Š_i × P`` (angular *velocity*, no
  frame superscript); Craig's term is the angular *acceleration* of the
  parent, expressed in the parent frame, ``ⁱω̇_i × ⁱP_{i+1}``. The symbol
  ``ṽ`` is a linear *acceleration* of the frame origin, not a velocity.
* (17) covers only revolute joints. The arm's joint 1 is prismatic, so the
  prismatic form is added: ω_{i+1} = R ω_i, ω̇_{i+1} = R ω̇_i, and
  v̇_{i+1} = R(ω̇_i × P + ω_i × (ω_i × P) + v̇_i) + 2 ω_{i+1} × ḋ Ẑ + d̈ Ẑ,
  with P the joint-moved origin.
* Gravity is not in (17); as in Craig it enters as a base acceleration
  v̇_0 = -g, so F and N below already carry the weight of each link.
* (18): the joint effort is printed ``‡_i = nᵀẐ``; it is τ_i = n_iᵀẐ_i for a
  revolute joint and f_iᵀẐ_i (a force [N]) for a prismatic joint, plus the
  rotor ``armature`` times q̈ as Pinocchio adds it. The rotations are
  ``ⁱ_{i+1}R = (ⁱ⁺¹_iR)ᵀ``; index i runs over the model's joints, and a joint
  with several children sums their forces (so kinematic trees work too).

Frames. The recursion runs in the *joint-aligned* frames i' of
:mod:`pipeweld.dynamics.chain` (joint axis = +z = Ẑ); the rotation from parent' to
child' is ``ⁱ_{i+1}R = C Rz(q)`` (revolute) or ``C`` (prismatic), ``C``
constant. The wrenches are rotated back to Pinocchio's joint frames
(comparable to ``data.f``) and to world axes.

Vectorisation: the loop runs over joints; every operation is over all N
samples at once, on the :class:`~pipeweld.dynamics.sparse_vectors.Vec3` vectors whose
constant components (mostly 0) cost nothing, so a planar arm pays only its
non-zero terms. :func:`pipeweld.dynamics.op_tape.evaluate_rows` runs the recursion
directly on the arrays or, for many samples, replays it in blocks to cut page
faults (same bits). The outputs are filled in contiguous (..., N) buffers and
returned as views with the samples first.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.dynamics.chain import Chain, chain_from_model
from pipeweld.dynamics.op_tape import evaluate_rows
from pipeweld.dynamics.sparse_vectors import (
    Z_AXIS,
    ZERO,
    Comp,
    ConstMat3,
    RotZ,
    Vec3,
    add,
    cross,
    dot,
    mul,
)
from pipeweld.exceptions import ModelError
from pipeweld.robot.model import RobotModel

if TYPE_CHECKING:
    import pinocchio as pin

__all__ = [
    "NewtonEulerResult",
    "newton_euler",
    "newton_euler_from_model",
    "newton_euler_unchecked",
]

Array = NDArray[np.float64]


@dataclass(frozen=True)
class NewtonEulerResult:
    """Inverse dynamics of N samples by the hand-coded recursion.

    Attributes:
        effort: (N, nv) joint efforts: torques [N m] of revolute joints, forces
            [N] of prismatic joints.
        spatial_force_local: (N, nj, 6) wrench transmitted through each joint
            from its parent link to its child link, (force [N], moment about the
            joint origin [N m]) in the Pinocchio joint frame; same as ``data.f[1:]``.
        force_in_world: (N, nj, 3) the force part in world axes [N], or None.
        moment_in_world: (N, nj, 3) the moment about the joint origin, world axes
            [N m], or None.
    """

    effort: Array
    spatial_force_local: Array
    force_in_world: Array | None
    moment_in_world: Array | None


def newton_euler(
    chain: Chain, q: ArrayLike, dq: ArrayLike, ddq: ArrayLike, world: bool = True
) -> NewtonEulerResult:
    """Inverse dynamics of N samples by Craig's recursion (the paper's Eq. 17-18).

    Args:
        chain: from :func:`chain_from_model`.
        q: (N, nv) joint positions [rad or m] (a single (nv,) sample is accepted).
        dq: (N, nv) joint velocities [rad/s or m/s].
        ddq: (N, nv) joint accelerations [rad/s^2 or m/s^2].
        world: also return the transmitted forces and moments in world axes.

    Returns:
        Efforts and the joint wrenches; see :class:`NewtonEulerResult`.

    Raises:
        ModelError: when an array does not have nv columns, the sample counts
            differ, or a value is not finite.
    """
    nv = chain.nv
    q, dq, ddq = (_as_samples(k, x, nv) for k, x in (("q", q), ("dq", dq), ("ddq", ddq)))
    if dq.shape[0] != q.shape[0] or ddq.shape[0] != q.shape[0]:
        raise ModelError(f"q, dq, ddq have {q.shape[0]}, {dq.shape[0]}, {ddq.shape[0]} samples")
    return newton_euler_unchecked(chain, q, dq, ddq, world)


def newton_euler_from_model(
    model: pin.Model | RobotModel,
    q: ArrayLike,
    dq: ArrayLike,
    ddq: ArrayLike,
    world: bool = True,
) -> NewtonEulerResult:
    """Convenience: :func:`newton_euler` on :func:`chain_from_model` of a Pinocchio model.

    ``model`` is a ``pinocchio.Model`` or the :class:`RobotModel` holding one.
    """
    return newton_euler(chain_from_model(model), q, dq, ddq, world=world)


def newton_euler_unchecked(
    chain: Chain, q: Array, dq: Array, ddq: Array, world: bool = True
) -> NewtonEulerResult:
    """:func:`newton_euler` on float arrays of shape (N, nv) already checked by the caller."""
    n, nv, nj = q.shape[0], chain.nv, len(chain.joints)
    effort = np.empty((nv, n))
    local = np.empty((nj, 6, n))
    rows = [*effort, *local.reshape(-1, n)]
    fw: Array | None = None
    mw: Array | None = None
    if world:
        fw, mw = np.empty((nj, 3, n)), np.empty((nj, 3, n))
        rows += [*fw.reshape(-1, n), *mw.reshape(-1, n)]

    def program(x: list) -> list[Comp]:
        return _recursion(chain, x[:nv], x[nv : 2 * nv], x[2 * nv :], world)

    # Rows of the transposed views, (nv, N): coordinate i over the samples (no copy).
    evaluate_rows(program, [*q.T, *dq.T, *ddq.T], rows)
    return NewtonEulerResult(
        effort=effort.T,
        spatial_force_local=local.transpose(2, 0, 1),
        force_in_world=None if fw is None else fw.transpose(2, 0, 1),
        moment_in_world=None if mw is None else mw.transpose(2, 0, 1),
    )


def _recursion(chain: Chain, q: list, dq: list, ddq: list, world: bool) -> list[Comp]:
    """Craig's recursion; returns the output components in order.

    ``q``, ``dq``, ``ddq`` are indexed by coordinate; their entries are (N,)
    arrays (or tape symbols). Returns the efforts (nv), the joint-frame wrenches
    (nj x 6) and, if ``world``, the world-axes forces and moments (nj x 3 each),
    as a flat list of components.
    """
    # Base (Craig): at rest, its origin accelerating at -g, which puts the weight into F.
    a_base = Vec3.const(-chain.gravity_in_world + 0.0)
    axes_base: tuple[Vec3, ...] = (Vec3(1.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0), Vec3(0.0, 0.0, 1.0))

    omega: list[Vec3] = []  # ω_i: angular velocity of link i, frame i' [rad/s]
    alpha: list[Vec3] = []  # ω̇_i: angular acceleration of link i, frame i' [rad/s^2]
    accel: list[Vec3] = []  # v̇_i: acceleration of the origin of i' minus g, frame i' [m/s^2]
    axes: list[tuple[Vec3, ...]] = []  # world x, y, z axes expressed in frame i'
    origin: list[Vec3] = []  # P_i: origin of i' in the parent' frame [m]
    rz: list[RotZ | None] = []  # Rz(q_i) of a revolute joint
    force: list[Vec3] = []  # F_i = m a_c: net force on link i, frame i' [N]
    moment: list[Vec3] = []  # N_i + P_c x F_i: net moment about the origin of i' [N m]

    # (17), outward from the base.
    for jt in chain.joints:
        i = jt.idx_v
        if jt.parent < 0:
            w_p, dw_p, a_p, ax_p = ZERO, ZERO, a_base, axes_base
        else:
            k = jt.parent
            w_p, dw_p, a_p, ax_p = omega[k], alpha[k], accel[k], axes[k]
        p = Vec3.const(jt.origin_in_parent)
        if not jt.revolute:  # a prismatic joint moves the origin along its axis
            p = p + Vec3.const(jt.axis_in_parent) * q[i]
        # (17) line 3, the bracket, in the parent' frame: ω̇_p × P + ω_p × (ω_p × P) + v̇_p
        # (printed with the angular velocity in place of ω̇_p).
        u = cross(dw_p, p) + cross(w_p, cross(w_p, p)) + a_p
        # To the child' frame: ⁱ⁺¹_iR = Rz(q)ᵀ Cᵀ.
        c_t = ConstMat3(jt.rotation_from_parent.T)
        w_r, dw_r, u_r = c_t @ w_p, c_t @ dw_p, c_t @ u
        ax = tuple(c_t @ x for x in ax_p) if world else ()
        if jt.revolute:
            r = RotZ(np.cos(q[i]), np.sin(q[i]))
            w_r, dw_r, a = r.T @ w_r, r.T @ dw_r, r.T @ u_r
            ax = tuple(r.T @ x for x in ax)
            w = w_r + Z_AXIS * dq[i]  # (17) line 1: ω = R ω_p + θ̇ Ẑ
            dw = dw_r + cross(w_r, Z_AXIS * dq[i]) + Z_AXIS * ddq[i]  # (17) line 2
        else:
            r = None
            w, dw = w_r, dw_r  # prismatic (not in the paper): ω = R ω_p, ω̇ = R ω̇_p,
            a = u_r + cross(w, Z_AXIS * (2.0 * dq[i])) + Z_AXIS * ddq[i]  # v̇ += 2ω × ḋẐ + d̈Ẑ
        com, inertia = Vec3.const(jt.com), ConstMat3(jt.inertia)
        a_c = cross(dw, com) + cross(w, cross(w, com)) + a  # (17) line 4: COM acceleration
        f_net = a_c * jt.mass  # (17) line 5: F = m v̇_c
        n_net = inertia @ dw + cross(w, inertia @ w)  # (17) line 6: N = I ω̇ + ω × I ω
        omega.append(w)
        alpha.append(dw)
        accel.append(a)
        axes.append(ax)
        origin.append(p)
        rz.append(r)
        force.append(f_net)
        moment.append(n_net + cross(com, f_net))  # (18)'s P_c × F_i, added here

    # (18), inward from the tip: f_i = F_i + Σ_children R f_child,
    # n_i = N_i + P_c × F_i + Σ_children (R n_child + P_child × R f_child).
    nj = len(chain.joints)
    effort: list[Comp] = [0.0] * chain.nv
    local: list[Comp] = [0.0] * (6 * nj)
    fw: list[Comp] = [0.0] * (3 * nj)
    mw: list[Comp] = [0.0] * (3 * nj)
    for j in range(nj - 1, -1, -1):
        jt, f, m = chain.joints[j], force[j], moment[j]
        # (18) line 3: τ = n · Ẑ (revolute) or f · Ẑ (prismatic), plus rotor armature.
        tau = m.z if jt.revolute else f.z
        effort[jt.idx_v] = add(tau, mul(ddq[jt.idx_v], jt.armature))
        basis = ConstMat3(jt.basis)  # to the Pinocchio joint frame
        local[6 * j : 6 * j + 6] = [*(basis @ f), *(basis @ m)]
        if world:
            fw[3 * j : 3 * j + 3] = [dot(x, f) for x in axes[j]]
            mw[3 * j : 3 * j + 3] = [dot(x, m) for x in axes[j]]
        if jt.parent >= 0:  # to the parent' frame: ⁱ_{i+1}R = C Rz(q)
            rz_j = rz[j]
            if rz_j is not None:
                f, m = rz_j @ f, rz_j @ m
            c = ConstMat3(jt.rotation_from_parent)
            f, m = c @ f, c @ m
            k = jt.parent
            force[k] = force[k] + f
            moment[k] = moment[k] + m + cross(origin[j], f)
    return effort + local + (fw + mw if world else [])


def _as_samples(name: str, x: ArrayLike, nv: int) -> Array:
    """``x`` as a finite (N, nv) float array (a (nv,) sample becomes one row)."""
    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[None, :]
    if x.ndim != 2 or x.shape[1] != nv:
        raise ModelError(f"{name} has shape {x.shape}; expected (N, {nv}) for this model")
    if not np.all(np.isfinite(x)):
        raise ModelError(f"{name} has non-finite values")
    return x
