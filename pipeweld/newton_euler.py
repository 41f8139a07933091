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

Frames. Every joint gets a *joint-aligned* frame i': the Pinocchio joint frame
rotated by a constant ``B_i`` so that the joint axis is +z, Craig's Ẑ. The
recursion runs in those frames (the rotation from parent' to child' is then
``C_i Rz(q_i)``, with ``C_i`` constant), and the results are rotated back to
Pinocchio's joint frames (comparable to ``data.f``) and to the world frame.

Vectorisation: the loop runs over joints; every operation is over all N
samples at once. A vector is a tuple of three components, each an (N,) array
or an exact constant (mostly 0.0); products with 0 and +-1 are skipped, so a
planar arm or an axis-permutation placement costs only the non-zero terms.
The outputs are filled in contiguous (..., N) buffers and returned as views
with the samples first.

Memory. Run directly on (N,) arrays, the recursion makes a few hundred
temporaries per call; on the project's VM their page faults cost about as much
as the arithmetic. From :data:`TAPE_MIN_SAMPLES` samples on, the same code is
run once on recording symbols instead, and the recorded numpy operations are
replayed over blocks of samples into a small reused workspace (see
:func:`_replay`); the results are bit for bit those of the direct run.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.exceptions import ModelError

Array = NDArray[np.float64]
Comp = float | Array  # one component of a vector over the N samples, or a constant
Vec = tuple[Comp, Comp, Comp]

#: Constants smaller than this, relative to their vector's or matrix's size, are
#: snapped to exactly 0 (and rotation entries this close to +-1 to +-1): they are
#: rounding noise, e.g. cos(pi/2) = 6e-17 from a URDF rpy, and exact zeros let the
#: recursion skip work. The change in the results is below 1e-14 relative.
SNAP_TOLERANCE = 1e-14

_REVOLUTE_AXES = {"JointModelRX": 0, "JointModelRY": 1, "JointModelRZ": 2}
_PRISMATIC_AXES = {"JointModelPX": 0, "JointModelPY": 1, "JointModelPZ": 2}
_UNALIGNED = {"JointModelRevoluteUnaligned": True, "JointModelPrismaticUnaligned": False}


@dataclass(frozen=True)
class ChainJoint:
    """Constants of one joint and its child link, in the joint-aligned frames.

    Attributes:
        name: joint name in the model.
        parent: index of the parent joint in the chain's joint list, -1 = the base.
        revolute: True for a revolute joint (q [rad]), False for prismatic (q [m]).
        idx_v: index of the joint's coordinate in q, q̇, q̈.
        basis: B (3, 3): columns are the aligned frame's axes in the Pinocchio
            joint frame; column 2 is the joint axis.
        rotation_from_parent: C (3, 3): parent' to child' rotation at q = 0.
        origin_in_parent: (3,) joint origin in the parent' frame at q = 0 [m].
        axis_in_parent: (3,) joint axis in the parent' frame, ``C[:, 2]``.
        mass: link mass [kg].
        com: (3,) centre of mass in the child' frame [m].
        inertia: (3, 3) rotational inertia about the COM, child' axes [kg m^2].
        armature: rotor inertia added to the effort as armature * q̈ [kg m^2 or kg].
    """

    name: str
    parent: int
    revolute: bool
    idx_v: int
    basis: Array
    rotation_from_parent: Array
    origin_in_parent: Array
    axis_in_parent: Array
    mass: float
    com: Array
    inertia: Array
    armature: float


@dataclass(frozen=True)
class Chain:
    """A serial chain (or tree) of 1-DoF joints read from a Pinocchio model.

    Attributes:
        joints: one :class:`ChainJoint` per model joint 1..njoints-1, in model order.
        nv: number of coordinates (= nq).
        gravity_in_world: (3,) gravity acceleration [m/s^2].
    """

    joints: tuple[ChainJoint, ...]
    nv: int
    gravity_in_world: Array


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


def _snap(x: Array, rotation: bool = False) -> Array:
    """Copy of ``x`` with rounding noise snapped to 0 (and to +-1 for a rotation)."""
    x = np.array(x, dtype=float)
    mag = np.abs(x)
    scale = 1.0 if rotation else float(mag.max())
    x[mag <= SNAP_TOLERANCE * scale] = 0.0
    if rotation:
        ones = np.abs(mag - 1.0) <= SNAP_TOLERANCE
        x[ones] = np.copysign(1.0, x[ones])
    return x


