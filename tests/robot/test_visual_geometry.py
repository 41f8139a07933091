"""Tests of robot.visual_geometry: the URDF visual boxes and marker spheres vs closed-form FK."""

from __future__ import annotations

import numpy as np

from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.robot.visual_geometry import geometry_poses, robot_geometry


# --------------------------------------------------------------------------- robot geometry
def test_markers_sit_on_the_closed_form_joints_and_tip(paper_cfg, paper_urdf):
    robot = robot_geometry(paper_urdf)
    rng = np.random.default_rng(11)
    q = rng.uniform(-np.pi, np.pi, size=(5, 6))
    q[:, 0] = 3.45 + rng.uniform(-0.5, 0.5, size=5)
    poses = geometry_poses(robot, q)
    joints = forward_kinematics(q, paper_cfg.robot.lengths).joint_positions_in_world
    kinds = [kind for _, _, kind in robot.markers]
    assert kinds == ["joint"] * 5 + ["tip"]
    for k, (i, local, _) in enumerate(robot.markers):
        world = poses[:, i] @ local
        np.testing.assert_allclose(world[:, 0, 3], joints[:, k, 0], atol=1e-9)
        np.testing.assert_allclose(world[:, 1, 3], 0.0, atol=1e-9)
        np.testing.assert_allclose(world[:, 2, 3], joints[:, k, 1], atol=1e-9)
    # Every link box is centred between its two joints.
    for k in range(5):
        i = robot.names.index(f"link{k + 2}_0")
        mid = 0.5 * (joints[:, k] + joints[:, k + 1])
        np.testing.assert_allclose(poses[:, i, [0, 2], 3], mid, atol=1e-9)
