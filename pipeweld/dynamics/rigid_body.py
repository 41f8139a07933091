"""Rigid-body dynamics of whole trajectories with Pinocchio (RNEA, ABA, CRBA).

The paper's §3.3 computes, along the weld, the joint efforts and the forces
that each joint carries (its Figs. 9-11, used to pick the motors). Here:

* :func:`trajectory_dynamics`: efforts by Pinocchio's ``rnea`` sample by
  sample, and the wrench each joint transmits from link i-1 to link i, in the
  joint frame (as Pinocchio's ``data.f``) and in world axes. Gravity comes
  from ``model.gravity`` (-9.81 z for :func:`pipeweld.robot.model.load_model`;
  change it with :func:`with_gravity`).
* :func:`forward_dynamics` (``aba``), :func:`mass_matrix` (``crba``),
  :func:`gravity_torques`, :func:`nonlinear_effort` and
  :func:`static_dynamics` (holding loads at rest).

Joint wrenches. Reading ``data.f`` and ``data.oMi`` from Python per sample
costs ~20 µs per sample, ~15 times the ``rnea`` call itself
(benchmarks/bench_dynamics.py). So, by default,
the wrenches come from the vectorised Newton-Euler recursion of
:mod:`pipeweld.dynamics.newton_euler` run once over all samples (the same quantities as
``data.f``; the tests hold them equal to 1e-10), and its efforts are checked
against ``rnea``'s on every call. ``wrenches="rnea"`` reads ``data.f`` per
sample instead.

Frames and units: q1 is a prismatic joint (effort = force [N]), q2..q6 are
revolute (effort = torque [N m]). World x horizontal toward the pipe, z up.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.dynamics.chain import chain_from_model
from pipeweld.dynamics.newton_euler import newton_euler_unchecked
from pipeweld.exceptions import ModelError
from pipeweld.robot.model import RobotModel, pinocchio_model

if TYPE_CHECKING:
    import pinocchio as pin

Array = NDArray[np.float64]

#: Tolerance of the per-call check of the recursion against rnea, relative to
#: max(1, largest |effort|).
SELF_CHECK_TOLERANCE = 1e-8


@dataclass(frozen=True)
class TrajectoryDynamics:
    """Inverse dynamics along N samples.

    Attributes:
        effort: (N, nv) joint efforts: q1 force [N], q2..q6 torques [N m].
        force_in_world: (N, nj, 3) force transmitted through joint i from link
            i-1 to link i, world axes [N]; ``[:, i, 0]`` horizontal x,
            ``[:, i, 2]`` vertical z (index i = 0 is joint1).
        moment_in_world: (N, nj, 3) moment transmitted through joint i, about
            the joint origin, world axes [N m].
        spatial_force_local: (N, nj, 6) the same wrench (force [N], moment
            [N m]) in the joint frame: Pinocchio's ``data.f[1:]``.
        joint_names: the nj joint names, ``joint1`` .. ``joint6`` for the arm.
    """

    effort: Array
    force_in_world: Array
    moment_in_world: Array
    spatial_force_local: Array
    joint_names: tuple[str, ...] = ()

    @property
    def horizontal_force(self) -> Array:
        """(N, nj) world-x force through each joint [N] (the paper's horizontal force)."""
        return self.force_in_world[..., 0]

    @property
    def vertical_force(self) -> Array:
        """(N, nj) world-z force through each joint [N] (the paper's vertical force)."""
        return self.force_in_world[..., 2]

    @property
    def peak_effort(self) -> Array:
        """(nv,) largest |effort| over the samples [N or N m]."""
        return np.max(np.abs(self.effort), axis=0)


def _samples(model: pin.Model, name: str, x: ArrayLike, n: int | None = None) -> Array:
    """(N, nv) float array, or raise ModelError naming the argument."""
    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[None, :]
    nv = model.nv
    if model.nq != nv:
        raise ModelError(f"model has nq = {model.nq} != nv = {nv}; pipeweld needs 1-DoF joints")
    if x.ndim != 2 or x.shape[1] != nv:
        raise ModelError(f"{name} has shape {x.shape}; expected (N, {nv}) for this model")
    if n is not None and x.shape[0] != n:
        raise ModelError(f"{name} has {x.shape[0]} samples; expected {n} like q")
    if not np.all(np.isfinite(x)):
        bad = np.argwhere(~np.isfinite(x))[0]
        raise ModelError(f"{name}[{bad[0]}, {bad[1]}] = {x[tuple(bad)]} is not finite")
    return x


def _shape_back(x: Array, one: bool) -> Array:
    return x[0] if one else x


def with_gravity(model: pin.Model | RobotModel, gravity_in_world: ArrayLike) -> pin.Model:
    """Return a copy of a Pinocchio model with another gravity vector.

    Args:
        model: ``pinocchio.Model``, or the :class:`RobotModel` holding it.
        gravity_in_world: (3,) linear gravity acceleration, world frame [m/s^2],
            e.g. ``(0, 0, -9.81)``; zeros switch gravity off.
    """
    model = pinocchio_model(model)
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    g = np.asarray(gravity_in_world, dtype=float)
    if g.shape != (3,) or not np.all(np.isfinite(g)):
        raise ModelError(f"gravity_in_world must be 3 finite numbers [m/s^2], got {g!r}")
    out = pin.Model(model)
    out.gravity = pin.Motion(g, np.zeros(3))
    return out


def rnea_effort(
    model: pin.Model | RobotModel, q: ArrayLike, dq: ArrayLike, ddq: ArrayLike
) -> Array:
    """Joint efforts tau = M(q) ddq + C(q, dq) dq + g(q) by ``pin.rnea``, (N, nv) [N, N m]."""
    model = pinocchio_model(model)
    q = _samples(model, "q", q)
    n = q.shape[0]
    return _rnea_loop(model, q, _samples(model, "dq", dq, n), _samples(model, "ddq", ddq, n))


def _rnea_loop(model: pin.Model, q: Array, dq: Array, ddq: Array) -> Array:
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    n = q.shape[0]
    data = model.createData()
    tau = np.empty((n, model.nv))
    rnea = pin.rnea
    for k in range(n):
        tau[k] = rnea(model, data, q[k], dq[k], ddq[k])
    return tau


def _wrenches_from_rnea(
    model: pin.Model, q: Array, dq: Array, ddq: Array
) -> tuple[Array, Array, Array]:
    """Per-sample ``data.f`` and ``data.oMi`` (slow path, for checks)."""
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    n, nj = q.shape[0], model.njoints - 1
    data = model.createData()
    local = np.empty((n, nj, 6))
    rot = np.empty((n, nj, 3, 3))
    for k in range(n):
        pin.rnea(model, data, q[k], dq[k], ddq[k])
        pin.forwardKinematics(model, data, q[k])
        local[k] = np.array(data.f)[1:]
        rot[k] = [data.oMi[i].rotation for i in range(1, nj + 1)]
    fw = np.einsum("njab,njb->nja", rot, local[..., :3])
    mw = np.einsum("njab,njb->nja", rot, local[..., 3:])
    return local, fw, mw


def trajectory_dynamics(
    model: pin.Model | RobotModel,
    q: ArrayLike,
    dq: ArrayLike,
    ddq: ArrayLike,
    wrenches: str = "recursion",
) -> TrajectoryDynamics:
    """Joint efforts and joint reaction wrenches along a trajectory.

    Args:
        model: ``pinocchio.Model`` of 1-DoF revolute/prismatic joints (the arm:
            joint1 prismatic z, joint2..joint6 revolute), or the :class:`RobotModel`
            holding it.
        q: (N, nv) joint positions [m, rad].
        dq: (N, nv) joint velocities [m/s, rad/s].
        ddq: (N, nv) joint accelerations [m/s^2, rad/s^2].
        wrenches: ``"recursion"`` (default, vectorised, checked against rnea)
            or ``"rnea"`` (read ``data.f`` and ``data.oMi`` per sample; slow).

    Returns:
        Efforts from ``pin.rnea`` and the wrenches; see :class:`TrajectoryDynamics`.

    Raises:
        ModelError: on arrays of the wrong shape or non-finite values, an
            unsupported joint type, or when the recursion disagrees with rnea.
    """
    model = pinocchio_model(model)
    if wrenches not in ("recursion", "rnea"):
        raise ModelError(f"wrenches={wrenches!r}; expected 'recursion' or 'rnea'")
    q = _samples(model, "q", q)
    n = q.shape[0]
    dq = _samples(model, "dq", dq, n)
    ddq = _samples(model, "ddq", ddq, n)
    effort = _rnea_loop(model, q, dq, ddq)
    if wrenches == "rnea":
        local, fw, mw = _wrenches_from_rnea(model, q, dq, ddq)
    else:
        ne = newton_euler_unchecked(chain_from_model(model), q, dq, ddq, world=True)
        scale = max(1.0, float(np.max(np.abs(effort), initial=0.0)))
        err = float(np.max(np.abs(ne.effort - effort), initial=0.0))
        if err > SELF_CHECK_TOLERANCE * scale:
            raise ModelError(
                f"Newton-Euler recursion and pin.rnea disagree by {err:.3g} "
                f"(largest effort {scale:.3g}); the model is not one the recursion reads right"
            )
        # world=True fills the world-axes wrenches (None only for world=False).
        local = ne.spatial_force_local
        fw, mw = cast("Array", ne.force_in_world), cast("Array", ne.moment_in_world)
    return TrajectoryDynamics(
        effort=effort,
        force_in_world=fw,
        moment_in_world=mw,
        spatial_force_local=local,
        joint_names=tuple(model.names[1:]),
    )


def static_dynamics(model: pin.Model | RobotModel, q: ArrayLike) -> TrajectoryDynamics:
    """Holding loads at rest (dq = ddq = 0): gravity efforts and joint reaction wrenches."""
    model = pinocchio_model(model)
    q = _samples(model, "q", q)
    zero = np.zeros_like(q)
    return trajectory_dynamics(model, q, zero, zero)


def forward_dynamics(
    model: pin.Model | RobotModel, q: ArrayLike, dq: ArrayLike, tau: ArrayLike
) -> Array:
    """Joint accelerations ddq = ``aba``(q, dq, tau), (N, nv) [m/s^2, rad/s^2].

    A single (nv,) sample gives an (nv,) result.
    """
    model = pinocchio_model(model)
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    one = np.ndim(q) == 1
    q = _samples(model, "q", q)
    n = q.shape[0]
    dq = _samples(model, "dq", dq, n)
    tau = _samples(model, "tau", tau, n)
    data = model.createData()
    ddq = np.empty((n, model.nv))
    for k in range(n):
        ddq[k] = pin.aba(model, data, q[k], dq[k], tau[k])
    return _shape_back(ddq, one)


def mass_matrix(model: pin.Model | RobotModel, q: ArrayLike) -> Array:
    """Joint-space inertia matrix M(q) by ``crba``, symmetric, (N, nv, nv) [kg, kg m, kg m^2].

    A single (nv,) sample gives an (nv, nv) result.
    """
    model = pinocchio_model(model)
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    one = np.ndim(q) == 1
    q = _samples(model, "q", q)
    data = model.createData()
    out = np.empty((q.shape[0], model.nv, model.nv))
    for k in range(q.shape[0]):
        m = pin.crba(model, data, q[k])  # fills the upper triangle
        out[k] = np.triu(m) + np.triu(m, 1).T
    return _shape_back(out, one)


def gravity_torques(model: pin.Model | RobotModel, q: ArrayLike) -> Array:
    """Efforts that hold the arm still against gravity, g(q), (N, nv) [N, N m].

    Torques [N m] of the revolute joints; the prismatic q1 entry is a force [N].

    A single (nv,) sample gives an (nv,) result.
    """
    model = pinocchio_model(model)
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    one = np.ndim(q) == 1
    q = _samples(model, "q", q)
    data = model.createData()
    out = np.empty((q.shape[0], model.nv))
    for k in range(q.shape[0]):
        out[k] = pin.computeGeneralizedGravity(model, data, q[k])
    return _shape_back(out, one)


def nonlinear_effort(model: pin.Model | RobotModel, q: ArrayLike, dq: ArrayLike) -> Array:
    """Coriolis, centrifugal and gravity efforts C(q, dq) dq + g(q), (N, nv) [N, N m]."""
    model = pinocchio_model(model)
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    one = np.ndim(q) == 1
    q = _samples(model, "q", q)
    dq = _samples(model, "dq", dq, q.shape[0])
    data = model.createData()
    out = np.empty((q.shape[0], model.nv))
    for k in range(q.shape[0]):
        out[k] = pin.nonLinearEffects(model, data, q[k], dq[k])
    return _shape_back(out, one)
