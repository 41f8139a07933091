"""The ladder's node evaluation against the arm's own forward kinematics and clearances."""

import math

import numpy as np
import pytest

from pipeweld.config.loading import load_config
from pipeweld.dynamics.planar_effort import gravity_efforts, planar_arm
from pipeweld.geometry.clearance import chain_clearance
from pipeweld.geometry.ik import relative_from_absolute
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.geometry.seam import seam_angles, seam_from_config, seam_points
from pipeweld.planning.nodes import grid_angles, node_grid
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.planning.search import node_model


@pytest.mark.parametrize(
    "overrides",
    [{}, {"construction.kind": "coplanar"}, {"construction.column": "in_plane"},
     {"robot.torch_mass": 2.0, "torch.radius": 0.03}],
    ids=["stacked", "coplanar", "column-in-plane", "heavy-wide-torch"],
)  # fmt: skip
def test_nodes_agree_with_forward_kinematics(overrides):
    cfg = load_config(overrides=overrides)
    seam = seam_from_config(cfg)
    phi = seam_angles(seam, math.radians(40.0))
    n = 24
    model = node_model(cfg, 1.0)
    nodes = node_grid(seam, phi, n, model, block=3)
    grid = grid_angles(n)
    rng = np.random.default_rng(5)
    r = rng.integers(0, len(phi), 400)
    i, j = rng.integers(0, n, 400), rng.integers(0, n, 400)
    tool = seam_points(seam, phi[r]).tool_angle
    theta = np.column_stack(
        [grid[i], grid[j], nodes.theta4[r, i, j], nodes.theta5[r, i, j], tool]
    )
    q = np.column_stack([np.full(400, cfg.pipe.centre_height), relative_from_absolute(theta)])
    pts = forward_kinematics(q, cfg.robot.lengths).joint_positions_in_world
    reach = nodes.passes["reach"][r, i, j]
    # Where the closed form is valid the tip is on the seam: the nodes are real poses.
    tip = seam_points(seam, phi[r]).tip_position_in_world
    np.testing.assert_allclose(pts[reach, 5], tip[reach], atol=1e-9)
    # Efforts: the node's float32 closed form equals the float64 one of the posed arm.
    # (Out of reach, the node's links 4 and 5 are clamped: not a pose, and never feasible.)
    tau = gravity_efforts(planar_arm(cfg), pts[..., 0])
    np.testing.assert_allclose(nodes.efforts[:, r, i, j].T[reach], tau[reach], rtol=2e-6, atol=2e-4)
    # Clearances: every constraint of a node is the arm's own surface clearance.
    cl = chain_clearance(pts, requirement_set(cfg).obstacles, cfg.pipe.centre_height)
    pl = cfg.planner
    def same(name, expected):
        np.testing.assert_array_equal(nodes.passes[name][r, i, j][reach], expected[reach])

    same("pipe", cl.pipe_min >= pl.clearance_margin)
    same("floor", cl.floor[:, 1:5].min(axis=1) >= pl.floor_margin)  # joints 3..6
    same("bodies", np.minimum(cl.pair_slack_min, cl.plinth_min - pl.plinth_margin) >= 0.0)
    assert reach.sum() > 100


@pytest.mark.parametrize(
    "overrides", [{}, {"construction.column": "in_plane"}], ids=["stacked", "column-in-plane"]
)
@pytest.mark.parametrize("sigma", [1.0, -1.0])
def test_nodes_evaluated_where_needed_are_the_complete_nodes(overrides, sigma):
    """complete=False: the same feasible nodes, the same values there, to the last bit."""
    cfg = load_config(overrides=overrides)
    seam = seam_from_config(cfg)
    phi = seam_angles(seam, math.radians(20.0))
    model = node_model(cfg, sigma)
    block = len(phi) - 1  # a last block of one rung: every axis of the rung's arrays is 1
    full = node_grid(seam, phi, 36, model, block=block)
    part = node_grid(seam, phi, 36, model, block=block, complete=False)
    ok = full.feasible
    assert 0.05 < ok.mean() < 0.95
    np.testing.assert_array_equal(part.feasible, ok)
    np.testing.assert_array_equal(part.theta4, full.theta4)
    np.testing.assert_array_equal(part.theta5, full.theta5)
    np.testing.assert_array_equal(part.elbow_sine, full.elbow_sine)
    for name in ("reach", "singularity"):
        np.testing.assert_array_equal(part.passes[name], full.passes[name])
    for name, mask in full.passes.items():  # the others: the same where a node was evaluated
        assert not (part.passes[name] & ~mask).any()
    np.testing.assert_array_equal(part.winding[ok], full.winding[ok])
    np.testing.assert_array_equal(part.efforts[:, ok], full.efforts[:, ok])
    np.testing.assert_array_equal(part.clearance[ok], full.clearance[ok])
