"""Tests of the torque laws (pipeweld.simulation.control): gains, offsets, bounds, noise, and the
closed-loop error responses they give in pipeweld.simulation.simulator.

The computed-torque runs are checked against the closed-form error response of
their poles and against M(q) (qd'' + Kd e' + Kp e) + h(q, q') from CRBA and the
bias forces.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from pipeweld.exceptions import ConfigError, ModelError
from pipeweld.simulation.control import (
    COMPUTED_TORQUE_LAWS,
    ControlGains,
    check_law,
    control_offsets,
    sensor_noise,
    torque_bounds,
)
from pipeweld.simulation.desired_trajectory import DesiredSample
from pipeweld.simulation.simulator import simulate
from tests.simulate_support import Q0, sine_desired


@pytest.fixture(scope="module")
def model(paper_robot):
    return paper_robot.model


def test_pid_gains_place_a_pole_at_minus_wn_and_the_pd_pair():
    wn, zeta = 7.0, 0.6
    gains = ControlGains(natural_frequency=wn, damping_ratio=zeta)
    kp, kd, ki = gains.feedback_gains("computed_torque_pid")
    poles = np.sort_complex(np.roots([1.0, kd, kp, ki]))
    pd_pair = np.roots([1.0, 2 * zeta * wn, wn**2])
    expected = np.sort_complex(np.concatenate([[-wn], pd_pair]))
    np.testing.assert_allclose(poles, expected, rtol=1e-10)
    assert gains.feedback_gains("computed_torque") == (wn**2, 2 * zeta * wn, 0.0)
    assert gains.feedback_gains("open_loop") == (0.0, 0.0, 0.0)


def test_torque_bounds_limit_the_revolute_joints_and_the_plinth_separately():
    lo, hi = torque_bounds(6, 5.0, 0.0)
    np.testing.assert_array_equal(hi, [np.inf, 5.0, 5.0, 5.0, 5.0, 5.0])
    np.testing.assert_array_equal(lo, -hi)
    lo, hi = torque_bounds(6, 0.0, 300.0)
    np.testing.assert_array_equal(hi, [300.0] + [np.inf] * 5)
    assert not np.isfinite(torque_bounds(6, 0.0, 0.0)[1]).any()
    with pytest.raises(ConfigError, match="verify.force_limit"):
        torque_bounds(6, 1.0, float("inf"))


def test_sensor_noise_is_seeded_with_its_pd_term():
    kp, kd = 100.0, 20.0
    a = sensor_noise(20000, 6, 1e-3, 1e-2, 7, kp, kd)
    np.testing.assert_array_equal(a, sensor_noise(20000, 6, 1e-3, 1e-2, 7, kp, kd))
    assert a.shape == (20000, 3, 6)
    np.testing.assert_allclose(np.std(a[:, 0]), 1e-3, rtol=0.02)
    np.testing.assert_allclose(np.std(a[:, 1]), 1e-2, rtol=0.02)
    np.testing.assert_allclose(a[:, 2], -kp * a[:, 0] - kd * a[:, 1], rtol=1e-14, atol=1e-18)


def test_control_offsets_of_each_law():
    rng = np.random.default_rng(9)
    ref = DesiredSample(t=np.arange(5.0), q=rng.normal(size=(5, 6)), dq=rng.normal(size=(5, 6)),
                        ddq=rng.normal(size=(5, 6)))  # fmt: skip
    tau_ff = rng.normal(0.0, 10.0, (5, 6))
    kp, kd = 25.0, 10.0
    m = rng.normal(size=(6, 6))
    metric = m @ m.T + 6.0 * np.eye(6)  # symmetric positive definite
    lo, hi = torque_bounds(6, 0.0, 0.0)
    for law in COMPUTED_TORQUE_LAWS:
        np.testing.assert_allclose(
            control_offsets(law, ref, tau_ff, kp, kd, None, lo, hi),
            ref.ddq + kd * ref.dq + kp * ref.q, rtol=1e-15,
        )  # fmt: skip
    # Feed-forward + PD: M0 offset = tau_ff + M0 (kd qd' + kp qd).
    off = control_offsets("feedforward_pd", ref, tau_ff, kp, kd, metric, lo, hi)
    np.testing.assert_allclose(
        off @ metric.T, tau_ff + (kd * ref.dq + kp * ref.q) @ metric.T, rtol=1e-10, atol=1e-10
    )
    assert control_offsets("open_loop", ref, tau_ff, kp, kd, None, lo, hi) is tau_ff
    lo, hi = torque_bounds(6, 3.0, 8.0)
    clipped = control_offsets("open_loop", ref, tau_ff, kp, kd, None, lo, hi)
    np.testing.assert_array_equal(clipped, np.minimum(np.maximum(tau_ff, lo), hi))
    assert np.any(clipped != tau_ff)
    with pytest.raises(ConfigError, match="verify.law"):
        check_law("bang_bang")
    with pytest.raises(ModelError, match="feedforward_pd law needs the constant inertia"):
        control_offsets("feedforward_pd", ref, tau_ff, kp, kd, None, lo, hi)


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
