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

Vectorisation: the loop runs over joints; every vector is a (3, N) array over
the N samples, every operation is over all samples at once. The products are
written out component by component, summed left to right (no BLAS): the order
of the operations, and so the bits, do not depend on the numpy build.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.dynamics.chain import Chain, chain_from_model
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
    # Rows of the transposed views, (nv, N): coordinate i over the samples (no copy).
    links = _outward(chain, q.T, dq.T, ddq.T, world)
    effort, local, fw, mw = _inward(chain, links, ddq.T, world)
    return NewtonEulerResult(
        effort=effort.T,
        spatial_force_local=local.transpose(2, 0, 1),
        force_in_world=None if fw is None else fw.transpose(2, 0, 1),
        moment_in_world=None if mw is None else mw.transpose(2, 0, 1),
    )


@dataclass
class _Link:
    """What the outward recursion gives for one link, every vector (3, N) in its frame i'.

    Attributes:
        origin: P_i, origin of i' in the parent' frame [m].
        cos_sin: (cos q_i, sin q_i) of a revolute joint, else None.
        axes: world x, y, z axes expressed in frame i' (empty unless world axes are asked).
        force: F_i = m a_c, net force on the link [N].
        moment: N_i + P_c x F_i, net moment about the origin of i' [N m].
    """

    origin: Array
    cos_sin: tuple[Array, Array] | None
    axes: list[Array]
    force: Array
    moment: Array


def _outward(chain: Chain, q: Array, dq: Array, ddq: Array, world: bool) -> list[_Link]:
    """(17), outward from the base: each link's velocities, accelerations and net loads.

    ``q``, ``dq``, ``ddq`` are (nv, N): row i is coordinate i over the samples.
    """
    n = q.shape[1]
    zero = np.zeros((3, n))
    # Base (Craig): at rest, its origin accelerating at -g, which puts the weight into F.
    axes = [_const(e, n) for e in np.eye(3)]
    base = (zero, zero, _const(-chain.gravity_in_world + 0.0, n), axes)
    state: list[tuple[Array, Array, Array, list[Array]]] = []  # (ω, ω̇, v̇, world axes)
    links: list[_Link] = []
    for jt in chain.joints:
        i = jt.idx_v
        w_p, dw_p, a_p, ax_p = base if jt.parent < 0 else state[jt.parent]
        p = _const(jt.origin_in_parent, n)
        if not jt.revolute:  # a prismatic joint moves the origin along its axis
            p = p + _const(jt.axis_in_parent, n) * q[i]
        # (17) line 3, the bracket, in the parent' frame: ω̇_p × P + ω_p × (ω_p × P) + v̇_p
        # (printed with the angular velocity in place of ω̇_p).
        u = _cross(dw_p, p) + _cross(w_p, _cross(w_p, p)) + a_p
        # To the child' frame: ⁱ⁺¹_iR = Rz(q)ᵀ Cᵀ.
        c_t = jt.rotation_from_parent.T
        w_r, dw_r, a = _rotate(c_t, w_p), _rotate(c_t, dw_p), _rotate(c_t, u)
        ax = [_rotate(c_t, x) for x in ax_p] if world else []
        z_dq, z_ddq = _along_z(dq[i]), _along_z(ddq[i])
        cos_sin = None
        if jt.revolute:
            cos_sin = np.cos(q[i]), np.sin(q[i])
            w_r, dw_r, a = (_rotate_z(cos_sin, x, inverse=True) for x in (w_r, dw_r, a))
            ax = [_rotate_z(cos_sin, x, inverse=True) for x in ax]
            w = w_r + z_dq  # (17) line 1: ω = R ω_p + θ̇ Ẑ
            dw = dw_r + _cross(w_r, z_dq) + z_ddq  # (17) line 2
        else:  # prismatic (not in the paper): ω = R ω_p, ω̇ = R ω̇_p, v̇ += 2ω × ḋẐ + d̈Ẑ
            w, dw = w_r, dw_r
            a = a + _cross(w, _along_z(2.0 * dq[i])) + z_ddq
        com = _const(jt.com, n)
        a_c = _cross(dw, com) + _cross(w, _cross(w, com)) + a  # (17) line 4: COM acceleration
        f_net = a_c * jt.mass  # (17) line 5: F = m v̇_c
        n_net = _rotate(jt.inertia, dw) + _cross(w, _rotate(jt.inertia, w))  # (17) line 6
        state.append((w, dw, a, ax))
        # (18)'s P_c × F_i is added to the moment here.
        links.append(_Link(p, cos_sin, ax, f_net, n_net + _cross(com, f_net)))
    return links