#: Aligned bases of the +x, +y, +z axes: columns (e_{k+1}, e_{k+2}, e_k), right-handed.
_PERMUTATION_BASES = (
    ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
    ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0)),
    ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
)


def _aligned_basis(axis: Array) -> Array:
    """A right-handed orthonormal basis whose third column is the unit ``axis``."""
    k = int(np.argmax(np.abs(axis)))
    if abs(axis[k]) == 1.0:  # +-x, +-y or +-z: a signed cyclic permutation, exact
        b = np.array(_PERMUTATION_BASES[k])
        b[:, 1:] *= axis[k]
        return b
    z = axis / np.linalg.norm(axis)
    helper = np.eye(3)[int(np.argmin(np.abs(z)))]
    x = helper - (helper @ z) * z
    x /= np.linalg.norm(x)
    return _snap(np.column_stack([x, np.cross(z, x), z]), rotation=True)


def _joint_axis(jmodel, name: str) -> tuple[bool, Array]:
    """(revolute?, unit axis in the Pinocchio joint frame) of a supported joint."""
    kind = jmodel.shortname()
    if kind in _REVOLUTE_AXES:
        return True, np.eye(3)[_REVOLUTE_AXES[kind]]
    if kind in _PRISMATIC_AXES:
        return False, np.eye(3)[_PRISMATIC_AXES[kind]]
    if kind in _UNALIGNED:
        axis = np.array(jmodel.extract().axis, dtype=float)
        return _UNALIGNED[kind], axis / np.linalg.norm(axis)
    raise ModelError(
        f"joint {name!r} is a {kind}; the Newton-Euler recursion handles only "
        "revolute (RX, RY, RZ, RevoluteUnaligned) and prismatic (PX, PY, PZ, "
        "PrismaticUnaligned) joints"
    )


def chain_from_model(model) -> Chain:
    """Read the joint constants of a Pinocchio model into a :class:`Chain`.

    Args:
        model: ``pinocchio.Model`` whose joints are all 1-DoF revolute or prismatic.

    Returns:
        The chain, in joint-aligned frames.

    Raises:
        ModelError: on an unsupported joint type or when nq != nv.
    """
    bases = [np.eye(3)]  # the universe frame is the world frame
    joints = []
    for j in range(1, model.njoints):
        name = model.names[j]
        revolute, axis = _joint_axis(model.joints[j], name)
        basis = _aligned_basis(axis)
        placement = model.jointPlacements[j]
        parent = int(model.parents[j])
        b_parent = bases[parent]
        c = _snap(b_parent.T @ placement.rotation @ basis, rotation=True)
        inertia = model.inertias[j]
        joints.append(
            ChainJoint(
                name=name,
                parent=parent - 1,
                revolute=revolute,
                idx_v=int(model.idx_vs[j]),
                basis=basis,
                rotation_from_parent=c,
                origin_in_parent=_snap(b_parent.T @ placement.translation),
                axis_in_parent=c[:, 2].copy(),
                mass=float(inertia.mass),
                com=_snap(basis.T @ inertia.lever),
                inertia=_snap(basis.T @ inertia.inertia @ basis),
                armature=float(model.armature[model.idx_vs[j]]),
            )
        )
        bases.append(basis)
    if model.nq != model.nv:  # e.g. a continuous joint parsed as (cos, sin)
        raise ModelError(f"model has nq = {model.nq} != nv = {model.nv}")
    gravity = np.array(model.gravity.linear, dtype=float)
    return Chain(joints=tuple(joints), nv=model.nv, gravity_in_world=gravity)


# --------------------------------------------------------------------------- sparse components
# A vector over the N samples is a tuple of three components; each component is
# either an (N,) array or an exact Python float constant (0.0 most often). The
# helpers below skip products with 0 and +-1, so a planar arm, or a joint whose
# placement is an axis permutation, costs only the operations that are not
# identically zero. Values are the same as dense algebra up to rounding.


