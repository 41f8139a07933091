"""Tests of the RK4 integrator (simulation.integrators), through simulation.simulator.

The tableau is checked against a hand-written classical RK4 on x = (q, v, xi);
one simulated step against RK4 on ABA; the integration against energy
conservation (and the 4th-order convergence of the energy drift); and the
unrolled computed-torque loop against the general one.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from pipeweld.robot.model import load_model
from pipeweld.simulation.integrators import rk4_tableau
from pipeweld.simulation.simulator import mechanical_energy, simulate
from tests.simulate_support import Q0, hold, sine_desired, zero_torque


@pytest.fixture(scope="module")
def model(paper_robot):
    return paper_robot.model


@pytest.fixture(scope="module")
def arm_without_plinth(model):
    """The paper's arm with the plinth locked at Q0[0] (5 revolute joints, gravity on)."""
    return pin.buildReducedModel(model, [1], Q0)


def test_rk4_tableau_is_classical_rk4_with_the_error_integral():
    """One step of the tableau, stage by stage, against RK4 on x = (q, v, xi) written out.

    Plant q'' = u (an exactly cancelled model), control u = u_s - kp q - kd v + ki xi,
    xi' = qd_s - q, with u_s and qd_s given at t, t + h/2 and t + h.
    """
    rng = np.random.default_rng(4)
    h, kp, kd, ki = 0.03, 40.0, 9.0, 70.0  # [s, 1/s^2, 1/s, 1/s^3]
    nv = 3
    w, w_end = rk4_tableau(h, kp, kd, ki)
    assert w.shape == (4, 3, 13) and w_end.shape == (3, 13)
    state = rng.normal(size=(3, nv))  # q, v, xi
    u = rng.normal(size=(3, nv))  # control offset at t, t + h/2, t + h
    qd = rng.normal(size=(3, nv))  # desired q at the same times
    z = np.zeros((13, nv))
    z[:3] = state
    z[7:] = np.stack([u[0], qd[0], u[1], qd[1], u[2], qd[2]])
    for s in range(4):
        z[3 + s] = w[s, 2] @ z  # the stage acceleration is its control input
    new = w_end @ z

    def f(x, k):
        q, v, xi = x
        return np.stack([v, u[k] - kp * q - kd * v + ki * xi, qd[k] - q])

    k1 = f(state, 0)
    k2 = f(state + 0.5 * h * k1, 1)
    k3 = f(state + 0.5 * h * k2, 1)
    k4 = f(state + h * k3, 2)
    expected = state + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    np.testing.assert_allclose(new, expected, rtol=0, atol=1e-13)
    assert np.max(np.abs(new - state)) > 1e-2  # the step really moved the state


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
