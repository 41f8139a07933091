"""Tests of the 3-D collision check (pipeweld.robot.collision and its helpers).

coal's distances are checked against closed forms on a hand-made scene, the bounded
search against coal at every sample, the vectorised placements against Pinocchio, and
coal against the planner's 2-D clearances on the paper's planned path.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.config.job_config import Config
from pipeweld.exceptions import ModelError
from pipeweld.geometry.clearance import chain_clearance, pipe_distance
from pipeweld.geometry.construction import arm_layout
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.planning.requirements.requirement_set import requirement_set, workcell_pairs
from pipeweld.robot.batch_placements import batch_geometry_placements
from pipeweld.robot.collision import (
    CollisionScene,
    _Evaluator,
    check_trajectory,
    collision_scene,
    distance_table,
    workcell_collision_check,
)
from pipeweld.robot.collision_bounds import segment_distance_3d
from pipeweld.robot.collision_pairs import UNCHECKED, PairSpec
from pipeweld.robot.description import render_workcell_urdf

# A hand-made scene: "link2", a box (half sizes A, B, C) on a slider along z and a
# revolute joint about y; "link4", a plate parallel to the x-z plane at y = DY; the
# "pipe", a cylinder of radius R along y through (X0, 0, 0).
A, B, C = 0.8, 0.01, 0.05
DY, B4 = 0.1, 0.02
X0, R = 2.0, 0.5
_SCENE_TEMPLATE = """<?xml version="1.0"?>
<robot name="hand_made">
  <link name="world"/>
  <joint name="slide" type="prismatic"><parent link="world"/><child link="slider"/>
    <axis xyz="0 0 1"/><limit lower="-10" upper="10" effort="1" velocity="1"/></joint>
  <link name="slider"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="turn" type="revolute"><parent link="slider"/><child link="link2"/>
    <axis xyz="0 1 0"/><limit lower="-10" upper="10" effort="1" velocity="1"/></joint>
  <link name="link2"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><box size="{A2} {B2} {C2}"/></geometry></collision></link>
  <joint name="plate_joint" type="fixed"><parent link="world"/><child link="link4"/>
    <origin xyz="0 {DY} 0"/></joint>
  <link name="link4"><collision><geometry><box size="8 {B42} 8"/></geometry></collision>
  </link>
  <joint name="pipe_joint" type="fixed"><parent link="world"/><child link="pipe"/>
    <origin xyz="{x0} 0 0" rpy="{half_pi} 0 0"/></joint>
  <link name="pipe"><collision><geometry><cylinder radius="{R}" length="2"/></geometry>
  </collision></link>
