"""Lifted poses (pipeweld.cycle.lifted): checked by forward kinematics and the Lagrange
condition of the least joint change."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.cycle.lifted import lifted_poses
from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.kinematics import task_jacobian, tip_pose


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