def _add(a: Comp, b: Comp) -> Comp:
    if type(a) is float:
        if a == 0.0:
            return b
        return a + b if type(b) is float else b + a
    if type(b) is float and b == 0.0:
        return a
    return a + b


def _sub(a: Comp, b: Comp) -> Comp:
    if type(b) is float:
        if b == 0.0:
            return a
        return a - b
    if type(a) is float and a == 0.0:
        return -b
    return a - b


def _mul(a: Comp, b: Comp) -> Comp:
    if type(b) is not float:
        if type(a) is not float:
            return a * b
        a, b = b, a
    if type(a) is float or (b != 0.0 and b != 1.0 and b != -1.0):
        return a * b
    if b == 0.0:
        return 0.0
    return a if b == 1.0 else -a


def _vadd(u: Vec, v: Vec) -> Vec:
    return (_add(u[0], v[0]), _add(u[1], v[1]), _add(u[2], v[2]))


def _vscale(u: Vec, k: Comp) -> Vec:
    return (_mul(u[0], k), _mul(u[1], k), _mul(u[2], k))


def _cross(u: Vec, v: Vec) -> Vec:
    return (
        _sub(_mul(u[1], v[2]), _mul(u[2], v[1])),
        _sub(_mul(u[2], v[0]), _mul(u[0], v[2])),
        _sub(_mul(u[0], v[1]), _mul(u[1], v[0])),
    )


def _dot(u: Vec, v: Vec) -> Comp:
    return _add(_add(_mul(u[0], v[0]), _mul(u[1], v[1])), _mul(u[2], v[2]))


def _matvec(m: list[list[float]], v: Vec) -> Vec:
    """M @ v for a constant 3x3 matrix given as nested Python floats."""
    return tuple(_dot(row, v) for row in m)  # type: ignore[return-value]


def _rotz_t(v: Vec, c: Array, s: Array) -> Vec:
    """Rz(q)ᵀ v, with c = cos q, s = sin q."""
    return (_add(_mul(c, v[0]), _mul(s, v[1])), _sub(_mul(c, v[1]), _mul(s, v[0])), v[2])


def _rotz(v: Vec, c: Array, s: Array) -> Vec:
    """Rz(q) v, with c = cos q, s = sin q."""
    return (_sub(_mul(c, v[0]), _mul(s, v[1])), _add(_mul(s, v[0]), _mul(c, v[1])), v[2])


def _floats(x: Array) -> list:
    return x.tolist()


def _as_samples(name: str, x: ArrayLike, nv: int) -> Array:
    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[None, :]
    if x.ndim != 2 or x.shape[1] != nv:
        raise ModelError(f"{name} has shape {x.shape}; expected (N, {nv}) for this model")
    if not np.all(np.isfinite(x)):
        raise ModelError(f"{name} has non-finite values")
    return x


# --------------------------------------------------------------------------- the recursion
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


def newton_euler_unchecked(
    chain: Chain, q: Array, dq: Array, ddq: Array, world: bool = True
) -> NewtonEulerResult:
    """:func:`newton_euler` on float arrays of shape (N, nv) already checked by the caller.

    From :data:`TAPE_MIN_SAMPLES` samples on, the recursion is recorded once as
    a tape of numpy operations and replayed over blocks of samples into
    reused buffers (:func:`_replay`); below, it runs directly on the arrays.
    Both give the same floating-point operations, hence the same results.
    """
    n = q.shape[0]
    # Transposed views, (nv, N): row i is coordinate i over the samples (no copy).
    qt, dqt, ddqt = q.T, dq.T, ddq.T
    nj = len(chain.joints)
    effort = np.empty((chain.nv, n))
    local = np.empty((nj, 6, n))
    fw = np.empty((nj, 3, n)) if world else None
    mw = np.empty((nj, 3, n)) if world else None
    rows = [*effort, *local.reshape(-1, n)]
    if world:
        rows += [*fw.reshape(-1, n), *mw.reshape(-1, n)]
    if n >= TAPE_MIN_SAMPLES:
        _replay(chain, world, [*qt, *dqt, *ddqt], rows)
    else:
        trig = {
            jt.idx_v: (np.cos(qt[jt.idx_v]), np.sin(qt[jt.idx_v]))
            for jt in chain.joints
            if jt.revolute
        }
        for row, comp in zip(rows, _recursion(chain, qt, dqt, ddqt, trig, world), strict=True):
            row[...] = comp
    # Outputs are contiguous (..., N) buffers, returned as views with the samples first.
    return NewtonEulerResult(
        effort=effort.T,
        spatial_force_local=local.transpose(2, 0, 1),
        force_in_world=None if fw is None else fw.transpose(2, 0, 1),
        moment_in_world=None if mw is None else mw.transpose(2, 0, 1),
    )


