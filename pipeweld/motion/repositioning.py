"""Time-optimal repositioning moves: a joint path through waypoints, timed by TOPP-RA.

Between welds the arm moves in free space (park -> approach, lift off -> unwind ->
park). Such a move is a geometric joint path ``q(s)`` through waypoints (a natural
cubic spline in the joint-space arc length ``s``, so a straight line for two
waypoints) timed by TOPP-RA (the ``toppra`` package, reachability analysis on a grid
of ``s``) at rest at both ends, under per-joint limits on

* the velocity ``|dq_j| <= v_j``,
* the acceleration ``|ddq_j| <= a_j``,
* and, given the robot model, the effort ``|tau_j(q, dq, ddq)| <= e_j`` with
  ``tau`` the inverse dynamics (``pin.rnea``, gravity included).

The limits hold at the grid points (collocation); between them the
piecewise-constant path acceleration (``ParametrizeConstAccel``) may exceed them by a few
per cent on a curved path (2 to 5 % on the cycle's unwind). So each move is then sampled
at :data:`DENSE_FACTOR` times its grid, and a kind of limit (velocity, acceleration,
effort) it exceeds there by more than :data:`LIMIT_SLACK` is tightened by the excess and
the move timed again (at most :data:`RETIMES` times): the limits then hold on the dense
sampling within that slack. ``dq`` is continuous, ``ddq`` is
bang-bang (it jumps where the active limit changes), as time-optimal profiles are.
The move evaluates analytically at any time (``states``), as
:class:`pipeweld.export.controller_samples.TimedMotion` asks.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.dynamics.rigid_body import rnea_effort
from pipeweld.exceptions import InfeasiblePath
from pipeweld.motion.trajectory import JointPathLike
from pipeweld.robot.model import RobotModel, pinocchio_model

if TYPE_CHECKING:
    import pinocchio as pin
    from toppra.interpolator import AbstractGeometricPath

Array = NDArray[np.float64]

#: Grid points of TOPP-RA along a move (the limits hold exactly there).
DEFAULT_GRIDPOINTS = 200
#: Dense samples per grid interval on which the limits are checked after timing.
DENSE_FACTOR = 10
#: Largest excess of a limit on the dense sampling before the move is timed again [-].
LIMIT_SLACK = 2e-3
#: Most re-timings with tightened limits.
RETIMES = 8


@dataclass(frozen=True)
class JointLimits:
    """Per-joint limits of a repositioning move (q1 in m, N; q2..q6 in rad, N m).

    Attributes:
        velocity: (6,) largest |dq| [m/s, rad/s], > 0.
        acceleration: (6,) largest |ddq| [m/s^2, rad/s^2], > 0.
        effort: (6,) largest |tau| [N, N m], > 0, or None for no effort limit.
        effort_at_speed: a speed-dependent effort limit, ``|dq| (N, 6) -> (N, 6)`` the
            largest |tau| at those joint speeds (e.g. a motor's pull-out curve through its
            gearing; inf where none), or None. TOPP-RA's constraints are fixed bounds, so
            it is held by re-timing: a move that exceeds it on the dense sampling is timed
            again with its velocity and acceleration limits lowered by the excess (slower:
            less inertial effort, more pull-out torque).
    """

    velocity: Array
    acceleration: Array
    effort: Array | None = None
    effort_at_speed: Callable[[Array], Array] | None = None

    def __post_init__(self) -> None:
        """Check that every limit is finite and > 0."""
        for name in ("velocity", "acceleration", "effort"):
            value = getattr(self, name)
            if value is None:
                continue
            value = np.asarray(value, dtype=float)
            if value.ndim != 1 or not (np.isfinite(value) & (value > 0.0)).all():
                raise ValueError(f"{name} limits: expected finite values > 0, got {value}")
            object.__setattr__(self, name, value)


@dataclass(frozen=True)
class MoveSample:
    """Joint states of a move at the times ``t`` (as pipeweld.motion.trajectory.JointStates)."""

    t: Array
    q: Array
    dq: Array
    ddq: Array


@dataclass(frozen=True)
class RepositioningMove:
    """A move timed by TOPP-RA, optionally with its acceleration ramped at both ends.

    TOPP-RA's timing ``u`` in [0, T] is bang-bang: its acceleration jumps from 0 to a
    limit at the start. With ``ramp`` = r > 0 the move runs on the warped time
    ``u = w(t)``, t in [0, T + r]: ``w' = 3 σ² - 2 σ³`` rises from 0 to 1 over
    σ = t / r in [0, 1] (and falls back symmetrically at the end), 1 in between, so
    ``ddq = q_u'' w'^2 + q_u' w''`` starts and ends at 0 and is continuous: a join at
    rest has continuous acceleration. The warp adds r to the duration.

    Attributes:
        waypoints: (K, 6) the joint positions it passes through (a path move: its two
            ends), first and last at rest.
        duration: the move's time [s] (TOPP-RA's plus ``ramp``).
        trajectory: toppra's timed path (``trajectory(t, order)``).
        ramp: the warp's ramp time r [s], at most TOPP-RA's time; 0: none.
    """

    waypoints: Array
    duration: float
    trajectory: AbstractGeometricPath
    ramp: float = 0.0

    def warp(self, t: Array) -> tuple[Array, Array, Array]:
        """TOPP-RA's time u and its first two derivatives at the move's times ``t``."""
        r, total = self.ramp, self.duration
        if r <= 0.0:
            return t, np.ones_like(t), np.zeros_like(t)
        topp = total - r  # TOPP-RA's own duration
        head, tail = np.clip(t / r, 0.0, 1.0), np.clip((total - t) / r, 0.0, 1.0)
        u = np.clip(t, r, total - r) - 0.5 * r
        u = np.where(t < r, r * (head**3 - 0.5 * head**4), u)
        u = np.where(t > total - r, topp - r * (tail**3 - 0.5 * tail**4), u)
        rate = np.where(t < r, head**2 * (3.0 - 2.0 * head), 1.0)
        rate = np.where(t > total - r, tail**2 * (3.0 - 2.0 * tail), rate)
        accel = np.where(t < r, 6.0 * head * (1.0 - head) / r, 0.0)
        accel = np.where(t > total - r, -6.0 * tail * (1.0 - tail) / r, accel)
        return u, rate, accel

    def states(self, t: ArrayLike) -> MoveSample:
        """q, dq, ddq at ``t`` [s]; before 0 and after the end, at rest at the end points."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        tc = np.clip(t, 0.0, self.duration)
        u, rate, accel = self.warp(tc)
        q = np.asarray(self.trajectory(u), dtype=float).reshape(t.size, -1)
        dq_u = np.asarray(self.trajectory(u, 1), dtype=float).reshape(t.size, -1)
        ddq_u = np.asarray(self.trajectory(u, 2), dtype=float).reshape(t.size, -1)
        dq = dq_u * rate[:, None]
        ddq = ddq_u * rate[:, None] ** 2 + dq_u * accel[:, None]
        outside = (t < 0.0) | (t > self.duration)
        q[t <= 0.0] = self.waypoints[0]
        q[t >= self.duration] = self.waypoints[-1]
        dq[outside] = 0.0
        ddq[outside] = 0.0
        return MoveSample(t=t, q=q, dq=dq, ddq=ddq)


