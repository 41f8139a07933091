"""Tests of robot.visual_geometry: the URDF visual boxes and marker spheres vs closed-form FK."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.geometry.construction import arm_layout, link6_body_length
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.robot.description import render_robot_urdf
from pipeweld.robot.visual_geometry import geometry_poses, robot_geometry


# --------------------------------------------------------------------------- robot geometry
def test_markers_sit_on_the_closed_form_joints_and_tip(paper_cfg, paper_urdf):
    robot = robot_geometry(paper_urdf)
    rng = np.random.default_rng(11)
    q = rng.uniform(-np.pi, np.pi, size=(5, 6))
    q[:, 0] = 3.45 + rng.uniform(-0.5, 0.5, size=5)
    poses = geometry_poses(robot, q)
    joints = forward_kinematics(q, paper_cfg.robot.lengths).joint_positions_in_world
    layout = arm_layout(paper_cfg)
    kinds = [kind for _, _, kind in robot.markers]
    assert kinds == ["joint"] * 5 + ["tip"]
    for k, (i, local, _) in enumerate(robot.markers):
        world = poses[:, i] @ local
        # on the joint's axis (its y: the axles' test below); the tip in link 6's plane
        if k == 5:
            np.testing.assert_allclose(world[:, 1, 3], layout.seam_y, atol=1e-9)
        np.testing.assert_allclose(world[:, 0, 3], joints[:, k, 0], atol=1e-9)
        np.testing.assert_allclose(world[:, 2, 3], joints[:, k, 1], atol=1e-9)
    # Every link box is centred between its two joints, in its layer; link 6's ends at the
    # back of the torch, and the torch reaches from there to the nozzle.
    l6 = paper_cfg.robot.link_lengths[4]
    body_end = link6_body_length(paper_cfg) / l6
    for k in range(5):
        i = robot.names.index(f"link{k + 2}_0")
        end = body_end if k == 4 else 1.0
        mid = joints[:, k] + 0.5 * end * (joints[:, k + 1] - joints[:, k])
        np.testing.assert_allclose(poses[:, i, [0, 2], 3], mid, atol=1e-9)
        np.testing.assert_allclose(poses[:, i, 1, 3], layout.body(f"link{k + 2}").y_centre,
                                   atol=1e-12)
    torch = poses[:, robot.names.index("torch_0")]
    nozzle = 1.0 - paper_cfg.torch.stickout / l6
    mid = joints[:, 4] + 0.5 * (body_end + nozzle) * (joints[:, 5] - joints[:, 4])
    np.testing.assert_allclose(torch[:, [0, 2], 3], mid, atol=1e-9)
    np.testing.assert_allclose(torch[:, 1, 3], layout.seam_y, atol=1e-12)


@pytest.mark.parametrize("override", [{}, {"construction.column": "in_plane"},
                                      {"construction.kind": "coplanar"}])
def test_joint_axles_span_the_layers_of_the_links_they_join(override, paper_cfg):
    """Joint k's axle runs along the joint axis over link k-1's and link k's extents."""
    cfg = paper_cfg.replace(**override)
    layout = arm_layout(cfg)
    robot = robot_geometry(render_robot_urdf(cfg))
    q = np.random.default_rng(5).uniform(-np.pi, np.pi, size=(3, 6)) + [3.45, 0, 0, 0, 0, 0]
    poses = geometry_poses(robot, q)
    joints = [m for m in robot.markers if m[2] == "joint"]
    assert len(joints) == 5
    for k, (i, local, _) in enumerate(joints):
        parent = layout.body("column" if k == 0 else f"link{k + 1}")
        child = layout.body(f"link{k + 2}")
        lo = min(b.y_centre - b.half_depth for b in (parent, child))
        hi = max(b.y_centre + b.half_depth for b in (parent, child))
        world = poses[:, i] @ local
        np.testing.assert_allclose(np.abs(world[:, 1, 2]), 1.0, atol=1e-12)  # along the axis
        np.testing.assert_allclose(world[:, 1, 3], 0.5 * (lo + hi), atol=1e-12)
        assert robot.marker_lengths[k] == pytest.approx(hi - lo, rel=1e-12)
    assert robot.marker_lengths[-1] == 0.0 and robot.markers[-1][2] == "tip"