</robot>
"""


def _scene_urdf(x0: float = X0) -> str:
    return _SCENE_TEMPLATE.format(A2=2 * A, B2=2 * B, C2=2 * C, DY=DY, B42=2 * B4, R=R, x0=x0,
                                  half_pi=math.pi / 2)


def _box_to_pipe(q: np.ndarray, x0: float = X0) -> np.ndarray:
    """Closed form: the pipe axis to the rotated rectangle (box section in x-z), minus R
    (the distance when positive; its sign tells contact)."""
    z, theta = q[:, 0], q[:, 1]
    # the box frame is R_y(theta): local x = (cos, -sin) in world (x, z), local z = (sin, cos)
    px, pz = x0 - 0.0, 0.0 - z
    u = np.cos(theta) * px - np.sin(theta) * pz
    w = np.sin(theta) * px + np.cos(theta) * pz
    return np.hypot(np.maximum(np.abs(u) - A, 0.0), np.maximum(np.abs(w) - C, 0.0)) - R


def _hand_made(margins: tuple[float, float], x0: float = X0) -> CollisionScene:
    specs = (PairSpec("link2", "link4", margins[0], "test", False),
             PairSpec("link2", "pipe", margins[1], "test", True))
    return collision_scene(_scene_urdf(x0), specs)


def test_coal_distances_match_closed_forms_on_hand_made_poses():
    """A box against the cylinder (2-D rectangle-to-axis distance minus R) and against a
    plate in a parallel plane (DY - B - B4 wherever their x-z sections overlap)."""
    rng = np.random.default_rng(7)
    q = np.column_stack([rng.uniform(-1.0, 1.0, 400), rng.uniform(-math.pi, math.pi, 400)])
    q[:3] = [[0.0, 0.0], [0.0, math.pi / 2], [0.3, 0.7]]
    scene = _hand_made((0.0, 0.0))
    table = distance_table(scene, q)
    np.testing.assert_allclose(table[:, 0], DY - B - B4, atol=1e-9)
    clear = _box_to_pipe(q)
    apart = clear > 1e-3
    assert apart.sum() > 300
    np.testing.assert_allclose(table[apart, 1], clear[apart], atol=1e-9)
    # box flat (theta = 0) sunk into the top of the pipe: penetration depth R + C - z
    flat = np.array([[R + C - d, 0.0] for d in (0.001, 0.01, 0.03)])
    flat_scene = collision_scene(_scene_urdf(0.0), scene.pairs)
    np.testing.assert_allclose(distance_table(flat_scene, flat)[:, 1],
                               [-0.001, -0.01, -0.03], atol=1e-6)


def test_check_finds_the_closed_form_minimum_counts_and_witness_points():
    rng = np.random.default_rng(11)
    n = 500
    q = np.column_stack([rng.uniform(-1.0, 1.0, n), rng.uniform(-math.pi, math.pi, n)])
    t, phi = np.arange(n) * 0.5, np.arange(n) * 0.01
    margin = 0.8
    res = check_trajectory(_hand_made((DY, margin)), q, t, phi)
    plate, pipe = res.pairs
    assert (plate.a, plate.b, pipe.a, pipe.b) == ("link2", "link4", "link2", "pipe")
    assert plate.min_distance == pytest.approx(DY - B - B4, abs=1e-9)
    assert plate.below_margin == n and plate.contacts == 0 and not plate.ok
    clear = _box_to_pipe(q)
    i = int(np.argmin(clear))
    assert pipe.min_distance == pytest.approx(clear[i], abs=1e-9)
    assert (pipe.sample, pipe.time, pipe.phi) == (i, t[i], phi[i])
    assert pipe.contacts == 0 and pipe.below_margin == np.count_nonzero(clear < margin) > 0
    assert pipe.below_margin < pipe.evaluations < n  # the bounds spared most samples
    a, b = np.array(pipe.point_a_in_world), np.array(pipe.point_b_in_world)
    assert np.linalg.norm(a - b) == pytest.approx(pipe.min_distance, abs=1e-6)
    assert np.hypot(b[0] - X0, b[2]) == pytest.approx(R, abs=1e-6)  # on the pipe surface
    assert res.ok is False and res.contacts == 0
    # the pipe moved in reach of the box: the contacts are the closed form's
    near = check_trajectory(_hand_made((0.0, 0.05), x0=1.2), q, t, phi).pairs[1]
    clear = _box_to_pipe(q, 1.2)
    assert near.contacts == np.count_nonzero(clear <= 0.0) > 0
    assert near.below_margin == np.count_nonzero(clear < 0.05) > near.contacts
    assert near.min_distance < 0.0 and not near.ok
    with pytest.raises(ValueError, match="q must be"):
        check_trajectory(_hand_made((0.0, 0.0)), np.zeros((0, 2)), [], [])


def test_segment_distance_matches_brute_force_including_parallel_segments():
    rng = np.random.default_rng(3)
    n = 300
    a1, b1, a2 = (rng.normal(size=(n, 3)) for _ in range(3))
    b2 = a2 + rng.normal(size=(n, 3))
    b2[:50] = a2[:50] + 0.7 * (b1[:50] - a1[:50])  # parallel
    b2[50:60] = a2[50:60]  # a point
    s = np.linspace(0.0, 1.0, 401)
    p1 = a1[:, None, :] + s[None, :, None] * (b1 - a1)[:, None, :]
    p2 = a2[:, None, :] + s[None, :, None] * (b2 - a2)[:, None, :]
    brute = np.linalg.norm(p1[:, :, None, :] - p2[:, None, :, :], axis=-1).min(axis=(1, 2))
    got = segment_distance_3d(a1, b1, a2, b2)
    assert np.all(got <= brute + 1e-12)
    np.testing.assert_allclose(got, brute, atol=2e-3)  # the brute force's grid step


@pytest.fixture(scope="module")
def paper_scene(paper_cfg: Config) -> CollisionScene:
    return collision_scene(render_workcell_urdf(paper_cfg), workcell_pairs(paper_cfg))


@pytest.fixture(scope="module")
def paper_q(paper_weld) -> np.ndarray:
    return paper_weld[2]


def test_the_pairs_are_every_unjoined_pair_with_the_configured_margins(paper_cfg):
    specs = workcell_pairs(paper_cfg)
    names = [(p.a, p.b) for p in specs]
    assert len(names) == len(set(names)) == math.comb(9, 2) - len(UNCHECKED) == 28
    assert not set(names) & UNCHECKED
    pl, layout = paper_cfg.planner, arm_layout(paper_cfg)
    by = {(p.a, p.b): p for p in specs}
    assert by["link3", "pipe"].margin == pl.clearance_margin
    assert by["torch", "pipe"].margin == pl.torch_margin
    assert by["link5", "floor"].margin == pl.floor_margin
    for (a, b), p in by.items():
        if "pipe" in (a, b) or "floor" in (a, b):
            continue
        assert p.in_plane == ((a, b) in layout.in_plane_pairs)
        if not p.in_plane:
            ea, eb = layout.body(a), layout.body(b)
            axial = abs(ea.y_centre - eb.y_centre) - ea.half_depth - eb.half_depth
            assert p.margin == pytest.approx(min(paper_cfg.construction.gap, axial))
    coplanar = workcell_pairs(paper_cfg.replace(**{"construction.kind": "coplanar"}))
    for p in coplanar:
        if p.a.startswith("link") and p.b.startswith("link"):
            assert p.in_plane and p.margin == pl.link_margin


def test_batch_placements_equal_pinocchio_sample_by_sample(paper_scene, paper_q):
    q = paper_q[::97]
    batch = batch_geometry_placements(paper_scene.model, paper_scene.geometry, q)
    assert batch is not None
    by_pin = _Evaluator(paper_scene, q).placements()
    for got, want in zip(batch, by_pin, strict=True):
        np.testing.assert_allclose(got, want, atol=1e-12)


def test_the_bounded_search_equals_coal_at_every_sample(paper_scene, paper_q):
    """The check's minima and counts against pin.computeDistances at all the samples of
    the paper's weld (whatever the URDF's construction, contacts included)."""
    n = len(paper_q)
    t = np.arange(n, dtype=float)
    res = check_trajectory(paper_scene, paper_q, t, -t)
    table = distance_table(paper_scene, paper_q)
    assert res.samples == n and len(res.pairs) == table.shape[1]
    for p, column in zip(res.pairs, table.T, strict=True):
        assert p.min_distance == pytest.approx(column.min(), abs=1e-8), (p.a, p.b)
        assert column[p.sample] == pytest.approx(p.min_distance, abs=1e-8)
        assert p.contacts == np.count_nonzero(column <= 0.0)
        assert p.below_margin == np.count_nonzero(column < p.margin - 1e-9)
        assert (p.time, p.phi) == (t[p.sample], -t[p.sample])
    assert res.evaluations < n * len(res.pairs) / 3


def test_coal_agrees_with_the_planners_2d_clearances_within_the_half_widths(paper_cfg,
                                                                            paper_plan):
    """Links 2..5 to the pipe and the floor: 2-D centre-line distance - width/2 <= coal
    <= 2-D centre-line distance (a link's box is its centre line swept by +-width/2 in the
    plane and +-thickness/2 across it); the planner's clearances are the surface ones,
    centre-line - width/2. The pairs that share a plane: the planner's surface distance
    (centre lines less both half-widths) <= coal, and coal <= the centre-line distance
    for the column, which spans every layer."""
    q = paper_plan.q
    scene = collision_scene(render_workcell_urdf(paper_cfg), workcell_pairs(paper_cfg))
    table = distance_table(scene, q)
    column = {(p.a, p.b): k for k, p in enumerate(scene.pairs)}
    pts = forward_kinematics(q, paper_cfg.robot.link_lengths).joint_positions_in_world
    centre = np.array([paper_cfg.pipe.distance, paper_cfg.pipe.centre_height])
    half = 0.5 * paper_cfg.robot.width
    model = requirement_set(paper_cfg).obstacles
    plane = chain_clearance(pts, model, q[:, 0])
    for k in range(2, 6):
        line = pipe_distance(pts[:, k - 2], pts[:, k - 1], centre, paper_cfg.pipe.radius)
        np.testing.assert_allclose(paper_plan.pipe_clearance[:, k - 2], line - half, atol=1e-9)
        coal = table[:, column[f"link{k}", "pipe"]]
        assert np.all(line - half - 1e-9 <= coal) and np.all(coal <= line + 1e-9), k
        low = np.minimum(pts[:, k - 2, 1], pts[:, k - 1, 1])
        floor = table[:, column[f"link{k}", "floor"]]
        assert np.all(low - half - 1e-9 <= floor) and np.all(floor <= low + 1e-9), k
    assert model.pairs, "the paper's construction has pairs in one plane"
    for m, (a, b) in enumerate(model.pairs):
        if {a, b} & set(scene.missing):
            continue  # a workcell without the torch
        coal = table[:, column[a, b]]
        surface = plane.pairs[:, m]
        assert np.all(surface - 1e-9 <= coal), (a, b)
        if a == "column":
            widths = model.half_width_of(a) + model.half_width_of(b)
            assert np.all(coal <= surface + widths + 1e-9), (a, b)


def test_a_workcell_without_an_arm_link_is_refused(paper_cfg):
    urdf = render_workcell_urdf(paper_cfg).replace('<link name="link3">', '<link name="bar3">')
    urdf = urdf.replace('<child link="link3"/>', '<child link="bar3"/>').replace(
        '<parent link="link3"/>', '<parent link="bar3"/>')
    with pytest.raises(ModelError, match="link3"):
        workcell_collision_check(workcell_pairs(paper_cfg), urdf, np.zeros((1, 6)), [0.0], [0.0])


def test_a_failed_coal_distance_is_retried_and_otherwise_refused(monkeypatch):
    """coal at times returns -DBL_MAX instead of a distance: the check asks again at coal's
    default tolerance, and refuses to report it if that fails too."""
    import pinocchio as pin

    real = pin.computeDistance
    fails = {"left": 1}

    class _Failed:
        min_distance = -1.7976931348623157e308

    def flaky(geometry, data, k):
        if fails["left"] > 0:
            fails["left"] -= 1
            return _Failed()
        return real(geometry, data, k)

    q = np.array([[0.0, 0.0]])
    scene = _hand_made((0.0, 0.0))
    monkeypatch.setattr(pin, "computeDistance", flaky)
    res = check_trajectory(scene, q, [0.0], [0.0])
    assert fails["left"] == 0
    assert res.pairs[0].min_distance == pytest.approx(DY - B - B4, abs=1e-9)
    fails["left"] = 2
    with pytest.raises(ModelError, match="coal found no distance between"):
        check_trajectory(scene, q, [0.0], [0.0])


def test_the_result_refuses_counts_that_contradict_each_other():
    from pipeweld.robot.collision import CollisionCheck, PairDistance

    def pair(d, contacts, below, margin=0.01):
        return PairDistance("link2", "link4", margin, "test", d, 0, 0.0, 0.0, (0.0,) * 3,
                            (0.0,) * 3, contacts, below, 1)

    assert CollisionCheck((pair(-0.001, 2, 3),), 5, ()).ok is False
    assert CollisionCheck((pair(0.02, 0, 0),), 5, ()).ok is True
    assert CollisionCheck((pair(0.0, 1, 0, margin=0.0),), 5, ()).contacts == 1
    for bad in (pair(-0.001, 0, 3), pair(0.02, 1, 1), pair(-0.001, 3, 2), pair(0.0, 1, 9)):
        with pytest.raises(ValueError, match="link2-link4"):
            CollisionCheck((bad,), 5, ())
