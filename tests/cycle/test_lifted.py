"""Lifted poses (pipeweld.cycle.lifted): checked by forward kinematics and the Lagrange
condition of the least joint change; the lift that keeps the clearances against the
least-norm one and a dense sampling of the links."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.cycle.lifted import clearance_slack, lifted_poses
from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.kinematics import forward_kinematics, task_jacobian, tip_pose


@pytest.fixture(scope="module")
def seam_poses(paper_plan):
    jp = paper_plan.joint_path
    phi = np.linspace(jp.phi_start, jp.phi_end, 97)
    return jp, phi, np.asarray(jp.evaluate(phi).q)


def test_the_tip_is_lifted_along_the_normal_with_the_tool_kept(paper_cfg, seam_poses):
    jp, phi, q = seam_poses
    rng = np.random.default_rng(16)
    lift = rng.uniform(0.0, 0.2, phi.size)
    up = lifted_poses(q, phi, lift, jp.seam.centre_in_world, jp.seam.radius,
                      paper_cfg.robot.lengths)
    pose, before = tip_pose(up, paper_cfg.robot.lengths), tip_pose(q, paper_cfg.robot.lengths)
    radial = np.column_stack([np.cos(phi), np.sin(phi)])
    want = jp.seam.centre_in_world + (jp.seam.radius + lift)[:, None] * radial
    np.testing.assert_allclose(pose[:, :2], want, rtol=0, atol=1e-9)
    np.testing.assert_allclose(pose[:, 2], before[:, 2], rtol=0, atol=1e-9)  # same turns too
    np.testing.assert_array_equal(up[:, 0], q[:, 0])  # the plinth stays


def test_zero_lift_is_the_weld_pose_and_the_change_is_nearly_least(paper_cfg, seam_poses):
    jp, phi, q = seam_poses
    lengths = paper_cfg.robot.lengths
    same = lifted_poses(q, phi, 0.0, jp.seam.centre_in_world, jp.seam.radius, lengths)
    np.testing.assert_allclose(same, q, rtol=0, atol=1e-12)
    up = lifted_poses(q, phi, 0.05, jp.seam.centre_in_world, jp.seam.radius, lengths)
    # The least change q - q0 is normal to the constraint manifold (Lagrange): its part
    # in the null space of J(q) is second order, small beside the change itself.
    change = up[:, 1:] - q[:, 1:]
    jac = task_jacobian(up, lengths)[:, :, 1:]
    row = np.linalg.pinv(jac) @ (jac @ change[:, :, None])
    null = change - row[:, :, 0]
    assert (np.linalg.norm(null, axis=1) <= 0.05 * np.linalg.norm(change, axis=1)).all()


def test_a_lift_out_of_reach_is_refused_naming_the_seam_angle(paper_cfg, seam_poses):
    jp, phi, q = seam_poses
    with pytest.raises(InfeasiblePath, match="cannot be lifted") as info:
        lifted_poses(q[:3], phi[:3], 50.0, jp.seam.centre_in_world, jp.seam.radius,
                     paper_cfg.robot.lengths)
    assert info.value.phi == pytest.approx(phi[0])  # the first that fails
    assert not info.value.value <= 1e-9
    assert "a smaller cycle.lift" in str(info.value)
    with pytest.raises(InfeasiblePath, match=r"a smaller cycle\.park_lift"):
        lifted_poses(q[:1], phi[:1], 50.0, jp.seam.centre_in_world, jp.seam.radius,
                     paper_cfg.robot.lengths, "cycle.park_lift")


def test_the_kept_lift_holds_a_binding_clearance_the_least_norm_lift_breaks(example_plans):
    cfg, plans = example_plans
    jp = plans[0].path.joint_path  # the root's half A: link 4 at the pipe margin
    phi = np.linspace(jp.phi_start, jp.phi_end, 721)
    q = np.asarray(jp.evaluate(phi).q)
    slack = clearance_slack(cfg)
    args = (phi, cfg.cycle.lift, jp.seam.centre_in_world, jp.seam.radius, cfg.robot.lengths)
    plain = lifted_poses(q, *args)
    kept = lifted_poses(q, *args, "cycle.lift", slack)
    weld = slack(q).min()
    assert 0.0 <= weld <= 1e-3  # the weld binds a margin...
    assert slack(plain).min() < -0.01  # ...that the least-norm lift takes 10 mm off
    assert slack(kept).min() >= weld - 1e-4  # and the kept lift holds
    radial = np.column_stack([np.cos(phi), np.sin(phi)])
    want = jp.seam.centre_in_world + (jp.seam.radius + cfg.cycle.lift) * radial
    pose = tip_pose(kept, cfg.robot.lengths)
    np.testing.assert_allclose(pose[:, :2], want, rtol=0, atol=1e-9)
    np.testing.assert_allclose(pose[:, 2], tip_pose(q, cfg.robot.lengths)[:, 2], rtol=0,
                               atol=1e-9)
    # an independent clearance: links 2..5 to the pipe by a dense point sampling
    pts = forward_kinematics(kept, cfg.robot.lengths).joint_positions_in_world
    u = np.linspace(0.0, 1.0, 201)[:, None, None]
    centre = jp.seam.centre_in_world
    surface = np.inf
    for link in range(4):
        seg = pts[None, :, link] + u * (pts[None, :, link + 1] - pts[None, :, link])
        surface = min(surface, float(np.hypot(*(seg - centre).T).min()))
    gap = surface - cfg.pipe.radius - 0.5 * cfg.robot.width
    assert gap >= cfg.planner.clearance_margin + weld - 2e-4

