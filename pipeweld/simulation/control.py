"""Joint torque laws of the forward-dynamics simulation: gains, offsets, noise, saturation.

Torque laws (``law``), with the joint error ``e = q_d - q``:

* ``"open_loop"``: the plan's feed-forward torques ``tau_ff(t) = RNEA(q_d, q_d', q_d'')``.
  The arm is an inverted multi-pendulum under gravity, so round-off and
  truncation errors grow exponentially and the electrode drifts off the seam.
* ``"computed_torque"`` (the default): ``tau = M(q) (q_d'' + Kd e' + Kp e) + h(q, q')``,
  evaluated in one call as ``RNEA(q, q', q_d'' + Kd e' + Kp e)``.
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

Every closed law is written as ``tau = T(q, v, u)`` with the control input
``u = offset(t) - kp q - kd v + ki xi`` (``xi`` the integral of the error):
:func:`control_offsets` gives the part that depends on the desired state only,
which is evaluated for all stage times before the RK4 loop
(:mod:`pipeweld.simulation.integrators`); ``T`` is ``RNEA(q, v, u)`` for computed torque and
``M0 u`` for feed-forward + PD. Sensor noise (:func:`sensor_noise`) enters the
measured ``q, v``; saturation (:func:`torque_bounds`) clips every applied torque.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.exceptions import ConfigError, ModelError
from pipeweld.simulation.desired_trajectory import DesiredSample

Array = NDArray[np.float64]

#: Torque laws understood by :func:`pipeweld.simulation.simulator.simulate`.
LAWS = ("computed_torque", "computed_torque_pid", "feedforward_pd", "open_loop")

#: Laws that compute the torque with RNEA of the measured state.
COMPUTED_TORQUE_LAWS = ("computed_torque", "computed_torque_pid")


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


def check_law(law: str) -> None:
    """Raise ConfigError (field ``verify.law``) unless ``law`` is one of :data:`LAWS`."""
    if law not in LAWS:
        raise ConfigError("verify.law", law, "one of " + ", ".join(LAWS))


def check_noise(noise_std: float, noise_rate_std: float) -> None:
    """Raise ConfigError unless both noise stds are finite and >= 0."""
    for name, value in (("verify.noise_std", noise_std), ("verify.noise_rate_std", noise_rate_std)):
        if not (value >= 0.0 and math.isfinite(value)):
            raise ConfigError(name, value, "a finite number >= 0")


def torque_bounds(nv: int, torque_limit: float, force_limit: float) -> tuple[Array, Array]:
    """Per-joint saturation bounds ``(lo, hi)`` (nv,) [N, N m]; a limit of 0 means none.

    Joint 1 is the plinth (a force [N]); joints 2..nv are revolute (torques [N m]).

    Raises:
        ConfigError: when a limit is negative or not finite.
    """
    for name, value in (("verify.torque_limit", torque_limit), ("verify.force_limit", force_limit)):
        if not (value >= 0.0 and math.isfinite(value)):
            raise ConfigError(name, value, "a finite number >= 0 (0 = no saturation)")
    hi = np.full(nv, np.inf)
    if torque_limit > 0.0:
        hi[1:] = torque_limit
    if force_limit > 0.0:
        hi[0] = force_limit
    return -hi, hi


def sensor_noise(
    steps: int, nv: int, noise_std: float, noise_rate_std: float, seed: int, kp: float, kd: float
) -> Array:
    """Measurement noise per step, held over the step's four RK4 stages.

    Args:
        steps: number of step times (n + 1).
        nv: number of joints.
        noise_std: std of the joint position noise [m, rad].
        noise_rate_std: std of the joint velocity noise [m/s, rad/s].
        seed: seed of the generator.
        kp: position gain [1/s^2].
        kd: velocity gain [1/s].

    Returns:
        (steps, 3, nv): the q noise, the v noise and their PD term ``-(kp nq + kd nv)``.
    """
    rng = np.random.default_rng(seed)
    noise = np.empty((steps, 3, nv))
    noise[:, 0] = rng.normal(0.0, noise_std, (steps, nv))
    noise[:, 1] = rng.normal(0.0, noise_rate_std, (steps, nv))
    noise[:, 2] = -(kp * noise[:, 0] + kd * noise[:, 1])
    return noise


def control_offsets(
    law: str,
    ref: DesiredSample,
    tau_ff: Array,
    kp: float,
    kd: float,
    metric: Array | None,
    lo: Array,
    hi: Array,
) -> Array:
    """The desired-state part of the control input at each stage time.

    The control input is ``offset - kp q - kd v (+ ki xi)`` of the measured state.

    Args:
        law: one of :data:`LAWS`.
        ref: the desired state (``q, dq, ddq``, each (N, nv)) at the stage times.
        tau_ff: (N, nv) feed-forward torques at the stage times [N, N m].
        kp: position gain [1/s^2].
        kd: velocity gain [1/s].
        metric: the constant inertia M0 of ``feedforward_pd`` (else unused).
        lo: (nv,) lower saturation bounds.
        hi: (nv,) upper saturation bounds.

    Returns:
        (N, nv): computed torque ``q_d'' + kd q_d' + kp q_d``; feed-forward + PD
        ``M0^-1 tau_ff + kd q_d' + kp q_d``; open loop the (saturated) torque itself.

    Raises:
        ModelError: for ``feedforward_pd`` without ``metric``.
    """
    if law in COMPUTED_TORQUE_LAWS:
        return ref.ddq + kd * ref.dq + kp * ref.q
    if law == "feedforward_pd":
        if metric is None:
            raise ModelError("the feedforward_pd law needs the constant inertia M0 (metric)")
        return np.linalg.solve(metric, tau_ff.T).T + kd * ref.dq + kp * ref.q
    return np.clip(tau_ff, lo, hi) if bool(np.isfinite(hi).any()) else tau_ff