def _inward(
    chain: Chain, links: list[_Link], ddq: Array, world: bool
) -> tuple[Array, Array, Array | None, Array | None]:
    """(18), inward from the tip: efforts (nv, N), joint-frame wrenches (nj, 6, N), world ones.

    f_i = F_i + Σ_children R f_child, n_i = N_i + P_c × F_i + Σ_children (R n_child +
    P_child × R f_child). The world-axes forces and moments (nj, 3, N) are None unless
    ``world``.
    """
    nj, n = len(chain.joints), ddq.shape[1]
    force = [link.force for link in links]
    moment = [link.moment for link in links]
    effort, local = np.empty((chain.nv, n)), np.empty((nj, 6, n))
    fw, mw = (np.empty((nj, 3, n)), np.empty((nj, 3, n))) if world else (None, None)
    for j in range(nj - 1, -1, -1):
        jt, link, f, m = chain.joints[j], links[j], force[j], moment[j]
        # (18) line 3: τ = n · Ẑ (revolute) or f · Ẑ (prismatic), plus rotor armature.
        effort[jt.idx_v] = (m[2] if jt.revolute else f[2]) + ddq[jt.idx_v] * jt.armature
        local[j, :3], local[j, 3:] = _rotate(jt.basis, f), _rotate(jt.basis, m)
        if fw is not None and mw is not None:
            fw[j] = [_dot(x, f) for x in link.axes]
            mw[j] = [_dot(x, m) for x in link.axes]
        if jt.parent >= 0:  # to the parent' frame: ⁱ_{i+1}R = C Rz(q)
            if link.cos_sin is not None:
                f, m = _rotate_z(link.cos_sin, f), _rotate_z(link.cos_sin, m)
            f, m = _rotate(jt.rotation_from_parent, f), _rotate(jt.rotation_from_parent, m)
            k = jt.parent
            force[k] = force[k] + f
            moment[k] = moment[k] + m + _cross(link.origin, f)
    return effort, local, fw, mw


def _const(v: Array, n: int) -> Array:
    """A constant 3-vector repeated over the n samples, (3, n)."""
    return np.repeat(np.asarray(v, dtype=float)[:, None], n, axis=1)


def _along_z(x: Array) -> Array:
    """The (3, N) vector x Ẑ = (0, 0, x)."""
    return np.stack([np.zeros_like(x), np.zeros_like(x), x])


def _dot(u: Array, v: Array) -> Array:
    """The dot product u · v over the samples, (N,)."""
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def _cross(u: Array, v: Array) -> Array:
    """The cross product u × v over the samples, (3, N)."""
    return np.stack(
        [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    )


def _rotate(m: Array, v: Array) -> Array:
    """A constant 3x3 matrix times v, (3, N)."""
    return np.stack([m[r, 0] * v[0] + m[r, 1] * v[1] + m[r, 2] * v[2] for r in range(3)])


def _rotate_z(cos_sin: tuple[Array, Array], v: Array, inverse: bool = False) -> Array:
    """Rz(q) v, or Rz(q)ᵀ v if ``inverse``, given (cos q, sin q) over the samples."""
    c, s = cos_sin
    if inverse:
        return np.stack([c * v[0] + s * v[1], c * v[1] - s * v[0], v[2]])
    return np.stack([c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]])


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
