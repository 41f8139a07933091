"""Tests of the forward-dynamics verification (pipeweld.simulate).

The integrator is checked against a hand-written classical RK4 on x = (q, v),
against energy conservation (and the 4th-order convergence of the energy
drift), and against the closed-form error response of computed-torque control.
The weld verification against the seam is in tests/test_verification.py.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from pipeweld.exceptions import ConfigError, ModelError
from pipeweld.model import load_model
from pipeweld.simulate import ControlGains, mechanical_energy, simulate

Q0 = np.array([3.45, 0.4, -0.8, 1.2, 0.5, -0.3])  # a stretched-out pose [m, rad]
AMP = np.array([0.0, 0.2, 0.3, -0.2, 0.1, 0.3])  # [m, rad]
OMEGA = 1.3  # [rad/s]


def sine_desired(t):
    """A smooth desired trajectory q0 + A sin(w t) with exact rates."""
    t = np.asarray(t)[:, None]
    return (
        Q0 + AMP * np.sin(OMEGA * t),
        AMP * OMEGA * np.cos(OMEGA * t),
        -AMP * OMEGA**2 * np.sin(OMEGA * t),
    )


def hold(q):
    n = q.size
    return lambda t: (np.tile(q, (t.size, 1)), np.zeros((t.size, n)), np.zeros((t.size, n)))


def zero_torque(n):
    return lambda t: np.zeros((t.size, n))


@pytest.fixture(scope="module")
def model(paper_robot):
    return paper_robot.model


@pytest.fixture(scope="module")
def arm_without_plinth(model):
    """The paper's arm with the plinth locked at Q0[0] (5 revolute joints, gravity on)."""
    return pin.buildReducedModel(model, [1], Q0)


# --------------------------------------------------------------------------- integrator
def test_one_step_is_classical_rk4_on_aba(model):
    rng = np.random.default_rng(3)
    x0 = np.concatenate([Q0 + rng.normal(0, 0.1, 6), rng.normal(0, 0.5, 6)])
    h = 0.05  # [s]
    torque = rng.normal(0, 20.0, 6)
    res = simulate(
        model, hold(Q0), 0.0, 2 * h, dt=h, law="open_loop", x0=x0,
        feedforward=lambda t: np.tile(torque, (t.size, 1)), divergence_threshold=1e9,
    )  # fmt: skip
    data = model.createData()

    def f(x):
        return np.concatenate([x[6:], pin.aba(model, data, x[:6], x[6:], torque)])

    x = x0.copy()
    for k in range(1, 3):
        k1 = f(x)
        k2 = f(x + 0.5 * h * k1)
        k3 = f(x + 0.5 * h * k2)
        k4 = f(x + h * k3)
        x = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        np.testing.assert_allclose(res.q[k], x[:6], rtol=0, atol=1e-13)
        np.testing.assert_allclose(res.dq[k], x[6:], rtol=0, atol=1e-12)
    np.testing.assert_allclose(res.tau, np.tile(torque, (3, 1)), rtol=0, atol=0)
    assert res.integrator == "rk4" and res.dt == h and res.stages == 8


def test_free_arm_without_gravity_conserves_kinetic_energy(paper_cfg):
    free = load_model(paper_cfg, gravity_in_world=(0.0, 0.0, 0.0)).model
    rng = np.random.default_rng(7)
    x0 = np.concatenate([Q0, rng.uniform(-0.5, 0.5, 6)])
    res = simulate(
        free, hold(Q0), 0.0, 3.0, dt=0.005, law="open_loop", x0=x0,
        feedforward=zero_torque(6), divergence_threshold=1e9,
    )  # fmt: skip
    assert res.completed
    assert np.max(np.abs(res.q - Q0)) > 0.3  # the arm really moved
    energy = mechanical_energy(free, res.q, res.dq)
    np.testing.assert_allclose(energy.potential, 0.0, atol=1e-12)
    assert energy.kinetic[0] > 1.0
    drift = np.max(np.abs(energy.kinetic - energy.kinetic[0])) / energy.kinetic[0]
    assert drift < 1e-8  # RK4 truncation at dt = 5 ms
    # No external force: the plinth momentum (joint 1 carries the whole arm) is conserved.
    momentum = np.array(
        [pin.crba(free, free.createData(), q)[0] @ v for q, v in zip(res.q, res.dq, strict=True)]
    )
    np.testing.assert_allclose(momentum, momentum[0], rtol=1e-8)


