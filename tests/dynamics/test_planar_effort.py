"""The planar closed-form efforts against Pinocchio's RNEA on the paper's model."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.config.job_config import Config
from pipeweld.dynamics.planar_effort import (
    effort_weights,
    gravity_efforts,
    planar_arm,
    planar_efforts,
    weighted_peak,
)
from pipeweld.dynamics.rigid_body import rnea_effort
from pipeweld.geometry.ik import relative_from_absolute
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.robot.description import render_robot_urdf
from pipeweld.robot.model import RobotModel, build_model


def _random_state(rng: np.random.Generator, n: int, q1: float):
    theta = np.cumsum(rng.uniform(-np.pi, np.pi, (n, 5)), axis=1)
    rates = rng.normal(0.0, 0.5, (n, 5))
    acc = rng.normal(0.0, 0.5, (n, 5))
    q = np.column_stack([np.full(n, q1), relative_from_absolute(theta)])
    dq = np.column_stack([np.zeros(n), relative_from_absolute(rates)])
    ddq = np.column_stack([np.zeros(n), relative_from_absolute(acc)])
    return theta, rates, acc, q, dq, ddq


@pytest.mark.parametrize("tip_mass", [0.0, 1.5])
def test_planar_efforts_equal_rnea(paper_cfg: Config, tip_mass: float) -> None:
    cfg = paper_cfg.replace(**{"robot.torch_mass": tip_mass})
    robot = build_model(render_robot_urdf(cfg))
    rng = np.random.default_rng(7)
    theta, rates, acc, q, dq, ddq = _random_state(rng, 20, cfg.pipe.centre_height)
    arm = planar_arm(cfg)
    tau = planar_efforts(arm, (0.0, cfg.pipe.centre_height), theta, rates, acc)
    expected = rnea_effort(robot, q, dq, ddq)[:, 1:]
    np.testing.assert_allclose(tau, expected, rtol=1e-10, atol=1e-10)


MOUNTED = ["", "NEMA34-9.0Nm-CL+CSG-32-100", "NEMA23-3.0Nm+CSG-25-100",
           "NEMA23-1.9Nm+PLE60-100", "NEMA23-1.26Nm", "NEMA17-0.59Nm+CSG-14-50"]


def test_planar_efforts_with_housings_and_armature_equal_rnea(paper_cfg: Config) -> None:
    """The housings (point masses and axial inertias) and the armature G^2 J, both ways."""
    cfg = paper_cfg.replace(**{"robot.actuators": MOUNTED, "robot.torch_mass": 0.8})
    robot = build_model(render_robot_urdf(cfg))
    assert np.all(robot.armature[1:] > 0.0)
    rng = np.random.default_rng(17)
    theta, rates, acc, q, dq, ddq = _random_state(rng, 20, cfg.pipe.centre_height)
    arm = planar_arm(cfg)
    tau = planar_efforts(arm, (0.0, cfg.pipe.centre_height), theta, rates, acc)
    expected = rnea_effort(robot, q, dq, ddq)[:, 1:]
    np.testing.assert_allclose(tau, expected, rtol=1e-10, atol=1e-9)
    bare = planar_efforts(planar_arm(paper_cfg.replace(**{"robot.torch_mass": 0.8})),
                          (0.0, cfg.pipe.centre_height), theta, rates, acc)
    assert np.max(np.abs(tau - bare)) > 1.0  # the masses matter: the test can fail
    x = forward_kinematics(q, cfg.robot.lengths).joint_positions_in_world[..., 0]
    zero = np.zeros_like(q)
    np.testing.assert_allclose(gravity_efforts(arm, x), rnea_effort(robot, q, zero, zero)[:, 1:],
                               rtol=1e-10, atol=1e-9)


def test_gravity_efforts_equal_rnea_at_rest(paper_cfg: Config, paper_robot: RobotModel) -> None:
    rng = np.random.default_rng(3)
    theta, _, _, q, _, _ = _random_state(rng, 30, paper_cfg.pipe.centre_height)
    x = forward_kinematics(q, paper_cfg.robot.lengths).joint_positions_in_world[..., 0]
    tau = gravity_efforts(planar_arm(paper_cfg), x)
    zero = np.zeros_like(q)
    np.testing.assert_allclose(tau, rnea_effort(paper_robot, q, zero, zero)[:, 1:], atol=1e-10)
    dynamic = planar_efforts(
        planar_arm(paper_cfg), (0.0, paper_cfg.pipe.centre_height), theta, zero[:, 1:],
        zero[:, 1:],
    )  # fmt: skip
    np.testing.assert_allclose(dynamic, tau, atol=1e-10)


def test_effort_weights(paper_cfg: Config) -> None:
    np.testing.assert_array_equal(effort_weights(paper_cfg), np.ones(5))
    given = paper_cfg.replace(**{"planner.effort_weights": [1.0, 2.0, 3.0, 4.0, 5.0]})
    np.testing.assert_array_equal(effort_weights(given), [1.0, 2.0, 3.0, 4.0, 5.0])
    peak = weighted_peak([[1.0, -3.0, 0.5, 0.0, 0.1]], [1.0, 0.5, 4.0, 1.0, 1.0])
    np.testing.assert_allclose(peak, [2.0])