def _recursion(chain: Chain, qt, dqt, ddqt, trig: dict, world: bool) -> list[Comp]:
    """Craig's recursion on components; returns the output components in order.

    ``qt``, ``dqt``, ``ddqt`` are indexed by coordinate and ``trig`` maps a
    revolute coordinate to (cos q, sin q); their entries are (N,) arrays, or
    tape symbols when the recursion is being recorded. Returns the efforts
    (nv), the joint-frame wrenches (nj x 6) and, if ``world``, the world-axes
    forces and moments (nj x 3 each), as flat lists of components.
    """
    nj = len(chain.joints)
    zero: Vec = (0.0, 0.0, 0.0)
    # Base (Craig): at rest, its origin accelerating at -g, which puts the weight into F.
    a_base = tuple(float(-g) + 0.0 for g in chain.gravity_in_world)
    axes_base = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))  # world axes, base frame

    omega: list[Vec] = []  # angular velocity of link i, frame i' [rad/s]
    alpha: list[Vec] = []  # angular acceleration of link i, frame i' [rad/s^2]
    accel: list[Vec] = []  # linear acceleration of the origin of i' minus g, frame i' [m/s^2]
    axes: list[tuple[Vec, Vec, Vec]] = []  # world x, y, z axes expressed in frame i'
    waiting = [0] * nj  # children of each joint not yet visited
    for jt in chain.joints:
        if jt.parent >= 0:
            waiting[jt.parent] += 1
    origin: list[Vec] = []  # origin of i' in the parent' frame [m]
    force: list[Vec] = []
    moment: list[Vec] = []
    for jt in chain.joints:
        i = jt.idx_v
        qd, qdd = dqt[i], ddqt[i]
        if jt.parent < 0:
            w_p, dw_p, a_p, ax_p = zero, zero, a_base, axes_base
        else:
            k = jt.parent
            w_p, dw_p, a_p, ax_p = omega[k], alpha[k], accel[k], axes[k]
            waiting[k] -= 1
            if waiting[k] == 0:  # last child: free the parent's state (smaller working set)
                omega[k] = alpha[k] = accel[k] = zero
        p0 = tuple(_floats(jt.origin_in_parent))
        if jt.revolute:
            p: Vec = p0  # type: ignore[assignment]
        else:
            p = _vadd(p0, _vscale(tuple(_floats(jt.axis_in_parent)), qt[i]))  # type: ignore
        # (17) line 3, the bracket, in the parent' frame: dw_p x P + w_p x (w_p x P) + a_p
        # (printed with the angular velocity in place of dw_p).
        u = _vadd(_vadd(_cross(dw_p, p), _cross(w_p, _cross(w_p, p))), a_p)
        ct = _floats(jt.rotation_from_parent.T)
        rot = [_matvec(ct, x) for x in (w_p, dw_p, u)]
        ax = [_matvec(ct, x) for x in ax_p] if world else []
        if jt.revolute:
            c, s = trig[i]
            rot = [_rotz_t(x, c, s) for x in rot]
            ax = [_rotz_t(x, c, s) for x in ax]
            w_r, dw_r, a = rot
            # (17) line 1: w = R w_p + qd Z.
            w = (w_r[0], w_r[1], _add(w_r[2], qd))
            # (17) line 2: dw = R dw_p + (R w_p) x qd Z + qdd Z, and (R w_p) x Z = (wy, -wx, 0).
            dw = (
                _add(dw_r[0], _mul(w_r[1], qd)),
                _sub(dw_r[1], _mul(w_r[0], qd)),
                _add(dw_r[2], qdd),
            )
        else:
            w, dw, a_r = rot
            # Prismatic (not in the paper): a = R(...) + 2 w x qd Z + qdd Z.
            a = (
                _add(a_r[0], _mul(w[1], 2.0 * qd)),
                _sub(a_r[1], _mul(w[0], 2.0 * qd)),
                _add(a_r[2], qdd),
            )
        omega.append(w)
        alpha.append(dw)
        accel.append(a)
        axes.append(tuple(ax))  # type: ignore[arg-type]
        origin.append(p)
        com: Vec = tuple(_floats(jt.com))  # type: ignore[assignment]
        inertia = _floats(jt.inertia)
        # (17) line 4: COM acceleration; line 5: F = m a_c; line 6: N = I dw + w x I w.
        a_c = _vadd(_vadd(_cross(dw, com), _cross(w, _cross(w, com))), a)
        f_net = _vscale(a_c, jt.mass)
        n_net = _vadd(_matvec(inertia, dw), _cross(w, _matvec(inertia, w)))
        force.append(f_net)
        moment.append(_vadd(n_net, _cross(com, f_net)))  # (18)'s P_c x F_i, added here

    effort: list[Comp] = [0.0] * chain.nv
    local: list[Comp] = [0.0] * (6 * nj)
    fw: list[Comp] = [0.0] * (3 * nj)
    mw: list[Comp] = [0.0] * (3 * nj)
    # (18), inward from the tip: f_i = F_i + sum_children R f_child,
    # n_i = N_i + P_c x F_i + sum_children (R n_child + P_child x R f_child).
    for j in range(nj - 1, -1, -1):
        jt = chain.joints[j]
        f, m = force[j], moment[j]
        force[j] = moment[j] = zero  # free as we go (smaller working set)
        # (18) line 3: tau = n . Z (revolute) or f . Z (prismatic), plus rotor armature.
        tau = m[2] if jt.revolute else f[2]
        effort[jt.idx_v] = _add(tau, _mul(ddqt[jt.idx_v], jt.armature))
        basis = _floats(jt.basis)
        local[6 * j : 6 * j + 6] = _matvec(basis, f) + _matvec(basis, m)
        if world:
            fw[3 * j : 3 * j + 3] = [_dot(axes[j][b], f) for b in range(3)]
            mw[3 * j : 3 * j + 3] = [_dot(axes[j][b], m) for b in range(3)]
        if jt.parent >= 0:
            if jt.revolute:
                f, m = _rotz(f, *trig[jt.idx_v]), _rotz(m, *trig[jt.idx_v])
            cm = _floats(jt.rotation_from_parent)
            f, m = _matvec(cm, f), _matvec(cm, m)
            k = jt.parent
            force[k] = _vadd(force[k], f)
            moment[k] = _vadd(_vadd(moment[k], m), _cross(origin[j], f))
    return effort + local + (fw + mw if world else [])