def path_parameter(waypoints: Array) -> Array:
    """(K,) cumulative joint-space distance of the waypoints, from 0 [m, rad mixed].

    Raises:
        ValueError: when two consecutive waypoints are equal (a zero-length segment).
    """
    steps = np.linalg.norm(np.diff(waypoints, axis=0), axis=1)
    if not (steps > 0.0).all():
        raise ValueError("two consecutive waypoints are equal")
    return np.concatenate([[0.0], np.cumsum(steps)])


def time_optimal_move(
    waypoints: ArrayLike,
    limits: JointLimits,
    model: pin.Model | RobotModel | None = None,
    gridpoints: int = DEFAULT_GRIDPOINTS,
    ramp: float = 0.0,
) -> RepositioningMove:
    """Time the joint path through ``waypoints`` by TOPP-RA, at rest at both ends.

    Args:
        waypoints: (K, 6) joint positions, K >= 2, no two consecutive equal.
        limits: the velocity, acceleration and (with ``model``) effort limits.
        model: the robot's Pinocchio model for the effort limits; None: no effort limit.
        gridpoints: TOPP-RA's grid points along the path.
        ramp: acceleration ramp time at each end [s] (:class:`RepositioningMove`); 0: the
            bang-bang timing itself.

    Returns:
        The timed move.

    Raises:
        InfeasiblePath: when TOPP-RA finds no timing (e.g. gravity alone exceeds an
            effort limit somewhere on the path).
    """
    # Here, not at the top: toppra ~0.9 s more on `pipeweld --help`.
    import toppra

    way = np.asarray(waypoints, dtype=float)
    s = path_parameter(way)
    path = toppra.SplineInterpolator(s, way, bc_type="natural")
    return _timed(path, float(s[-1]), way[[0, -1]], limits, model, gridpoints, ramp)


