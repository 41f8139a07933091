"""Tests of motion.trajectory: the chain rule on an exact stand-in path, tip velocity,
the plinth, the CSV columns, a cw weld."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.config.job_config import Config
from pipeweld.config.loading import load_config
from pipeweld.geometry.kinematics import forward_kinematics, task_jacobian
from pipeweld.motion.time_law import time_law_from_config
from pipeweld.motion.trajectory import TRAJECTORY_COLUMNS, joint_trajectory
from tests.weld_support import StandInPath
from tests.weld_support import normal as _n
from tests.weld_support import unit as _u


@pytest.fixture(scope="module")
def fast_cfg() -> Config:
    return load_config(None, {"weld.travel_speed": 0.05, "weld.ramp_time": 3.0})


# --------------------------------------------------------------------------- stand-in sanity
def test_stand_in_path_is_exact_and_its_derivatives_are_right(fast_cfg):
    path = StandInPath(fast_cfg)
    phi = np.linspace(path.phi_start, path.phi_end, 721)
    s = path.evaluate(phi)
    pose = forward_kinematics(s.q, fast_cfg.robot.lengths)
    target = np.array([3.0, 3.45]) + fast_cfg.seam_radius * _u(phi)
    np.testing.assert_allclose(pose.tip_position_in_world, target, atol=1e-12)
    np.testing.assert_allclose(pose.tool_angle, phi + np.pi, atol=1e-12)
    h = 1e-5
    sp, sm = path.evaluate(phi + h), path.evaluate(phi - h)
    np.testing.assert_allclose((sp.q - sm.q) / (2 * h), s.dq_dphi, atol=1e-7)
    np.testing.assert_allclose((sp.dq_dphi - sm.dq_dphi) / (2 * h), s.d2q_dphi2, atol=1e-6)
    assert np.max(np.abs(np.diff(s.q, axis=0))) < 0.1  # continuous, no 2 pi jumps


# --------------------------------------------------------------------------- chain rule
@pytest.fixture(scope="module")
def fast_joints(fast_cfg):
    law = time_law_from_config(fast_cfg)
    t = law.sample_times(fast_cfg.weld.dt)
    return law, joint_trajectory(StandInPath(fast_cfg), law, t)


def test_chain_rule_matches_central_differences(fast_cfg, fast_joints):
    law, tr = fast_joints
    path = StandInPath(fast_cfg)
    rng = np.random.default_rng(5)
    t = np.concatenate([rng.uniform(0.0, law.duration, 300), rng.uniform(0, law.ramp_time, 50)])
    h = 1e-3  # [s]
    a, p, m = (joint_trajectory(path, law, x) for x in (t, t + h, t - h))
    scale_v = np.max(np.abs(tr.dq))
    scale_a = np.max(np.abs(tr.ddq))
    np.testing.assert_allclose((p.q - m.q) / (2 * h), a.dq, rtol=0, atol=1e-6 * scale_v)
    np.testing.assert_allclose((p.dq - m.dq) / (2 * h), a.ddq, rtol=0, atol=1e-6 * scale_a)
    # Second differences of q itself (not of dq) agree too, to the O(h^2) truncation.
    np.testing.assert_allclose((p.q - 2 * a.q + m.q) / h**2, a.ddq, rtol=0, atol=1e-4 * scale_a)


def test_jacobian_times_dq_is_commanded_tip_velocity(fast_cfg, fast_joints):
    law, tr = fast_joints
    jac = task_jacobian(tr.q, fast_cfg.robot.lengths)
    twist = np.einsum("nij,nj->ni", jac, tr.dq)
    rho = fast_cfg.seam_radius
    commanded = rho * tr.dphi[:, None] * _n(tr.phi)
    np.testing.assert_allclose(twist[:, :2], commanded, rtol=0, atol=1e-9)
    np.testing.assert_allclose(twist[:, 2], tr.dphi, rtol=0, atol=1e-9)
    cruise = (tr.t >= law.ramp_time) & (tr.t <= law.duration - law.ramp_time)
    assert cruise.sum() > 100
    speed = np.linalg.norm(twist[cruise, :2], axis=1)
    np.testing.assert_allclose(speed, fast_cfg.weld.travel_speed, rtol=0, atol=1e-9)


def test_plinth_is_held_and_ends_are_at_rest(fast_cfg, fast_joints):
    _, tr = fast_joints
    np.testing.assert_array_equal(tr.q[:, 0], fast_cfg.pipe.centre_height)
    np.testing.assert_array_equal(tr.dq[:, 0], 0.0)
    np.testing.assert_array_equal(tr.ddq[:, 0], 0.0)
    np.testing.assert_allclose(tr.dq[[0, -1]], 0.0, atol=1e-15)
    np.testing.assert_allclose(tr.ddq[[0, -1]], 0.0, atol=1e-15)
    assert tr.t[-1] == time_law_from_config(fast_cfg).duration


def test_trajectory_columns_are_the_issues():
    expected = ["t", "phi", "tip_x", "tip_z", "tool_angle"]
    for name in ("q", "dq", "ddq", "tau", "fx", "fz"):
        expected += [f"{name}{i}" for i in range(1, 7)]
    expected.append("clearance")
    assert list(TRAJECTORY_COLUMNS) == expected
    assert len(TRAJECTORY_COLUMNS) == 42


def test_cw_weld_with_overlap_follows_the_seam_backwards():
    cfg = load_config(None, {"weld.travel_speed": 0.08, "weld.ramp_time": 1.0,
                             "weld.direction": "cw", "weld.start_angle": 2.0,
                             "weld.overlap": 0.3})
    law = time_law_from_config(cfg)
    tr = joint_trajectory(StandInPath(cfg), law, law.sample_times(cfg.weld.dt))
    assert tr.phi[0] == 2.0 and tr.phi[-1] == pytest.approx(2.0 - 2 * np.pi - 0.3, abs=1e-12)
    assert np.all(np.diff(tr.phi) < 0) and np.all(tr.dphi <= 0)
    twist = np.einsum("nij,nj->ni", task_jacobian(tr.q, cfg.robot.lengths), tr.dq)
    commanded = cfg.seam_radius * tr.dphi[:, None] * _n(tr.phi)
    np.testing.assert_allclose(twist[:, :2], commanded, rtol=0, atol=1e-9)
    cruise = (tr.t >= law.ramp_time) & (tr.t <= law.duration - law.ramp_time)
    np.testing.assert_allclose(np.linalg.norm(twist[cruise, :2], axis=1), 0.08, atol=1e-9)
    # Clockwise seen from -y: the tip velocity is the negative tangent (sin phi, -cos phi).
    tangent = np.stack([np.sin(tr.phi), -np.cos(tr.phi)], axis=-1)
    np.testing.assert_allclose(np.sum(twist[cruise, :2] * tangent[cruise], axis=1), 0.08,
                               atol=1e-9)


def test_weld_trajectory_takes_the_robot_model_and_the_real_joint_path(fast_cfg, paper_plan):
    """A RobotModel gives the dynamics of its pin.Model; the planner's JointPath is a
    JointPathLike (read-only phi_start/phi_end, the mypy protocol) at run time too."""
    from pipeweld.motion.trajectory import weld_trajectory
    from pipeweld.robot.model import load_model

    robot = load_model(fast_cfg)
    law = time_law_from_config(fast_cfg)
    t = law.sample_times(fast_cfg.weld.dt)[::40]
    joints = joint_trajectory(paper_plan.joint_path, law, t)
    by_robot = weld_trajectory(joints, robot, fast_cfg)
    by_model = weld_trajectory(joints, robot.model, fast_cfg)
    np.testing.assert_array_equal(by_robot.dynamics.effort, by_model.dynamics.effort)
    np.testing.assert_array_equal(by_robot.dynamics.force_in_world,
                                  by_model.dynamics.force_in_world)
    assert by_robot.tip_error.max() < 1e-8  # the planned path is on the seam


# --------------------------------------------------------------------------- tool angle
def _tool_angle_by_atan2(q, cfg):
    """Independent tool angle: atan2 of link 6's direction (tip minus joint 6, from the
    FK positions), unwrapped along the weld by numpy (starts in (-pi, pi])."""
    points = forward_kinematics(q, cfg.robot.lengths).joint_positions_in_world
    d = points[:, -1] - points[:, -2]
    return np.unwrap(np.arctan2(d[:, 1], d[:, 0]))


@pytest.mark.slow
@pytest.mark.parametrize("start_angle", [None, -100.0, 0.0, 7.0])
def test_tool_angle_is_link6_atan2_unwrapped(fast_cfg, paper_cfg, paper_plan, start_angle):
    """tool_angle is link 6's absolute angle: atan2 of its direction, np.unwrap'ed, from
    (-pi, pi] at the first sample; phi + pi modulo 2 pi on the seam, whole turns from phi + pi
    when phi starts outside (-2 pi, 0] (15 turns at -100 rad, as the README now says).
    None is the paper weld at its own speed (every 10th sample). 1.5708 rad is refused by
    the planner (links 2..5 within the clearance margin), so it is not here."""
    from pipeweld.geometry.kinematics import wrap_angle
    from pipeweld.motion.trajectory import weld_trajectory
    from pipeweld.planning.planner import plan_weld_path
    from pipeweld.robot.model import load_model

    if start_angle is None:
        cfg, path = paper_cfg, paper_plan
    else:
        cfg = fast_cfg.replace(**{"weld.start_angle": start_angle})
        path = plan_weld_path(cfg)
    law = time_law_from_config(cfg)
    t = law.sample_times(cfg.weld.dt)[:: 10 if start_angle is None else 1]
    traj = weld_trajectory(joint_trajectory(path.joint_path, law, t), load_model(cfg), cfg)
    expected = _tool_angle_by_atan2(traj.q, cfg)
    np.testing.assert_allclose(traj.tool_angle, expected, rtol=0, atol=1e-9)
    assert -np.pi - 1e-9 < traj.tool_angle[0] <= np.pi + 1e-9
    np.testing.assert_allclose(wrap_angle(traj.tool_angle - traj.phi - np.pi + 1.0), 1.0,
                               rtol=0, atol=1e-8)  # +1 keeps the wrap away from its cut
    turns = (traj.tool_angle[0] - traj.phi[0] - np.pi) / (2 * np.pi)
    expected_turns = -np.ceil(traj.phi[0] / (2 * np.pi))  # e.g. 15 at -100 rad
    np.testing.assert_allclose(turns, expected_turns, rtol=0, atol=1e-9)


def test_seam_tool_angle_shifts_whole_turns_only():
    """A joint path wound 15 turns away from the seam target is shifted by exactly 15
    turns, taken at the first sample and kept for every sample; one already on it is
    returned as it is."""
    from pipeweld.motion.trajectory import seam_tool_angle

    rng = np.random.default_rng(12)
    target = np.cumsum(rng.uniform(-0.1, 0.1, 50)) - 2.6
    link6 = target + 2 * np.pi * 15 + rng.uniform(-1e-3, 1e-3, 50)
    np.testing.assert_allclose(seam_tool_angle(link6, target), link6 - 30 * np.pi,
                               rtol=0, atol=1e-12)
    on_it = target + 1e-3
    assert np.array_equal(seam_tool_angle(on_it, target), on_it)