def test_energy_drift_under_gravity_shrinks_at_fourth_order(arm_without_plinth):
    arm = arm_without_plinth
    rng = np.random.default_rng(1)
    q0 = Q0[1:]
    x0 = np.concatenate([q0, rng.uniform(-0.5, 0.5, 5)])
    steps = np.array([0.005, 0.0025, 0.00125])  # [s]
    drift = []
    for h in steps:
        res = simulate(
            arm, hold(q0), 0.0, 2.0, dt=h, law="open_loop", x0=x0,
            feedforward=zero_torque(5), divergence_threshold=1e9,
        )  # fmt: skip
        assert res.completed
        energy = mechanical_energy(arm, res.q, res.dq)
        drift.append(np.max(np.abs(energy.total - energy.total[0])))
    drift = np.array(drift)
    # The pendulum swings through a large range: potential and kinetic energy trade.
    assert np.ptp(energy.kinetic) > 50.0
    order = np.polyfit(np.log(steps), np.log(drift), 1)[0]
    assert 3.5 < order < 4.5, (order, drift)
    assert drift[-1] < 1e-5 * abs(energy.total[0])


def test_open_loop_follows_plan_on_short_segment_and_error_shrinks_with_dt(model):
    steps = np.array([0.02, 0.01, 0.005])  # [s]
    err = []
    for h in steps:
        res = simulate(model, sine_desired, 0.0, 1.5, dt=h, law="open_loop")
        assert res.completed and res.gains is None
        err.append(np.max(np.abs(res.joint_error)))
        # The applied torques are the plan's RNEA torques.
        np.testing.assert_array_equal(res.tau, res.tau_feedforward)
    err = np.array(err)
    assert err[0] < 1e-4
    order = np.polyfit(np.log(steps), np.log(err), 1)[0]
    assert 3.5 < order < 4.5, (order, err)


def test_open_loop_drifts_off_under_gravity_but_computed_torque_holds(model):
    """The arm is unstable under gravity: open loop diverges, feedback keeps it on the plan."""
    open_loop = simulate(model, sine_desired, 0.0, 30.0, dt=0.01, law="open_loop")
    assert not open_loop.completed
    assert "divergence threshold" in open_loop.stop_reason
    assert open_loop.t[-1] < 10.0
    closed = simulate(model, sine_desired, 0.0, 30.0, dt=0.01, law="computed_torque")
    assert closed.completed and closed.t[-1] == 30.0
    assert np.max(np.abs(closed.joint_error)) < 1e-8


# --------------------------------------------------------------------------- control laws
@pytest.mark.parametrize("wn", [4.0, 10.0])
def test_computed_torque_error_is_the_critically_damped_response(model, wn):
    e0 = np.array([0.01, 0.02, -0.03, 0.01, 0.02, -0.01])
    de0 = np.array([0.0, 0.05, 0.0, -0.02, 0.0, 0.03])
    q, dq, _ = sine_desired(np.array([0.0]))
    x0 = np.concatenate([q[0] - e0, dq[0] - de0])
    gains = ControlGains(natural_frequency=wn, damping_ratio=1.0)
    res = simulate(model, sine_desired, 0.0, 2.0, dt=0.002, gains=gains, x0=x0)
    t = res.t[:, None]
    # e'' + 2 wn e' + wn^2 e = 0: e(t) = (e0 + (de0 + wn e0) t) exp(-wn t).
    expected = (e0 + (de0 + wn * e0) * t) * np.exp(-wn * t)
    np.testing.assert_allclose(res.joint_error, expected, rtol=0, atol=1e-9)
    assert gains.kp == wn**2 and gains.kd == 2 * wn