# --------------------------------------------------------------------------- tape replay
# Run directly on (N,) arrays, the recursion allocates a few hundred temporaries
# per call; on the project's VM their page faults (glibc trims and regrows its
# heap) cost about as much as the arithmetic (measured: ~2500 faults per call
# for N = 10,000). So, for large N, the recursion is run once on symbols that
# record each numpy operation (constants already folded by the sparse helpers),
# every temporary gets a row of a small workspace that is reused as soon as the
# value is dead, and the tape is replayed block by block of samples with
# ``out=`` into those rows. Same operations in the same order: same bits.

#: From this many samples on, :func:`newton_euler_unchecked` replays a tape (recording and
#: allocating it costs ~0.5-2 ms, about a direct run of 1000-3000 samples).
TAPE_MIN_SAMPLES = 2048
#: Most samples per replayed block: the workspace (a few tens of rows) stays in cache.
TAPE_BLOCK = 4096


class _Sym:
    """A value of the recorded recursion: an input row or a temporary."""

    __slots__ = ("tape", "id")

    def __init__(self, tape: list, ident: int) -> None:
        self.tape = tape
        self.id = ident

    def _op(self, func, a, b) -> _Sym:
        out = _Sym(self.tape, -len(self.tape) - 1)  # temporaries get negative ids
        self.tape.append((func, out, a, b))
        return out

    def __add__(self, other):
        return self._op(np.add, self, other)

    def __radd__(self, other):
        return self._op(np.add, other, self)

    def __sub__(self, other):
        return self._op(np.subtract, self, other)

    def __rsub__(self, other):
        return self._op(np.subtract, other, self)

    def __mul__(self, other):
        return self._op(np.multiply, self, other)

    def __rmul__(self, other):
        return self._op(np.multiply, other, self)

    def __neg__(self):
        return self._op(np.multiply, self, -1.0)  # exact, as np.negative

    def apply(self, func) -> _Sym:
        """Record a unary ufunc, e.g. ``np.cos``."""
        return self._op(func, self, None)


