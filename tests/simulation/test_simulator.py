"""Tests of the forward-dynamics run (pipeweld.simulation.simulator): open loop against the plan,
divergence, bad settings.

The integrator is in tests/test_integrators.py, the torque laws in
tests/test_control.py, the weld verification against the seam in
tests/test_verification.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.exceptions import ConfigError, ModelError
from pipeweld.simulation.control import ControlGains
from pipeweld.simulation.simulator import simulate
from tests.simulate_support import sine_desired


@pytest.fixture(scope="module")
def model(paper_robot):
    return paper_robot.model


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


def test_a_robot_model_gives_the_run_of_its_pin_model(paper_robot):
    """simulate and mechanical_energy take the RobotModel itself (controller and plant)."""
    from pipeweld.simulation.simulator import mechanical_energy

    kw = dict(dt=0.01, law="computed_torque", noise_std=1e-5, seed=3)
    by_model = simulate(paper_robot.model, sine_desired, 0.0, 0.3, **kw)
    by_robot = simulate(paper_robot, sine_desired, 0.0, 0.3, plant_model=paper_robot, **kw)
    assert by_model.completed and by_robot.completed
    for name in ("t", "q", "dq", "tau", "tau_feedforward"):
        np.testing.assert_array_equal(getattr(by_robot, name), getattr(by_model, name))
    e_robot = mechanical_energy(paper_robot, by_robot.q, by_robot.dq)
    e_model = mechanical_energy(paper_robot.model, by_model.q, by_model.dq)
    np.testing.assert_array_equal(e_robot.total, e_model.total)
    assert np.all(e_robot.kinetic > 0.0)