def test_computed_torque_is_inertia_times_commanded_acceleration_plus_bias(model):
    """tau = M(q) (qd'' + Kd e' + Kp e) + h(q, q'), checked with CRBA and the bias forces."""
    gains = ControlGains(natural_frequency=6.0, damping_ratio=0.8)
    x0 = np.concatenate([Q0 + 0.02, np.full(6, 0.05)])
    res = simulate(model, sine_desired, 0.0, 1.0, dt=0.01, gains=gains, x0=x0)
    data = model.createData()
    _, _, ddq_d = sine_desired(res.t)
    e, de = res.joint_error, res.dq_desired - res.dq
    assert np.max(np.abs(e[0])) == pytest.approx(0.02)
    for k in range(0, res.t.size, 10):
        m = pin.crba(model, data, res.q[k])
        m = np.triu(m) + np.triu(m, 1).T
        bias = pin.nonLinearEffects(model, data, res.q[k], res.dq[k])
        expected = m @ (ddq_d[k] + gains.kd * de[k] + gains.kp * e[k]) + bias
        np.testing.assert_allclose(res.tau[k], expected, rtol=1e-10, atol=1e-9)
    # On the plan the feedback vanishes: the torques approach the feed-forward ones.
    on_plan = simulate(model, sine_desired, 0.0, 1.0, dt=0.01)
    np.testing.assert_allclose(on_plan.tau[0], on_plan.tau_feedforward[0], rtol=1e-12)
    assert np.max(np.abs(on_plan.tau - on_plan.tau_feedforward)) < 1e-5 * np.max(
        np.abs(on_plan.tau_feedforward)
    )


def test_feedforward_pd_recovers_from_an_initial_error(model):
    x0 = np.concatenate([sine_desired(np.array([0.0]))[0][0] + 0.01, np.zeros(6)])
    x0[6:] = sine_desired(np.array([0.0]))[1][0]
    res = simulate(model, sine_desired, 0.0, 3.0, dt=0.005, law="feedforward_pd", x0=x0)
    assert res.completed
    err = np.max(np.abs(res.joint_error), axis=1)
    assert err[0] == pytest.approx(0.01)
    assert err[-1] < 1e-3 * err[0]


def test_saturation_clips_every_applied_torque(model):
    ff = simulate(model, sine_desired, 0.0, 1.0, dt=0.01)
    limit = 0.5 * np.max(np.abs(ff.tau[:, 1:]))  # [N m]
    force = 0.9 * np.max(np.abs(ff.tau[:, 0]))  # [N]
    res = simulate(model, sine_desired, 0.0, 1.0, dt=0.01, torque_limit=limit, force_limit=force)
    assert np.max(np.abs(res.tau[:, 1:])) <= limit
    assert np.max(np.abs(res.tau[:, 0])) <= force
    assert np.any(np.abs(res.tau[:, 1:]) == limit)
    assert np.max(np.abs(res.joint_error)) > 1e-3  # saturation costs tracking


@pytest.mark.parametrize("law", ["computed_torque", "computed_torque_pid"])
def test_sensor_noise_is_seeded_and_perturbs_tracking(model, law):
    kwargs = {"dt": 0.01, "noise_std": 1e-4, "noise_rate_std": 1e-3, "law": law}
    a = simulate(model, sine_desired, 0.0, 2.0, seed=1, **kwargs)
    b = simulate(model, sine_desired, 0.0, 2.0, seed=1, **kwargs)
    c = simulate(model, sine_desired, 0.0, 2.0, seed=2, **kwargs)
    np.testing.assert_array_equal(a.q, b.q)
    assert np.max(np.abs(a.q - c.q)) > 1e-7
    err = np.max(np.abs(a.joint_error))
    assert 1e-6 < err < 1e-3


# --------------------------------------------------------------------------- bad input
def test_bad_settings_raise_errors_that_name_the_field(model):
    with pytest.raises(ConfigError, match="verify.law"):
        simulate(model, sine_desired, 0.0, 1.0, law="bang_bang")
    with pytest.raises(ConfigError, match="verify.dt"):
        simulate(model, sine_desired, 0.0, 1.0, dt=0.0)
    with pytest.raises(ConfigError, match="verify.torque_limit"):
        simulate(model, sine_desired, 0.0, 1.0, torque_limit=-1.0)
    with pytest.raises(ConfigError, match="verify.natural_frequency"):
        ControlGains(natural_frequency=float("nan"))
    with pytest.raises(ModelError, match="shape"):
        simulate(model, lambda t: (np.zeros((t.size, 5)),) * 3, 0.0, 1.0)