def time_optimal_path_move(
    joint_path: JointPathLike,
    phi_from: float,
    phi_to: float,
    limits: JointLimits,
    model: pin.Model | RobotModel | None = None,
    gridpoints: int = DEFAULT_GRIDPOINTS,
    ramp: float = 0.0,
) -> RepositioningMove:
    """Time the planner's joint path ``q(phi)`` from ``phi_from`` to ``phi_to`` by TOPP-RA.

    The unwind after a weld goes back along the weld's own path, whose every sample the
    planner checked against the obstacles with the margins (the tip stays at the
    standoff, the arm winds back): only the timing is new. The path parameter is the
    seam angle travelled, ``s = |phi - phi_from|``, with the path's analytic
    derivatives (``dq/ds = ±q'(phi)``, ``d2q/ds2 = q''(phi)``).

    Args:
        joint_path: the planner's C² joint path (``evaluate(phi)``).
        phi_from: seam angle of the start [rad].
        phi_to: seam angle of the end [rad], != ``phi_from``.
        limits: the velocity, acceleration and (with ``model``) effort limits.
        model: the robot's Pinocchio model for the effort limits.
        gridpoints: TOPP-RA's grid points along the path.
        ramp: acceleration ramp time at each end [s] (:class:`RepositioningMove`).

    Raises:
        ValueError: when ``phi_to == phi_from``.
        InfeasiblePath: when TOPP-RA finds no timing.
    """
    if phi_to == phi_from:
        raise ValueError("a path move needs phi_to != phi_from")
    path = _seam_path(joint_path, float(phi_from), float(phi_to))
    ends = np.asarray(joint_path.evaluate(np.array([phi_from, phi_to])).q, dtype=float)
    return _timed(path, abs(phi_to - phi_from), ends, limits, model, gridpoints, ramp)


def _seam_path(
    joint_path: JointPathLike, phi_from: float, phi_to: float
) -> AbstractGeometricPath:
    """``q(phi_from + sign s)`` as a toppra geometric path on ``s`` in [0, |phi_to - phi_from|]."""
    # Here, not at the top: toppra ~0.9 s more on `pipeweld --help`.
    from toppra.interpolator import AbstractGeometricPath

    sign = 1.0 if phi_to > phi_from else -1.0
    length = abs(phi_to - phi_from)

    class SeamPath(AbstractGeometricPath):
        """The planner's path on the travelled seam angle."""

        def __call__(self, path_positions: Any, order: int = 0) -> Array:
            ss = np.atleast_1d(np.asarray(path_positions, dtype=float))
            sample = joint_path.evaluate(phi_from + sign * np.clip(ss, 0.0, length))
            value = (sample.q, sign * np.asarray(sample.dq_dphi), sample.d2q_dphi2)[order]
            out = np.asarray(value, dtype=float)
            return out if np.ndim(path_positions) else out[0]

        @property
        def dof(self) -> int:
            return 6

        @property
        def path_interval(self) -> Array:
            return np.array([0.0, length])

    return SeamPath()


def _timed(
    path: Any, length: float, ends: Array, limits: JointLimits,
    model: pin.Model | RobotModel | None, gridpoints: int, ramp: float = 0.0,
) -> RepositioningMove:
    """TOPP-RA on ``path`` (s in [0, length]) at rest at both ends, warped by ``ramp``."""
    effort_model = None
    if model is not None and (limits.effort is not None or limits.effort_at_speed is not None):
        effort_model = pinocchio_model(model)
    scale = np.ones(3)  # velocity, acceleration, effort
    move = _timed_once(path, length, ends, limits, scale, effort_model, gridpoints, ramp)
    for _ in range(RETIMES):
        excess = _excess(move, limits, effort_model, gridpoints)
        if (excess <= 1.0 + LIMIT_SLACK).all():
            return move
        scale = scale / np.maximum(excess[:3], 1.0)
        # slower for the pull-out curve: gravity stays, so the dynamic part must shrink more
        scale[:2] = scale[:2] / max(float(excess[3]), 1.0) ** 4
        move = _timed_once(path, length, ends, limits, scale, effort_model, gridpoints, ramp)
    over = float(_excess(move, limits, effort_model, gridpoints)[3])
    if over > 1.0 + LIMIT_SLACK:
        where = _worst_joint(move, limits, effort_model)
        raise InfeasiblePath("the speed-dependent effort limit (the motors' pull-out torque at "
                             f"speed) is exceeded even slowed down, {where}", value=over,
                             valid="motors that hold the arm against gravity at low speed")
    return move


