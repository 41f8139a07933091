"""Trajectory dynamics with Pinocchio, against independent computations."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from pipeweld.dynamics.rigid_body import (
    forward_dynamics,
    gravity_torques,
    mass_matrix,
    nonlinear_effort,
    rnea_effort,
    static_dynamics,
    trajectory_dynamics,
    with_gravity,
)
from pipeweld.exceptions import ModelError
from pipeweld.robot.model import load_model
from pipeweld.robot.reference_arms import load_robot_model

G = 9.81  # [m/s^2]


def random_states(nv: int, seed: int, n: int = 30):
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, size=(n, nv))
    dq = rng.uniform(-1.0, 1.0, size=(n, nv))
    ddq = rng.uniform(-3.0, 3.0, size=(n, nv))
    return q, dq, ddq


@pytest.fixture(scope="module")
def other_robot(other_cfg):
    return load_model(other_cfg)


@pytest.fixture(scope="module")
def ur5():
    return load_robot_model("ur5")


def outstretched(cfg) -> np.ndarray:
    """Every link horizontal along +x, plinth at the pipe-centre height."""
    return np.array([cfg.pipe.centre_height, 0.0, 0.0, 0.0, 0.0, 0.0])


def hand_holding_torques(cfg) -> np.ndarray:
    """Sum of m_j g (x_cj - x_k) over the links beyond joint k, from rho L w t (not the model)."""
    lengths = np.array(cfg.robot.lengths)
    masses = cfg.robot.density * lengths * cfg.robot.width * cfg.robot.thickness
    joint_x = np.concatenate([[0.0], np.cumsum(lengths)])  # joints 2..6 and the tip
    com_x = joint_x[:-1] + lengths / 2.0
    tau = np.empty(5)
    for k in range(5):
        tau[k] = G * (masses[k:] @ (com_x[k:] - joint_x[k]))
        tau[k] += G * cfg.robot.torch_mass * (joint_x[5] - joint_x[k])
    return tau


def arm_weight(cfg) -> tuple[float, float]:
    """(weight of links 2..6 + torch, weight of link 1) [N] from rho L w t."""
    r = cfg.robot
    arm = r.density * sum(r.lengths) * r.width * r.thickness + r.torch_mass
    plinth = r.density * cfg.pipe.centre_height * r.width * r.thickness
    return G * arm, G * plinth


@pytest.mark.parametrize("which", ["paper", "other"])
def test_static_holding_torque_of_the_outstretched_arm_is_the_hand_sum(
    which, paper_robot, other_robot
):
    robot = paper_robot if which == "paper" else other_robot
    q = outstretched(robot.cfg)
    expected = hand_holding_torques(robot.cfg)
    g = gravity_torques(robot.model, q)
    np.testing.assert_allclose(g[1:], expected, rtol=1e-12)
    arm, plinth = arm_weight(robot.cfg)
    assert g[0] == pytest.approx(arm + plinth, rel=1e-12)  # q1: a force [N]
    if which == "paper":
        assert g[1] == pytest.approx(133.4, abs=0.05)  # the issue's ~133 N m at joint 2
    # The reaction moment about joint 2, world -y = the joint axis: -tau2 about +y.
    static = static_dynamics(robot.model, q)
    np.testing.assert_allclose(static.moment_in_world[0, 1:, 1], -expected, rtol=1e-12)
    np.testing.assert_allclose(static.effort[0], g, rtol=1e-12)


@pytest.mark.parametrize("which", ["paper", "other"])
def test_vertical_forces_at_rest_carry_the_weight_beyond_each_joint(
    which, paper_robot, other_robot
):
    robot = paper_robot if which == "paper" else other_robot
    rng = np.random.default_rng(21)
    q = rng.uniform(-np.pi, np.pi, size=(15, 6))
    q[:, 0] = robot.cfg.pipe.centre_height
    static = static_dynamics(robot.model, q)
    arm, plinth = arm_weight(robot.cfg)
    np.testing.assert_allclose(static.vertical_force[:, 1], arm, rtol=1e-12)
    np.testing.assert_allclose(static.vertical_force[:, 0], arm + plinth, rtol=1e-12)
    np.testing.assert_allclose(static.horizontal_force, 0.0, atol=1e-12 * arm)
    np.testing.assert_allclose(static.force_in_world[..., 1], 0.0, atol=1e-12 * arm)
    np.testing.assert_allclose(static.effort[:, 0], arm + plinth, rtol=1e-12)


@pytest.mark.parametrize("which", ["paper", "other", "ur5"])
def test_trajectory_dynamics_wrenches_equal_data_f(which, paper_robot, other_robot, ur5):
    model = {"paper": paper_robot.model, "other": other_robot.model, "ur5": ur5}[which]
    q, dq, ddq = random_states(model.nv, seed=31)
    fast = trajectory_dynamics(model, q, dq, ddq)
    slow = trajectory_dynamics(model, q, dq, ddq, wrenches="rnea")
    data = model.createData()
    tau = np.array([pin.rnea(model, data, *s) for s in zip(q, dq, ddq, strict=True)])
    np.testing.assert_array_equal(fast.effort, tau)  # efforts are rnea's own
    np.testing.assert_array_equal(slow.effort, tau)
    for name in ("spatial_force_local", "force_in_world", "moment_in_world"):
        a, b = getattr(fast, name), getattr(slow, name)
        assert a.shape == (q.shape[0], model.njoints - 1, b.shape[-1])
        np.testing.assert_allclose(a, b, rtol=0.0, atol=1e-10 * np.max(np.abs(b)))
    assert fast.joint_names == tuple(model.names[1:])


def test_wrench_in_world_is_the_local_wrench_rotated_by_the_link_angle(paper_robot):
    q, dq, ddq = random_states(6, seed=41)
    dyn = trajectory_dynamics(paper_robot.model, q, dq, ddq)
    theta = np.cumsum(q[:, 1:], axis=1)  # absolute link angles of links 2..6
    c, s = np.cos(theta), np.sin(theta)
    fx, fy = dyn.spatial_force_local[:, 1:, 0], dyn.spatial_force_local[:, 1:, 1]
    # Link frame: x along the link, y in the arm plane (world x-z), z = world -y.
    np.testing.assert_allclose(dyn.horizontal_force[:, 1:], c * fx - s * fy, atol=1e-11)
    np.testing.assert_allclose(dyn.vertical_force[:, 1:], s * fx + c * fy, atol=1e-11)
    np.testing.assert_allclose(
        dyn.moment_in_world[:, 1:, 1], -dyn.spatial_force_local[:, 1:, 5], atol=1e-11
    )
    np.testing.assert_allclose(dyn.effort[:, 1:], dyn.spatial_force_local[:, 1:, 5], atol=1e-11)


@pytest.mark.parametrize("which", ["paper", "other", "ur5"])
def test_aba_inverts_rnea(which, paper_robot, other_robot, ur5):
    model = {"paper": paper_robot.model, "other": other_robot.model, "ur5": ur5}[which]
    q, dq, ddq = random_states(model.nv, seed=51)
    tau = rnea_effort(model, q, dq, ddq)
    np.testing.assert_allclose(forward_dynamics(model, q, dq, tau), ddq, rtol=0.0, atol=1e-9)


@pytest.mark.parametrize("which", ["paper", "ur5"])
def test_crba_columns_are_rnea_of_unit_accelerations(which, paper_robot, ur5):
    model = paper_robot.model if which == "paper" else ur5
    q, _, _ = random_states(model.nv, seed=61, n=5)
    m = mass_matrix(model, q)
    g = gravity_torques(model, q)
    zero = np.zeros_like(q)
    for i in range(model.nv):
        e = np.zeros_like(q)
        e[:, i] = 1.0
        column = rnea_effort(model, q, zero, e) - g
        np.testing.assert_allclose(m[:, :, i], column, rtol=0.0, atol=1e-12 * np.max(np.abs(m)))
    np.testing.assert_array_equal(m, np.swapaxes(m, 1, 2))
    assert np.all(np.linalg.eigvalsh(m) > 0.0)


def test_nonlinear_effort_is_rnea_without_acceleration(ur5):
    q, dq, _ = random_states(ur5.nv, seed=71)
    np.testing.assert_allclose(
        nonlinear_effort(ur5, q, dq), rnea_effort(ur5, q, dq, np.zeros_like(q)), atol=1e-12
    )


def test_zero_gravity_velocity_acceleration_give_zero_effort(paper_robot):
    model = with_gravity(paper_robot.model, (0.0, 0.0, 0.0))
    q, _, _ = random_states(6, seed=81)
    dyn = static_dynamics(model, q)
    np.testing.assert_array_equal(dyn.effort, 0.0)
    np.testing.assert_array_equal(dyn.force_in_world, 0.0)
    np.testing.assert_array_equal(dyn.moment_in_world, 0.0)
    assert paper_robot.model.gravity.linear[2] == -G  # the original is untouched


def test_gravity_is_configurable(paper_robot):
    q, _, _ = random_states(6, seed=91)
    double = with_gravity(paper_robot.model, (0.0, 0.0, -2.0 * G))
    np.testing.assert_allclose(
        gravity_torques(double, q), 2.0 * gravity_torques(paper_robot.model, q), rtol=1e-12
    )
    sideways = with_gravity(paper_robot.model, (-G, 0.0, 0.0))
    dyn = static_dynamics(sideways, q)
    arm, plinth = arm_weight(paper_robot.cfg)
    np.testing.assert_allclose(dyn.horizontal_force[:, 0], arm + plinth, rtol=1e-12)
    np.testing.assert_allclose(dyn.effort[:, 0], 0.0, atol=1e-12)  # q1 slides along z


def test_single_sample_equals_the_batched_row(paper_robot):
    """A single (6,) sample gives the shapes of one sample and the values of the batch."""
    model = paper_robot.model
    q = outstretched(paper_robot.cfg)
    q2, dq2, tau2 = random_states(6, seed=7, n=2)
    q2[0] = q
    g = gravity_torques(model, q)
    assert g.shape == (6,)
    np.testing.assert_array_equal(g, gravity_torques(model, q2)[0])
    m = mass_matrix(model, q)
    assert m.shape == (6, 6)
    np.testing.assert_array_equal(m, mass_matrix(model, q2)[0])
    ddq = forward_dynamics(model, q, dq2[0], tau2[0])
    assert ddq.shape == (6,)
    np.testing.assert_allclose(ddq, forward_dynamics(model, q2, dq2, tau2)[0], rtol=1e-12)
    effort = trajectory_dynamics(model, q, np.zeros(6), np.zeros(6)).effort
    assert effort.shape == (1, 6)
    np.testing.assert_allclose(effort[0], g, rtol=1e-12, atol=1e-12)  # at rest: gravity


def test_peak_effort(paper_robot):
    q, dq, ddq = random_states(6, seed=101)
    dyn = trajectory_dynamics(paper_robot.model, q, dq, ddq)
    np.testing.assert_array_equal(dyn.peak_effort, np.abs(dyn.effort).max(axis=0))


def test_bad_input_raises_model_error(paper_robot):
    model = paper_robot.model
    q, dq, ddq = random_states(6, seed=111, n=4)
    with pytest.raises(ModelError, match=r"dq has shape \(4, 7\)"):
        trajectory_dynamics(model, q, np.zeros((4, 7)), ddq)
    with pytest.raises(ModelError, match="ddq has 3 samples"):
        trajectory_dynamics(model, q, dq, ddq[:3])
    q[1, 2] = np.inf
    with pytest.raises(ModelError, match=r"q\[1, 2\] = inf"):
        trajectory_dynamics(model, q, dq, ddq)
    with pytest.raises(ModelError, match="wrenches"):
        trajectory_dynamics(model, dq, dq, ddq, wrenches="fast")
    with pytest.raises(ModelError, match="gravity"):
        with_gravity(model, (0.0, -G))


def test_self_check_catches_a_recursion_that_disagrees_with_rnea(paper_robot, monkeypatch):
    import dataclasses

    import pipeweld.dynamics.rigid_body as dynamics_module

    real = dynamics_module.newton_euler_unchecked

    def off_by_a_bit(*args, **kwargs):
        res = real(*args, **kwargs)
        return dataclasses.replace(res, effort=res.effort * (1.0 + 1e-6))

    monkeypatch.setattr(dynamics_module, "newton_euler_unchecked", off_by_a_bit)
    q, dq, ddq = random_states(6, seed=121, n=3)
    with pytest.raises(ModelError, match="disagree"):
        trajectory_dynamics(paper_robot.model, q, dq, ddq)


# A RobotModel is accepted wherever a pin.Model is (the AttributeError 'nv' of issue 11).
@pytest.mark.parametrize(
    "call",
    [
        lambda m, q, dq, ddq: rnea_effort(m, q, dq, ddq),
        lambda m, q, dq, ddq: trajectory_dynamics(m, q, dq, ddq).force_in_world,
        lambda m, q, dq, ddq: trajectory_dynamics(m, q, dq, ddq, wrenches="rnea").effort,
        lambda m, q, dq, ddq: static_dynamics(m, q).moment_in_world,
        lambda m, q, dq, ddq: forward_dynamics(m, q, dq, ddq),
        lambda m, q, dq, ddq: mass_matrix(m, q),
        lambda m, q, dq, ddq: gravity_torques(m, q),
        lambda m, q, dq, ddq: nonlinear_effort(m, q, dq),
        lambda m, q, dq, ddq: rnea_effort(with_gravity(m, (1.0, 0.0, -3.0)), q, dq, ddq),
    ],
    ids=["rnea", "dynamics", "dynamics-rnea", "static", "aba", "crba", "gravity", "nle",
         "with_gravity"],
)
def test_a_robot_model_gives_the_numbers_of_its_pin_model(call, paper_robot):
    q, dq, ddq = random_states(6, seed=11, n=7)
    q[:, 0] = 3.45
    expected = call(paper_robot.model, q, dq, ddq)
    np.testing.assert_array_equal(call(paper_robot, q, dq, ddq), expected)
    assert np.all(np.isfinite(expected)) and np.any(expected != 0.0)