@pytest.mark.parametrize("law", ["computed_torque", "computed_torque_pid"])
def test_unrolled_computed_torque_loop_matches_the_general_loop(model, law):
    """The fast path (no noise, no saturation) and the general loop give the same run,
    whatever the chunking."""
    x0 = np.concatenate([Q0 + 0.01, np.zeros(6)])
    kw = {"dt": 0.01, "x0": x0, "law": law}
    fast = simulate(model, sine_desired, 0.0, 1.0, chunk_steps=37, **kw)
    general = simulate(model, sine_desired, 0.0, 1.0, torque_limit=1e12, **kw)
    np.testing.assert_allclose(fast.q, general.q, rtol=0, atol=1e-14)
    np.testing.assert_allclose(fast.tau, general.tau, rtol=1e-13, atol=1e-12)
    np.testing.assert_allclose(
        fast.joint_error_integral, general.joint_error_integral, rtol=0, atol=1e-15
    )
    assert np.max(np.abs(fast.joint_error_integral)) > 1e-4


@pytest.mark.parametrize(
    "law, extra",
    [
        ("open_loop", {}),
        ("computed_torque", {"torque_limit": 5.0}),
        ("feedforward_pd", {"noise_std": 1e-3, "torque_limit": 5.0}),
    ],
)
def test_a_diverged_run_records_the_torque_of_its_last_state(model, law, extra):
    res = simulate(model, sine_desired, 0.0, 60.0, dt=0.01, law=law, **extra)
    assert not res.completed and res.t[-1] < 60.0
    assert res.tau.shape == res.q.shape and np.all(np.isfinite(res.tau))
    if "torque_limit" in extra:
        assert np.max(np.abs(res.tau[:, 1:])) <= extra["torque_limit"]
    if law == "open_loop":
        np.testing.assert_array_equal(res.tau, res.tau_feedforward)


def test_computed_torque_pid_error_is_the_triple_pole_response(model):
    """e''' + 3 wn e'' + 3 wn^2 e' + wn^3 e = 0 (zeta = 1): e = (c0 + c1 t + c2 t^2) exp(-wn t)."""
    wn = 5.0
    gains = ControlGains(natural_frequency=wn, damping_ratio=1.0)
    kp, kd, ki = gains.feedback_gains("computed_torque_pid")
    assert (kp, kd, ki) == (3 * wn**2, 3 * wn, wn**3)
    e0 = np.array([0.0, 0.02, -0.03, 0.01, 0.02, -0.01])
    de0 = np.array([0.0, 0.05, 0.0, -0.02, 0.0, 0.03])
    q, dq, _ = sine_desired(np.array([0.0]))
    x0 = np.concatenate([q[0] - e0, dq[0] - de0])
    res = simulate(model, sine_desired, 0.0, 3.0, dt=0.002, law="computed_torque_pid",
                   gains=gains, x0=x0)  # fmt: skip
    dde0 = -(kd * de0 + kp * e0)  # the integral starts at 0
    c0, c1 = e0, de0 + wn * e0
    c2 = 0.5 * (dde0 + 2 * wn * c1 - wn**2 * c0)
    t = res.t[:, None]
    expected = (c0 + c1 * t + c2 * t**2) * np.exp(-wn * t)
    np.testing.assert_allclose(res.joint_error, expected, rtol=0, atol=1e-9)
    # The integrator state is the integral of the error (trapezoid check).
    trapezoid = np.concatenate(
        [np.zeros((1, 6)), np.cumsum(0.5 * (expected[1:] + expected[:-1]) * 0.002, axis=0)]
    )
    np.testing.assert_allclose(res.joint_error_integral, trapezoid, rtol=0, atol=1e-7)
