"""Dwells and radial moves (pipeweld.cycle.moves), against finite differences and FK."""

from __future__ import annotations

import numpy as np

from pipeweld.cycle.lifted import lifted_poses
from pipeweld.cycle.moves import QUINTIC_PEAK, RADIAL_KNOTS, Dwell, quintic, radial_move
from pipeweld.geometry.kinematics import tip_pose


def test_the_quintic_is_rest_to_rest_and_its_derivatives_are_its_differences():
    u = np.linspace(0.0, 1.0, 20001)
    s, ds, dds = quintic(u)
    assert (s[0], s[-1], ds[0], ds[-1], dds[0], dds[-1]) == (0.0, 1.0, 0.0, 0.0, 0.0, 0.0)
    np.testing.assert_allclose(np.gradient(s, u)[1:-1], ds[1:-1], rtol=0, atol=1e-7)
    np.testing.assert_allclose(np.gradient(ds, u)[1:-1], dds[1:-1], rtol=0, atol=1e-6)
    assert ds.max() == np.float64(QUINTIC_PEAK)


def test_a_dwell_holds_its_pose_at_rest():
    q = np.arange(6.0)
    s = Dwell(q, 2.0).states(np.array([0.0, 1.0, 2.0]))
    np.testing.assert_array_equal(s.q, np.tile(q, (3, 1)))
    assert not s.dq.any() and not s.ddq.any()


def test_touchdown_moves_the_tip_along_the_normal_at_the_touch_speed(paper_cfg, paper_plan):
    jp = paper_plan.joint_path
    lift, speed, lengths = 0.03, 0.01, paper_cfg.robot.lengths
    d = np.linspace(0.0, lift, RADIAL_KNOTS)
    q0 = np.repeat(jp.evaluate(np.array([jp.phi_start])).q, d.size, axis=0)
    poses = lifted_poses(q0, np.full(d.size, jp.phi_start), d, jp.seam.centre_in_world,
                         jp.seam.radius, lengths)
    move = radial_move(poses, lift, True, speed)
    t = np.linspace(0.0, move.duration, 4001)
    s = move.states(t)
    np.testing.assert_allclose(s.q[[0, -1]], poses[[-1, 0]], rtol=0, atol=1e-12)
    assert not s.dq[[0, -1]].any() and np.abs(s.ddq[[0, -1]]).max() <= 1e-12
    tip = tip_pose(s.q, lengths)
    radial = np.array([np.cos(jp.phi_start), np.sin(jp.phi_start)])
    off = (tip[:, :2] - jp.seam.centre_in_world) @ radial - jp.seam.radius
    across = (tip[:, :2] - jp.seam.centre_in_world) @ np.array([-radial[1], radial[0]])
    np.testing.assert_allclose(across, 0.0, rtol=0, atol=1e-6)  # spline between the knots
    np.testing.assert_allclose(off[0], lift, atol=1e-9)
    np.testing.assert_allclose(off[-1], 0.0, atol=1e-9)
    assert np.abs(np.gradient(off, t)).max() <= speed * 1.001
    np.testing.assert_allclose(np.gradient(s.q, t, axis=0)[1:-1], s.dq[1:-1], rtol=0, atol=1e-6)
    np.testing.assert_allclose(np.gradient(s.dq, t, axis=0)[1:-1], s.ddq[1:-1], rtol=0,
                               atol=1e-5)
