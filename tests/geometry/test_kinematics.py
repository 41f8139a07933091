"""Closed-form FK (Eq. 4) against Pinocchio against yourdfpy, and the task Jacobian."""

from __future__ import annotations

import io
import math

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from pipeweld.geometry.construction import arm_layout
from pipeweld.geometry.kinematics import forward_kinematics, task_jacobian, tip_pose, wrap_angle
from tests.conftest import random_q

JOINT_FRAMES = ("joint2", "joint3", "joint4", "joint5", "joint6")


def pinocchio_points(robot, q):
    """x, z of joints 2..6 and the tip, and the tool angle, from Pinocchio FK."""
    model = robot.model
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    pts = [data.oMi[model.getJointId(n)].translation for n in JOINT_FRAMES]
    tip = data.oMf[robot.tip_frame_id]
    pts.append(tip.translation)
    rot = tip.rotation
    return np.array(pts)[:, [0, 1, 2]], np.arctan2(rot[2, 0], rot[0, 0]), rot


@pytest.mark.parametrize("which", ["paper", "other"])
def test_closed_form_equals_pinocchio_equals_yourdfpy(which, paper_robot, other_cfg):
    from pipeweld.robot.model import load_model

    robot = paper_robot if which == "paper" else load_model(other_cfg)
    lengths = robot.cfg.robot.link_lengths
    urdf = yourdfpy.URDF.load(io.StringIO(robot.urdf), load_meshes=False,
                              build_collision_scene_graph=False, load_collision_meshes=False)
    rng = np.random.default_rng(1234)
    qs = random_q(rng, 50, robot.cfg.pipe.centre_height)
    closed = forward_kinematics(qs, lengths)
    layout = arm_layout(robot.cfg)  # joint k in the plane of link k, the tip in link 6's
    layer_y = [layout.body(f"link{k}").y_centre for k in range(2, 7)] + [layout.seam_y]
    for i, q in enumerate(qs):
        pts, tool, rot = pinocchio_points(robot, q)
        # every point lies in its link's plane, y = const
        np.testing.assert_allclose(pts[:, 1], layer_y, rtol=0.0, atol=1e-12)
        np.testing.assert_allclose(pts[:, [0, 2]], closed.joint_positions_in_world[i], atol=1e-12)
        assert abs(wrap_angle(tool - closed.tool_angle[i])) < 1e-12
        # Eq. (3)/(4): the tool frame's z axis is world -y (row 2 of the matrix is 0 0 -1)
        np.testing.assert_allclose(rot[:, 2], [0.0, -1.0, 0.0], atol=1e-12)
        urdf.update_cfg(q)
        tf = urdf.get_transform("electrode_tip", "world")
        np.testing.assert_allclose(tf[[0, 2], 3], closed.tip_position_in_world[i], atol=1e-12)
        np.testing.assert_allclose(tf[:3, :3], rot, atol=1e-12)


def test_eq4_by_hand_at_zero_and_quarter_turn(paper_cfg):
    lengths = np.array(paper_cfg.robot.link_lengths)
    outstretched = forward_kinematics([3.45, 0, 0, 0, 0, 0], lengths)
    np.testing.assert_allclose(outstretched.tip_position_in_world, [lengths.sum(), 3.45])
    # theta2 = +90 deg turns the whole arm straight up (+z)
    up = forward_kinematics([3.45, np.pi / 2, 0, 0, 0, 0], lengths)
    np.testing.assert_allclose(up.tip_position_in_world, [0.0, 3.45 + lengths.sum()], atol=1e-12)
    assert up.tool_angle == pytest.approx(np.pi / 2)
    # a single elbow: theta3 = +90 deg bends links 3..6 upward from the tip of link 2
    elbow = forward_kinematics([3.45, 0, np.pi / 2, 0, 0, 0], lengths)
    np.testing.assert_allclose(elbow.joint_positions_in_world[1], [lengths[0], 3.45], atol=1e-12)
    np.testing.assert_allclose(
        elbow.tip_position_in_world, [lengths[0], 3.45 + lengths[1:].sum()], atol=1e-12
    )


def test_task_jacobian_equals_finite_differences(paper_cfg):
    lengths = paper_cfg.robot.link_lengths
    rng = np.random.default_rng(7)
    qs = random_q(rng, 20)
    jac = task_jacobian(qs, lengths)
    h = 1e-6
    for j in range(6):
        dq = np.zeros(6)
        dq[j] = h
        fd = (tip_pose(qs + dq, lengths) - tip_pose(qs - dq, lengths)) / (2 * h)
        np.testing.assert_allclose(jac[:, :, j], fd, atol=1e-7)


def test_task_jacobian_equals_pinocchio_frame_jacobian(paper_robot):
    model = paper_robot.model
    data = model.createData()
    rng = np.random.default_rng(8)
    for q in random_q(rng, 10):
        jac = pin.computeFrameJacobian(
            model, data, q, paper_robot.tip_frame_id, pin.LOCAL_WORLD_ALIGNED
        )
        mine = task_jacobian(q, paper_robot.cfg.robot.link_lengths)
        np.testing.assert_allclose(mine[0], jac[0], atol=1e-12)
        np.testing.assert_allclose(mine[1], jac[2], atol=1e-12)
        # rotation about world -y increases the tool angle
        np.testing.assert_allclose(mine[2], -jac[4], atol=1e-12)


def test_fk_rejects_wrong_width():
    with pytest.raises(ValueError, match="6 columns"):
        forward_kinematics(np.zeros(5), [1, 1, 1, 1, 1])


def _wrap_by_turns(a: float) -> float:
    """Reference wrap: add or remove whole turns one at a time until a is in [-pi, pi)."""
    while a >= math.pi:
        a -= 2 * math.pi
    while a < -math.pi:
        a += 2 * math.pi
    return a


def test_wrap_angle_equals_wrapping_turn_by_turn():
    rng = np.random.default_rng(21)
    a = np.concatenate([rng.uniform(-40.0, 40.0, 2000),
                        [0.0, -math.pi, math.pi, 3 * math.pi, -5 * math.pi, 1e-12, 2 * math.pi]])
    w = wrap_angle(a)
    ref = np.array([_wrap_by_turns(float(x)) for x in a])
    np.testing.assert_allclose(w, ref, rtol=0, atol=1e-12)
    assert np.all((w >= -math.pi) & (w < math.pi))
    turns = (a - w) / (2 * math.pi)
    np.testing.assert_allclose(turns, np.round(turns), rtol=0, atol=1e-12)
    assert wrap_angle(math.pi) == -math.pi and wrap_angle(-math.pi) == -math.pi
    assert wrap_angle(0.25).shape == ()


def test_wrap_angle_float32_is_wrap_angle_in_float32():
    from pipeweld.geometry.kinematics import wrap_angle_float32

    rng = np.random.default_rng(22)
    a = rng.uniform(-20.0, 20.0, 5000).astype(np.float32)
    w = wrap_angle_float32(a)
    assert w.dtype == np.float32
    ref = np.array([_wrap_by_turns(float(x)) for x in a])
    # Same angle modulo 2 pi, to float32 rounding; only +-pi may come out as +pi.
    diff = wrap_angle(w.astype(float) - ref)
    np.testing.assert_allclose(diff, 0.0, rtol=0, atol=1e-5)
    assert np.all(np.abs(w) <= np.float32(math.pi))
    near = np.abs(np.abs(ref) - math.pi) > 1e-4
    np.testing.assert_allclose(w[near], ref[near], rtol=0, atol=1e-5)