def _replay(chain: Chain, world: bool, inputs: list[Array], outputs: list[Array]) -> None:
    """Record the recursion on symbols, then replay it over blocks of samples.

    Args:
        chain: the chain.
        world: include the world-axes outputs.
        inputs: rows q (nv), dq (nv), ddq (nv); cos q and sin q are computed per block.
        outputs: rows to fill, in the order :func:`_recursion` returns them.
    """
    nv = chain.nv
    tape: list = []
    syms = [_Sym(tape, k) for k in range(len(inputs))]
    trig = {
        jt.idx_v: (syms[jt.idx_v].apply(np.cos), syms[jt.idx_v].apply(np.sin))
        for jt in chain.joints
        if jt.revolute
    }
    results = _recursion(chain, syms[:nv], syms[nv : 2 * nv], syms[2 * nv :], trig, world)

    # Storage: inputs are rows of the caller's arrays; a temporary that is an
    # output is computed straight into its output row; any other temporary takes
    # a workspace row, given back when its last reader has run (liveness).
    n_in, n_out = len(inputs), len(outputs)
    slot: dict[int, int] = {}
    for k, r in enumerate(results):
        if type(r) is _Sym and r.id < 0:
            slot.setdefault(r.id, k)
    last: dict[int, int] = {}
    for step, (_, _, a, b) in enumerate(tape):
        for x in (a, b):
            if type(x) is _Sym and x.id < 0:
                last[x.id] = step
    where: dict[int, int] = {}  # temporary id -> index into the per-block rows list
    free: list[int] = []
    n_rows = 0
    program = []
    for step, (func, out, a, b) in enumerate(tape):
        if out.id not in slot and out.id not in last:
            continue  # never read and not an output
        ra, rb = _ref(a, where), _ref(b, where)
        for x in (a, b):  # operands read for the last time give their row back first
            if type(x) is _Sym and last.get(x.id) == step and x.id in where:
                if x.id not in slot:
                    free.append(where.pop(x.id))
        if out.id in slot:
            where[out.id] = n_in + slot[out.id]
        else:
            if not free:
                free.append(n_in + n_out + n_rows)
                n_rows += 1
            where[out.id] = free.pop()
        program.append((func, ra, rb, where[out.id]))
    copies = [
        (k, _ref(r, where))
        for k, r in enumerate(results)
        if not (type(r) is _Sym and r.id < 0 and slot[r.id] == k)
    ]

    n = inputs[0].shape[0]
    blocks = -(-n // TAPE_BLOCK)
    block = -(-n // blocks)  # equal blocks of at most TAPE_BLOCK samples
    work = np.empty((n_rows, block))
    for start in range(0, n, block):
        stop = min(start + block, n)
        rows = [x[start:stop] for x in inputs]
        rows += [x[start:stop] for x in outputs]
        rows += [w[: stop - start] for w in work]
        for func, a, b, o in program:
            if b is None:
                func(rows[a], out=rows[o])
            else:
                func(
                    a if type(a) is float else rows[a],
                    b if type(b) is float else rows[b],
                    out=rows[o],
                )
        for k, ref in copies:
            rows[n_in + k][...] = ref if type(ref) is float else rows[ref]


def _ref(x, where: dict[int, int]):
    """Operand reference: a float constant, or an index into the per-block rows."""
    if x is None:
        return None
    if type(x) is not _Sym:
        return float(x)
    return x.id if x.id >= 0 else where[x.id]


def newton_euler_from_model(
    model, q: ArrayLike, dq: ArrayLike, ddq: ArrayLike, world: bool = True
) -> NewtonEulerResult:
    """Convenience: :func:`newton_euler` on :func:`chain_from_model` of a Pinocchio model."""
    return newton_euler(chain_from_model(model), q, dq, ddq, world=world)
