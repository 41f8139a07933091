"""Forward-dynamics simulation: integrate q'' = ABA(q, q', tau) with RK4 under a torque law.

The paper verified its inverse kinematics by driving a SimMechanics model with
the joint values and plotting the tip path. Here the check goes through the
dynamics: the joint torques drive Pinocchio's articulated-body algorithm
(``pin.aba``), and a fixed-step classical Runge-Kutta (RK4) integrates the
state ``x = (q, q')`` from the planned start state.

Torque laws (``law``):

* ``"open_loop"``: the plan's feed-forward torques ``tau_ff(t) = RNEA(q_d, q_d', q_d'')``.
  The arm is an inverted multi-pendulum under gravity, so round-off and
  truncation errors grow exponentially and the electrode drifts off the seam;
  the run stops when the joint error exceeds ``divergence_threshold``.
* ``"computed_torque"`` (the default): ``tau = M(q) (q_d'' + Kd e' + Kp e) + h(q, q')``
  with ``e = q_d - q``, evaluated in one call as ``RNEA(q, q', q_d'' + Kd e' + Kp e)``.
  With an exact model the error obeys ``e'' + Kd e' + Kp e = 0`` whatever the
  gravity, so ``Kp = wn^2``, ``Kd = 2 zeta wn`` place both poles of every joint.
  At ``e = 0`` the torque equals the feed-forward torque, so this is
  "feed-forward plus PD" in the joint-space inertia metric.
* ``"computed_torque_pid"``: computed torque with integral action, the commanded
  acceleration ``q_d'' + Kd e' + Kp e + Ki int(e)``; the error obeys
  ``e^(3) + Kd e'' + Kp e' + Ki e = 0`` (poles at -wn and the PD pair), and a
  constant model error (an unknown payload) leaves no steady error.
* ``"feedforward_pd"``: ``tau = tau_ff(t) + M0 (Kp e + Kd e')`` with the constant
  inertia ``M0 = M(q_d(t_start))``: a fixed-gain PD on top of the feed-forward.
  Where ``M(q)`` differs from ``M0`` the closed-loop poles move (on the paper's
  weld the eigenvalues of ``M(q)^-1 M0`` span about 0.06 to 21), so this law
  needs a smaller step than computed torque (RK4 is stable for |lambda dt| < 2.78:
  dt <= 5 ms at wn = 10 rad/s on the paper's weld).

The control law is evaluated at every RK4 stage with the desired state at the
stage time (the desired trajectory is a callable of time, evaluated once for all
stage times before the loop). Sensor noise (optional) is drawn once per step
and held over its four stages; torque saturation (optional) clips every stage.
The plant and the controller may use different models (a model-mismatch
what-if).

The seam checks (standoff and tool-angle errors of the simulated electrode)
and the weld job's outputs are in :mod:`pipeweld.verification`.

Performance: the loop calls ``pin.aba`` (and ``pin.rnea`` for computed torque)
directly on preallocated buffers; the Python work around them is a handful of
in-place numpy operations per stage (see ``benchmarks/bench_simulate.py``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.exceptions import ConfigError, ModelError

Array = NDArray[np.float64]

#: Torque laws understood by :func:`simulate`.
LAWS = ("computed_torque", "computed_torque_pid", "feedforward_pd", "open_loop")

#: Laws that compute the torque with RNEA of the measured state.
_COMPUTED_TORQUE = ("computed_torque", "computed_torque_pid")

#: ``desired(t) -> (q, dq, ddq)``, each (len(t), 6), or an object with ``q, dq, ddq``.
Desired = Callable[[Array], Any]


@dataclass(frozen=True)
class ControlGains:
    """Joint-space PD gains as a second-order error response.

    Attributes:
        natural_frequency: wn of every joint's error dynamics [rad/s].
        damping_ratio: zeta [-] (1 = critically damped).
    """

    natural_frequency: float = 10.0
    damping_ratio: float = 1.0

    def __post_init__(self) -> None:
        """Check the gains are positive and finite."""
        for name in ("natural_frequency", "damping_ratio"):
            value = getattr(self, name)
            if not (value > 0.0 and math.isfinite(value)):
                raise ConfigError(f"verify.{name}", value, "a finite number > 0")

    @property
    def kp(self) -> float:
        """Position gain wn^2 [1/s^2]."""
        return self.natural_frequency**2

    @property
    def kd(self) -> float:
        """Velocity gain 2 zeta wn [1/s]."""
        return 2.0 * self.damping_ratio * self.natural_frequency

    def feedback_gains(self, law: str) -> tuple[float, float, float]:
        """``(kp, kd, ki)`` of a torque law [1/s^2, 1/s, 1/s^3].

        PD laws: ``s^2 + kd s + kp = s^2 + 2 zeta wn s + wn^2``. The PID law places
        a third pole at -wn: ``s^3 + kd s^2 + kp s + ki = (s + wn)(s^2 + 2 zeta wn s + wn^2)``,
        so ``kd = (2 zeta + 1) wn``, ``kp = (2 zeta + 1) wn^2``, ``ki = wn^3``. Open loop: 0.
        """
        wn, zeta = self.natural_frequency, self.damping_ratio
        if law == "open_loop":
            return 0.0, 0.0, 0.0
        if law == "computed_torque_pid":
            return (2.0 * zeta + 1.0) * wn**2, (2.0 * zeta + 1.0) * wn, wn**3
        return self.kp, self.kd, 0.0


@dataclass(frozen=True)
class DesiredSample:
    """The desired joint trajectory at times ``t``.

    Attributes:
        t: (N,) [s].
        q: (N, 6) joint positions [m, rad].
        dq: (N, 6) joint velocities [m/s, rad/s].
        ddq: (N, 6) joint accelerations [m/s^2, rad/s^2].
    """

    t: Array
    q: Array
    dq: Array
    ddq: Array


def sample_desired(desired: Desired, t: ArrayLike, nv: int = 6) -> DesiredSample:
    """Evaluate a desired-trajectory callable at times ``t`` and check its shapes.

    Args:
        desired: ``desired(t)`` returning ``(q, dq, ddq)`` or an object with
            attributes ``q, dq, ddq``, each of shape (len(t), nv).
        t: (N,) times [s].
        nv: number of joints.

    Raises:
        ModelError: when the callable returns the wrong shapes or non-finite values.
    """
    t = np.asarray(t, dtype=float)
    out = desired(t)
    if all(hasattr(out, a) for a in ("q", "dq", "ddq")):
        q, dq, ddq = out.q, out.dq, out.ddq
    else:
        q, dq, ddq = out
    arrays = [np.ascontiguousarray(a, dtype=float) for a in (q, dq, ddq)]
    for name, a in zip(("q", "dq", "ddq"), arrays, strict=True):
        if a.shape != (t.size, nv):
            raise ModelError(f"desired(t).{name} has shape {a.shape}, expected {(t.size, nv)}")
        if not np.all(np.isfinite(a)):
            raise ModelError(f"desired(t).{name} has non-finite values")
    return DesiredSample(t=t, q=arrays[0], dq=arrays[1], ddq=arrays[2])


@dataclass(frozen=True)
class SimulationResult:
    """A forward-dynamics run: the simulated state and torques at the step times.

    Attributes:
        t: (N,) step times [s]; ``t[-1]`` is the end time unless the run diverged.
        q: (N, 6) simulated joint positions [m, rad].
        dq: (N, 6) simulated joint velocities [m/s, rad/s].
        tau: (N, 6) torques applied at the step times (the first RK4 stage) [N, N m].
        q_desired: (N, 6) desired joint positions at ``t``.
        dq_desired: (N, 6) desired joint velocities at ``t``.
        tau_feedforward: (N, 6) RNEA torques of the desired trajectory at ``t``.
        law: the torque law, one of :data:`LAWS`.
        gains: the PD gains (``None`` for open loop).
        integrator: ``"rk4"``.
        dt: the integration step [s].
        completed: False when the run stopped early (diverged).
        stop_reason: why it stopped early, else ``""``.
        joint_error_integral: (N, 6) integral of the (measured) joint error from
            t_start [m s, rad s] (the PID law's integrator state).
    """

    t: Array
    q: Array
    dq: Array
    tau: Array
    q_desired: Array
    dq_desired: Array
    tau_feedforward: Array
    law: str
    gains: ControlGains | None
    integrator: str
    dt: float
    completed: bool
    stop_reason: str = ""
    joint_error_integral: Array | None = None

    @property
    def joint_error(self) -> Array:
        """(N, 6) q_desired - q [m, rad]."""
        return self.q_desired - self.q

    @property
    def stages(self) -> int:
        """Number of RK4 stages evaluated (4 per step)."""
        return 4 * (self.t.size - 1)


def _check_step(t_start: float, t_end: float, dt: float) -> tuple[int, float]:
    if not (dt > 0.0 and math.isfinite(dt)):
        raise ConfigError("verify.dt", dt, "a finite number > 0")
    if not (math.isfinite(t_start) and math.isfinite(t_end) and t_end > t_start):
        raise ConfigError("t_end", t_end, f"a finite time > t_start = {t_start}")
    n = max(1, int(math.ceil((t_end - t_start) / dt - 1e-9)))
    return n, (t_end - t_start) / n


def _torque_bounds(model: Any, torque_limit: float, force_limit: float) -> tuple[Array, Array]:
    """Per-joint saturation bounds; 0 means no limit. Joint 1 is the plinth (force)."""
    for name, value in (("verify.torque_limit", torque_limit), ("verify.force_limit", force_limit)):
        if not (value >= 0.0 and math.isfinite(value)):
            raise ConfigError(name, value, "a finite number >= 0 (0 = no saturation)")
    hi = np.full(model.nv, np.inf)
    if torque_limit > 0.0:
        hi[1:] = torque_limit
    if force_limit > 0.0:
        hi[0] = force_limit
    return -hi, hi


def simulate(
    model: Any,
    desired: Desired,
    t_start: float,
    t_end: float,
    *,
    dt: float = 0.01,
    law: str = "computed_torque",
    gains: ControlGains | None = None,
    torque_limit: float = 0.0,
    force_limit: float = 0.0,
    noise_std: float = 0.0,
    noise_rate_std: float = 0.0,
    seed: int = 0,
    plant_model: Any = None,
    divergence_threshold: float = 1.0,
    x0: ArrayLike | None = None,
    feedforward: Callable[[Array], ArrayLike] | None = None,
    chunk_steps: int = 4096,
) -> SimulationResult:
    """Integrate the arm's forward dynamics with RK4 under a torque law.

    Args:
        model: the controller's ``pin.Model`` (nq = nv); also the plant unless
            ``plant_model`` is given. Gravity comes from ``model.gravity``.
        desired: desired trajectory, ``desired(t) -> (q, dq, ddq)`` (vectorised in t).
        t_start: start time [s]; the state starts on the plan there unless ``x0``.
        t_end: end time [s].
        dt: RK4 step [s]; adjusted down so that an integer number of steps ends at t_end.
        law: one of :data:`LAWS`.
        gains: PD gains (default :class:`ControlGains`); ignored for open loop.
        torque_limit: saturation of the revolute torques [N m]; 0 = none.
        force_limit: saturation of the plinth force [N]; 0 = none.
        noise_std: std of the joint position measurement noise [m, rad].
        noise_rate_std: std of the joint velocity measurement noise [m/s, rad/s].
        seed: seed of the noise generator.
        plant_model: the simulated arm, if it differs from ``model``.
        divergence_threshold: stop when any joint error exceeds this [m, rad]
            or the state is not finite (checked every 16 steps).
        x0: initial state (q, dq) of shape (2 nv,), default the plan at t_start.
        feedforward: ``feedforward(t) -> (len(t), 6)`` torques [N, N m] replacing the
            RNEA torques of the plan (e.g. zero torque for an integrator check).
        chunk_steps: steps per chunk of the precomputed desired state (memory bound).

    Returns:
        The simulated run.

    Raises:
        ConfigError: on a bad step, law, gain, limit or noise value.
        ModelError: when a model has nq != nv or ``desired`` is malformed.
    """
    import pinocchio as pin

    plant = model if plant_model is None else plant_model
    nv = model.nv
    if model.nq != nv or plant.nq != nv or plant.nv != nv:
        raise ModelError(f"simulate needs nq == nv for controller and plant, got {model.nq}, {nv}")
    if not (isinstance(chunk_steps, int) and chunk_steps >= 1):
        raise ConfigError("chunk_steps", chunk_steps, "an integer >= 1")
    if law not in LAWS:
        raise ConfigError("verify.law", law, "one of " + ", ".join(LAWS))
    for name, value in (("verify.noise_std", noise_std), ("verify.noise_rate_std", noise_rate_std)):
        if not (value >= 0.0 and math.isfinite(value)):
            raise ConfigError(name, value, "a finite number >= 0")
    gains = gains if gains is not None else ControlGains()
    n, h = _check_step(float(t_start), float(t_end), float(dt))
    lo, hi = _torque_bounds(model, torque_limit, force_limit)
    saturate = bool(np.isfinite(hi).any())

    cdata = model.createData()
    kp, kd, ki = gains.feedback_gains(law)
    metric = None
    if law == "feedforward_pd":
        metric = pin.crba(model, cdata, sample_desired(desired, np.array([t_start]), nv).q[0])
        metric = np.triu(metric) + np.triu(metric, 1).T
    x = np.empty((n + 1, 3, nv))  # q, v and the integral of the joint error
    if x0 is None:
        start = sample_desired(desired, np.array([t_start]), nv)
        x[0, 0], x[0, 1] = start.q[0], start.dq[0]
    else:
        x0 = np.asarray(x0, dtype=float)
        if x0.shape != (2 * nv,):
            raise ModelError(f"x0 must have shape {(2 * nv,)}, got {x0.shape}")
        x[0, :2] = x0.reshape(2, nv)
    x[0, 2] = 0.0
    tau = np.empty((n + 1, nv))
    q_des = np.empty((n + 1, nv))
    dq_des = np.empty((n + 1, nv))
    tau_rec = np.empty((n + 1, nv))
    noise = None
    if law != "open_loop" and (noise_std > 0.0 or noise_rate_std > 0.0):
        rng = np.random.default_rng(seed)
        noise = np.empty((n + 1, 3, nv))
        noise[:, 0] = rng.normal(0.0, noise_std, (n + 1, nv))
        noise[:, 1] = rng.normal(0.0, noise_rate_std, (n + 1, nv))
        noise[:, 2] = -(kp * noise[:, 0] + kd * noise[:, 1])

    loop = _RK4Loop(pin, model, plant, h, (kp, kd, ki), law, lo, hi, saturate, metric)
    steps, reason = 0, ""
    # The desired state and the control offsets are evaluated chunk by chunk (bounded
    # memory, and a diverging run stops early without evaluating the rest).
    for a in range(0, n, chunk_steps):
        b = min(n, a + chunk_steps)
        # Stage times of steps a..b-1 and the end: index 2k = t_(a+k), 2k+1 = t_(a+k) + h/2.
        t_stage = t_start + h * (a + 0.5 * np.arange(2 * (b - a) + 1))
        if b == n:
            t_stage[-1] = t_end
        ref = sample_desired(desired, t_stage, nv)
        if feedforward is not None:
            tau_ff = np.ascontiguousarray(feedforward(t_stage), dtype=float)
            if tau_ff.shape != ref.q.shape or not np.all(np.isfinite(tau_ff)):
                raise ModelError(f"feedforward(t) must be finite of shape {ref.q.shape}")
        else:
            # RNEA of the plan; computed torque needs it only at the step times (the record).
            every = 2 if law in _COMPUTED_TORQUE else 1
            tau_ff = np.full_like(ref.q, np.nan)
            for j in range(0, t_stage.size, every):
                tau_ff[j] = pin.rnea(model, cdata, ref.q[j], ref.dq[j], ref.ddq[j])
        # The control input is offset + pd, where pd = -(kp q + kd v) of the measured state.
        # Computed torque: tau = RNEA(q, v, input); feed-forward + PD: tau = M0 input.
        if law in _COMPUTED_TORQUE:
            offset = ref.ddq + kd * ref.dq + kp * ref.q
        elif law == "feedforward_pd":
            offset = np.linalg.solve(metric, tau_ff.T).T + kd * ref.dq + kp * ref.q
        else:
            offset = np.clip(tau_ff, lo, hi) if saturate else tau_ff
        # Per stage time: the control offset (open loop: the torque) and the desired q.
        oq = np.stack([offset, ref.q], axis=1)
        q_des[a : b + 1] = ref.q[::2]
        dq_des[a : b + 1] = ref.dq[::2]
        tau_rec[a : b + 1] = tau_ff[::2]
        taken, reason = loop.run(
            x[a : b + 1],
            tau[a : b + 1],
            oq,
            None if noise is None else noise[a : b + 1],
            ref.q[::2],
            divergence_threshold,
            a,
        )
        steps = a + taken
        if reason:
            # The loop stopped before the torque of its last state: record it too.
            tau[steps] = loop.torque_at(
                x[steps], oq[2 * taken, 0], None if noise is None else noise[steps]
            )
            break
    t = t_start + h * np.arange(steps + 1)
    if steps == n:
        t[-1] = t_end
    return SimulationResult(
        t=t,
        q=x[: steps + 1, 0].copy(),
        dq=x[: steps + 1, 1].copy(),
        tau=tau[: steps + 1].copy(),
        q_desired=q_des[: steps + 1].copy(),
        dq_desired=dq_des[: steps + 1].copy(),
        tau_feedforward=tau_rec[: steps + 1].copy(),
        law=law,
        gains=None if law == "open_loop" else gains,
        integrator="rk4",
        dt=h,
        completed=steps == n,
        stop_reason=reason,
        joint_error_integral=x[: steps + 1, 2].copy(),
    )


def rk4_tableau(
    h: float, kp: float = 0.0, kd: float = 0.0, ki: float = 0.0
) -> tuple[Array, Array]:
    """Classical RK4 for q'' = a(q, q'), xi' = q_d - q in Runge-Kutta-Nystrom matrix form.

    ``Z`` stacks (rows) ``q, v, xi`` (the integral of the joint error), the stage
    accelerations ``a1..a4`` and, for the step's start, middle and end, the
    control offset ``u`` and the desired ``q_d``::

        Z = [q; v; xi; a1; a2; a3; a4; u0; qd0; u1; qd1; u2; qd2]

    Stage s evaluates the acceleration at ``(q_s, v_s) = W[s, :2] @ Z``;
    ``W[s, 2] @ Z = u_s - kp q_s - kd v_s + ki xi_s`` is its control input; the step
    ends at ``(q, v, xi)_new = W_end @ Z``. Since q' = v is linear this is exactly the
    classical RK4 on x = (q, v, xi)::

        v2 = v + h/2 a1, v3 = v + h/2 a2, v4 = v + h a3
        q_new = q + h/6 (v + 2 v2 + 2 v3 + v4) = q + h v + h^2/6 (a1 + a2 + a3)
        v_new = v + h/6 (a1 + 2 a2 + 2 a3 + a4)
        e_s = qd_s - q_s, xi2 = xi + h/2 e1, xi3 = xi + h/2 e2, xi4 = xi + h e3
        xi_new = xi + h/6 (e1 + 2 e2 + 2 e3 + e4)

    Args:
        h: step [s].
        kp: position gain [1/s^2].
        kd: velocity gain [1/s].
        ki: integral gain [1/s^3].

    Returns:
        ``W`` (4, 3, 13) and ``W_end`` (3, 13).
    """
    eye = np.eye(13)
    q, v, xi = eye[0], eye[1], eye[2]
    acc = eye[3:7]
    u = (eye[7], eye[9], eye[9], eye[11])
    qd = (eye[8], eye[10], eye[10], eye[12])
    qs = (
        q,
        q + 0.5 * h * v,
        q + 0.5 * h * v + 0.25 * h * h * acc[0],
        q + h * v + 0.5 * h * h * acc[1],
    )
    vs = (v, v + 0.5 * h * acc[0], v + 0.5 * h * acc[1], v + h * acc[2])
    err = [qd[s] - qs[s] for s in range(4)]
    xis = (xi, xi + 0.5 * h * err[0], xi + 0.5 * h * err[1], xi + h * err[2])
    w = np.stack(
        [np.stack([qs[s], vs[s], u[s] - kp * qs[s] - kd * vs[s] + ki * xis[s]]) for s in range(4)]
    )
    w_end = np.stack(
        [
            q + h * v + h * h / 6.0 * (acc[0] + acc[1] + acc[2]),
            v + h / 6.0 * (acc[0] + 2.0 * acc[1] + 2.0 * acc[2] + acc[3]),
            xi + h / 6.0 * (err[0] + 2.0 * err[1] + 2.0 * err[2] + err[3]),
        ]
    )
    return w, w_end


class _RK4Loop:
    """The fixed-step RK4 loop on preallocated buffers (internal, not thread-safe)."""

    def __init__(
        self,
        pin: Any,
        model: Any,
        plant: Any,
        h: float,
        gains: tuple[float, float, float],
        law: str,
        lo: Array,
        hi: Array,
        saturate: bool,
        metric: Array | None,
    ) -> None:
        self.pin, self.model, self.plant, self.h = pin, model, plant, h
        self.kp, self.kd, self.ki = gains
        self.w, self.w_end = rk4_tableau(h, *gains)
        self.law, self.lo, self.hi, self.saturate, self.metric = law, lo, hi, saturate, metric

    def torque_at(self, x: Array, offset: Array, noise: Array | None) -> Array:
        """The applied torque at one state ``x`` (3, nv), as the loop computes it at a stage.

        Args:
            x: the state (q, v, integral of the joint error).
            offset: the control offset (or the open-loop torque) at its time.
            noise: the (3, nv) measurement noise of its step, or None.
        """
        if self.law == "open_loop":
            return np.array(offset, dtype=float)
        q, v = x[0], x[1]
        if noise is not None:
            q, v = q + noise[0], v + noise[1]
        u = offset - self.kp * q - self.kd * v + self.ki * x[2]
        if self.law in _COMPUTED_TORQUE:
            tq = self.pin.rnea(self.model, self.model.createData(), q, v, u)
        else:
            tq = self.metric @ u
        return np.clip(tq, self.lo, self.hi) if self.saturate else tq

    def run(
        self,
        x: Array,
        tau: Array,
        oq: Array,
        noise: Array | None,
        q_desired_steps: Array,
        threshold: float,
        step0: int = 0,
    ) -> tuple[int, str]:
        """Fill ``x`` (n+1, 3, nv) and ``tau`` (n+1, nv) in place from ``x[0]``.

        Args:
            x: states (q, v, integral of the joint error); ``x[0]`` is the start.
            tau: applied torques, filled.
            oq: (2n+1, 2, nv) control offset (open loop: the torque) and desired q
                at the stage times.
            noise: (n+1, 3, nv) measurement noise per step (q, v, PD term), or None.
            q_desired_steps: (n+1, nv) desired q at the steps (divergence check).
            threshold: divergence threshold on the joint error [m, rad].
            step0: global index of ``x[0]`` (for the messages only).

        Returns:
            The number of steps taken and the reason for stopping early ("" if none).
        """
        z = np.zeros((13, self.model.nv))  # see rk4_tableau
        z[:3] = x[0]
        if self.law in _COMPUTED_TORQUE and noise is None and not self.saturate:
            return self._run_computed_torque(x, tau, oq, q_desired_steps, threshold, step0, z)
        aba, rnea, dot, add = self.pin.aba, self.pin.rnea, np.dot, np.add
        model, plant, w, w_end = self.model, self.plant, self.w, self.w_end
        lo, hi, saturate, metric = self.lo, self.hi, self.saturate, self.metric
        pdata, cdata = plant.createData(), model.createData()
        nv = model.nv
        n = x.shape[0] - 1
        closed = self.law != "open_loop"
        ctl = self.law in _COMPUTED_TORQUE
        st = np.empty((3, nv))  # stage q_s, v_s, control input u_s
        sq, sv, su = st[0], st[1], st[2]
        meas = np.empty((3, nv))  # measured stage state (with noise)
        mq, mv, mu = meas[0], meas[1], meas[2]
        sat = np.empty(nv)
        rows = (z[3], z[4], z[5], z[6])
        stages = ((0, 0), (1, 1), (2, 1), (3, 2))  # (stage, offset of the desired index)
        # The integrator integrates the measured error: xi_s picks up -c_s * (q noise).
        c_int = (0.0, -0.5 * self.h * self.ki, -0.5 * self.h * self.ki, -self.h * self.ki)
        noise_i = None
        for i in range(n + 1):
            if noise is not None:
                noise_i = noise[i]
            j = 2 * i
            z[7:] = oq[j : j + 3].reshape(6, nv) if i < n else np.tile(oq[j], (3, 1))
            for s, dj in stages:
                dot(w[s], z, out=st)
                if closed:
                    qm, vm, u = sq, sv, su
                    if noise_i is not None:
                        add(st, noise_i, out=meas)
                        if c_int[s]:
                            mu += c_int[s] * noise_i[0]
                        qm, vm, u = mq, mv, mu
                    tq = rnea(model, cdata, qm, vm, u) if ctl else dot(metric, u)
                    if saturate:
                        np.minimum(tq, hi, out=sat)
                        np.maximum(sat, lo, out=sat)
                        tq = sat
                else:
                    tq = oq[j + dj, 0]
                if s == 0:
                    tau[i] = tq
                    if i == n:  # the torque at the final state, for a complete record
                        return n, ""
                rows[s][:] = aba(plant, pdata, sq, sv, tq)
            xi = x[i + 1]
            dot(w_end, z, out=xi)
            if noise_i is not None and closed:
                xi[2] -= self.h * noise_i[0]  # the integral of the measured error
            z[:3] = xi
            if i % 16 == 15 or i == n - 1:
                reason = _diverged(xi, q_desired_steps[i + 1], threshold, step0 + i + 1)
                if reason:
                    return i + 1, reason
        return n, ""  # pragma: no cover (the loop returns at i == n)

    def _run_computed_torque(
        self,
        x: Array,
        tau: Array,
        oq: Array,
        q_desired_steps: Array,
        threshold: float,
        step0: int,
        z: Array,
    ) -> tuple[int, str]:
        """The common case of :meth:`run` (computed torque, no noise, no saturation), unrolled.

        Same arithmetic as the general loop, with the four stages written out.
        """
        aba, rnea, dot = self.pin.aba, self.pin.rnea, np.dot
        model, plant, w_end = self.model, self.plant, self.w_end
        w0, w1, w2, w3 = self.w
        pdata, cdata = plant.createData(), model.createData()
        nv = model.nv
        n = x.shape[0] - 1
        st = np.empty((3, nv))
        sq, sv, su = st[0], st[1], st[2]
        a1, a2, a3, a4 = z[3], z[4], z[5], z[6]
        tail = z[7:]
        oq2 = oq.reshape(-1, nv)  # rows u, qd of every stage time, interleaved
        for i in range(n):
            tail[:] = oq2[4 * i : 4 * i + 6]
            dot(w0, z, out=st)
            tq = rnea(model, cdata, sq, sv, su)
            tau[i] = tq
            a1[:] = aba(plant, pdata, sq, sv, tq)
            dot(w1, z, out=st)
            a2[:] = aba(plant, pdata, sq, sv, rnea(model, cdata, sq, sv, su))
            dot(w2, z, out=st)
            a3[:] = aba(plant, pdata, sq, sv, rnea(model, cdata, sq, sv, su))
            dot(w3, z, out=st)
            a4[:] = aba(plant, pdata, sq, sv, rnea(model, cdata, sq, sv, su))
            xi = x[i + 1]
            dot(w_end, z, out=xi)
            z[:3] = xi
            if i & 15 == 15 or i == n - 1:
                reason = _diverged(xi, q_desired_steps[i + 1], threshold, step0 + i + 1)
                if reason:
                    return i + 1, reason
        z[7:9] = oq[2 * n]
        dot(w0, z, out=st)
        tau[n] = rnea(model, cdata, sq, sv, su)  # the torque at the final state, for the record
        return n, ""


def _diverged(x: Array, q_desired: Array, threshold: float, step: int) -> str:
    """Why the state ``x`` counts as diverged at ``step``, or "" if it does not."""
    if not np.all(np.isfinite(x)):
        return f"state not finite at step {step}"
    err = float(np.max(np.abs(x[0] - q_desired)))
    if err > threshold:
        return f"joint error {err:.3g} > divergence threshold {threshold:g} at step {step}"
    return ""


@dataclass(frozen=True)
class MechanicalEnergy:
    """Kinetic, potential and total energy along a run [J]."""

    kinetic: Array
    potential: Array

    @property
    def total(self) -> Array:
        """Kinetic + potential [J]."""
        return self.kinetic + self.potential


def mechanical_energy(model: Any, q: ArrayLike, dq: ArrayLike) -> MechanicalEnergy:
    """Kinetic energy 1/2 q'^T M q' and gravity potential energy -sum m g.c [J].

    Args:
        model: ``pin.Model``; the potential uses ``model.gravity``.
        q: (N, nq) joint positions.
        dq: (N, nv) joint velocities.
    """
    import pinocchio as pin

    q = np.atleast_2d(np.asarray(q, dtype=float))
    dq = np.atleast_2d(np.asarray(dq, dtype=float))
    data = model.createData()
    kin = np.empty(q.shape[0])
    pot = np.empty(q.shape[0])
    for k in range(q.shape[0]):
        kin[k] = pin.computeKineticEnergy(model, data, q[k], dq[k])
        pot[k] = pin.computePotentialEnergy(model, data, q[k])
    return MechanicalEnergy(kinetic=kin, potential=pot)