def _worst_joint(move: RepositioningMove, limits: JointLimits, model: pin.Model | None) -> str:
    """Where the speed-dependent limit is exceeded most: joint, speed, effort, available."""
    if model is None or limits.effort_at_speed is None:
        return "nowhere"
    s = move.states(np.linspace(0.0, move.duration, 2001))
    tau = np.abs(rnea_effort(model, s.q, s.dq, s.ddq))
    avail = np.asarray(limits.effort_at_speed(np.abs(s.dq)), dtype=float)
    ratio = tau / np.where(avail > 0.0, avail, 1e-300)
    k, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    return (f"most at q{j + 1}: |effort| {tau[k, j]:.4g} against {avail[k, j]:.4g} available "
            f"at |dq| {abs(s.dq[k, j]):.4g}, {s.t[k]:.4g} s into the move")


def _excess(move: RepositioningMove, limits: JointLimits, model: pin.Model | None,
            gridpoints: int) -> Array:
    """Largest |dq|/v, |ddq|/a, |tau|/e and |tau|/e(|dq|) on a dense sampling (1: at a limit)."""
    s = move.states(np.linspace(0.0, move.duration, DENSE_FACTOR * max(gridpoints, 2) + 1))
    out = [float((np.abs(s.dq) / limits.velocity).max()),
           float((np.abs(s.ddq) / limits.acceleration).max()), 0.0, 0.0]
    if model is not None:
        tau = np.abs(rnea_effort(model, s.q, s.dq, s.ddq))
        if limits.effort is not None:
            out[2] = float((tau / limits.effort).max())
        if limits.effort_at_speed is not None:
            avail = np.asarray(limits.effort_at_speed(np.abs(s.dq)), dtype=float)
            ratio = np.where(tau > 0.0, tau / np.where(avail > 0.0, avail, 1e-300), 0.0)
            out[3] = float(ratio.max())
    return np.array(out)


def _timed_once(
    path: Any, length: float, ends: Array, limits: JointLimits, scale: Array,
    model: pin.Model | None, gridpoints: int, ramp: float,
) -> RepositioningMove:
    """TOPP-RA on ``path`` under the limits times ``scale`` (velocity, acceleration, effort)."""
    # Here, not at the top: toppra ~0.9 s more on `pipeweld --help`.
    import toppra.algorithm
    import toppra.constraint

    velocity, acceleration = scale[0] * limits.velocity, scale[1] * limits.acceleration
    bounds = [
        toppra.constraint.JointVelocityConstraint(np.column_stack([-velocity, velocity])),
        toppra.constraint.JointAccelerationConstraint(np.column_stack([-acceleration,
                                                                       acceleration])),
    ]
    if model is not None and limits.effort is not None:
        bounds.append(_effort_constraint(model, scale[2] * limits.effort))
    grid = np.linspace(0.0, length, max(int(gridpoints), 2))
    algorithm = toppra.algorithm.TOPPRA(bounds, path, gridpoints=grid,
                                        parametrizer="ParametrizeConstAccel")
    trajectory = algorithm.compute_trajectory(0.0, 0.0)
    if trajectory is None:
        raise InfeasiblePath("no timing of the repositioning move within the joint limits",
                             valid="velocity, acceleration and effort limits that gravity "
                             "alone does not exceed")
    topp = float(trajectory.duration)
    r = min(max(float(ramp), 0.0), topp)
    return RepositioningMove(waypoints=ends, duration=topp + r, trajectory=trajectory, ramp=r)


def _effort_constraint(model: pin.Model, effort: Array) -> Any:
    """TOPP-RA's joint-torque constraint with pin.rnea as the inverse dynamics."""
    # Here, not at the top: pinocchio ~0.1 s, toppra ~0.9 s more on `pipeweld --help`.
    import pinocchio as pin
    import toppra.constraint

    data = model.createData()

    def inverse_dynamics(q: Array, dq: Array, ddq: Array) -> Array:
        return np.array(pin.rnea(model, data, q, dq, ddq))

    return toppra.constraint.JointTorqueConstraint(
        inverse_dynamics, np.column_stack([-effort, effort]), np.zeros(effort.size)
    )
