import numpy as np

from pipeweld.geometry.clearance import (
    ObstacleModel,
    chain_clearance,
    chain_winding,
    column_distance,
    column_point_distance,
    point_segment_distance,
    segment_segment_distance,
    subtended_angle,
)


def dense(a, b, n=4001):
    t = np.linspace(0.0, 1.0, n)[:, None]
    return a + t * (b - a)


def test_point_segment_distance_against_dense_sampling():
    rng = np.random.default_rng(5)
    for _ in range(50):
        p, a, b = rng.uniform(-3, 3, (3, 2))
        ref = np.min(np.linalg.norm(dense(a, b) - p, axis=1))
        d = point_segment_distance(p, a, b)
        assert np.ndim(d) == 0
        # Sampling only over-estimates the distance, by at most half a sample spacing.
        half_spacing = 0.5 * np.linalg.norm(b - a) / 4000
        assert -1e-12 <= ref - d <= half_spacing + 1e-12
    # Degenerate segment = point distance.
    np.testing.assert_allclose(point_segment_distance([3.0, 4.0], [0.0, 0.0], [0.0, 0.0]), 5.0)


def test_segment_segment_and_column_distance_against_dense_sampling():
    rng = np.random.default_rng(6)
    a, b, c, d = (rng.uniform(-2, 2, (300, 2)) for _ in range(4))
    dist = segment_segment_distance(a, b, c, d)
    for i in range(0, 300, 15):
        pa, pc = dense(a[i], b[i], 401), dense(c[i], d[i], 401)
        ref = np.min(np.linalg.norm(pa[:, None] - pc[None], axis=2))
        # Both segments sampled: over-estimate by at most half of each sample spacing.
        bound = 0.5 * (np.linalg.norm(b[i] - a[i]) + np.linalg.norm(d[i] - c[i])) / 400
        assert -1e-12 <= ref - dist[i] <= bound + 1e-12
    crossing = segment_segment_distance([-1.0, 0.0], [1.0, 0.0], [0.0, -1.0], [0.0, 1.0])
    assert crossing == 0.0
    # Specialised column distance == generic segment distance to (0,0)-(0,h).
    h = rng.uniform(0.5, 3.0, 300)
    col = column_distance(a * 2, b * 2, h)
    gen = segment_segment_distance(
        a * 2, b * 2, np.zeros((300, 2)), np.column_stack([np.zeros(300), h])
    )
    np.testing.assert_allclose(col, gen, atol=1e-12)


def test_column_point_distance_against_dense_sampling_and_shared_ends():
    rng = np.random.default_rng(7)
    p = rng.uniform(-2, 3, (200, 2))
    h = rng.uniform(0.5, 2.5, 200)
    d = column_point_distance(p, h)
    for i in range(0, 200, 10):
        column = dense(np.zeros(2), np.array([0.0, h[i]]), 4001)
        ref = np.min(np.linalg.norm(column - p[i], axis=1))
        assert -1e-12 <= ref - d[i] <= 0.5 * h[i] / 4000 + 1e-12
    # By hand: beside, above and below the column of height 1.
    np.testing.assert_allclose(column_point_distance([[0.3, 0.5], [3.0, 5.0], [-3.0, -4.0]], 1.0),
                               [0.3, 5.0, 5.0], rtol=1e-15)  # fmt: skip
    # Ends' distances passed in (as the ladder shares them between links) change nothing,
    # bit for bit, also when they broadcast (an end common to every segment).
    a, b = rng.uniform(-2, 2, (2, 200, 2))
    ends = (column_point_distance(a, h), column_point_distance(b, h))
    assert np.array_equal(column_distance(a, b, h, ends), column_distance(a, b, h))
    a0 = a[:1]
    hb = np.full(200, h[0])
    shared = (column_point_distance(a0, h[:1]), column_point_distance(b, hb))
    assert np.array_equal(column_distance(np.broadcast_to(a0, b.shape), b, hb, shared),
                          column_distance(np.broadcast_to(a0, b.shape), b, hb))  # fmt: skip


def _obstacles(centre, radius, column, half_width=0.0):
    """An obstacle model of centre lines (no widths), the column in the plane of links 3..6."""
    pairs = tuple(("column", f"link{k}") for k in range(3, 7)) if column else ()
    return ObstacleModel(
        pipe_centre=np.asarray(centre, dtype=float), pipe_radius=radius, half_width=half_width,
        column_half_width=half_width, torch_radius=0.0, torch_span=(0.0, 0.0), pairs=pairs,
        pair_margins=np.zeros(len(pairs)),
    )  # fmt: skip


def test_chain_clearance_and_winding():
    centre = np.array([3.0, 3.45])
    # A chain wrapped around the centre at radius 2: angles pi, 2.4, 1.5, 0.5, -0.2, then a tip.
    ang = np.array([np.pi, 2.4, 1.5, 0.5, -0.2])
    pts = centre + 2.0 * np.column_stack([np.cos(ang), np.sin(ang)])
    tip = centre + 0.6 * np.array([np.cos(-0.2), np.sin(-0.2)])
    joints = np.vstack([pts, tip])
    np.testing.assert_allclose(chain_winding(joints, centre), -0.2 - np.pi, atol=1e-12)
    np.testing.assert_allclose(subtended_angle(pts[0], pts[1], centre), 2.4 - np.pi, atol=1e-12)
    cl = chain_clearance(joints, _obstacles(centre, 0.5, True), 3.45)
    chord = 2.0 * np.cos(np.abs(np.diff(ang)) / 2.0) - 0.5  # distance of a chord's middle
    np.testing.assert_allclose(cl.pipe, chord, atol=1e-12)
    np.testing.assert_allclose(cl.floor, joints[:, 1])
    assert cl.pairs.shape == (4,)
    gen = [
        segment_segment_distance(joints[k], joints[k + 1], [0, 0], [0, 3.45]) for k in range(1, 5)
    ]
    np.testing.assert_allclose(cl.pairs, gen, atol=1e-12)
    apart = chain_clearance(joints, _obstacles(centre, 0.5, False), None)
    assert np.all(np.isinf(apart.plinth_min))
    # A link through the pipe has negative clearance.
    through = chain_clearance(
        np.array([[0, 3.45], [6, 3.45], [6, 5], [7, 5], [7, 6], [8, 6]], float),
        _obstacles(centre, 0.5, False), None,
    )  # fmt: skip
    np.testing.assert_allclose(through.pipe[0], -0.5)


def _random_chains(rng, n):
    from pipeweld.geometry.kinematics import forward_kinematics

    q = np.zeros((n, 6))
    q[:, 0] = rng.uniform(0.5, 4.0, n)
    q[:, 1:] = rng.uniform(-np.pi, np.pi, (n, 5))
    lengths = np.array([3.22, 2.99, 2.76, 2.53, 2.30])
    return forward_kinematics(q, lengths).joint_positions_in_world, q[:, 0]


def test_floor_min_is_the_lowest_point_of_the_whole_chain_by_dense_sampling():
    rng = np.random.default_rng(31)
    joints, _ = _random_chains(rng, 60)
    cl = chain_clearance(joints, _obstacles([3.0, 3.45], 0.5, False), None)
    for i in range(60):
        dense_z = np.concatenate([dense(joints[i, k], joints[i, k + 1], 201)[:, 1]
                                  for k in range(5)])
        # The lowest point of straight links is a joint: sampling with ends is exact.
        np.testing.assert_allclose(cl.floor_min[i], dense_z.min(), rtol=1e-13, atol=1e-13)
    # Not the highest joint: the chains span metres of height.
    assert np.all(cl.floor.max(axis=-1) - cl.floor_min > 0.1)
    # By hand: a chain going down from (0, 2) to the tip at z = 0.25, with a lower joint 4.
    hand = np.array([[0, 2.0], [1, 1.5], [2, 0.5], [3, 0.2], [4, 0.7], [4.5, 0.25]])
    low = chain_clearance(hand, _obstacles([3.0, 3.45], 0.5, False), None)
    np.testing.assert_allclose(low.floor_min, 0.2)


def test_plinth_min_is_the_nearest_approach_of_links_3_to_6_to_the_column():
    rng = np.random.default_rng(32)
    joints, height = _random_chains(rng, 40)
    cl = chain_clearance(joints, _obstacles([3.0, 3.45], 0.5, True), height)
    for i in range(40):
        column = dense(np.zeros(2), np.array([0.0, height[i]]), 401)
        links = np.concatenate([dense(joints[i, k], joints[i, k + 1], 401) for k in range(1, 5)])
        ref = np.min(np.linalg.norm(links[:, None] - column[None], axis=2))
        # Sampling over-estimates by at most half of both sample spacings.
        bound = 0.5 * (np.max(np.linalg.norm(np.diff(joints[i, 1:], axis=0), axis=1))
                       + height[i]) / 400
        assert -1e-12 <= ref - cl.plinth_min[i] <= bound + 1e-12
    assert np.any(cl.plinth_min == 0.0) and np.any(cl.plinth_min > 0.5)
    # By hand, column of height 1: link 3 passes above the top (0, 1) at 0.8 (3-4-5
    # triangle), links 4 and 5 meet at joint 5 (0.4, 1.0), 0.4 from the top, link 6 is far.
    hand = np.array([[0, 1.0], [-0.5, 3.0], [1.0, 1.0], [0.4, 1.0], [2.0, 3.0], [3.0, 3.0]])
    got = chain_clearance(hand, _obstacles([3.0, 3.45], 0.5, True), 1.0)
    np.testing.assert_allclose(got.pairs, [0.8, 0.4, 0.4, np.sqrt(8.0)], rtol=1e-12)
    np.testing.assert_allclose(got.plinth_min, 0.4, rtol=1e-12)


def test_pipe_min_is_the_nearest_link_to_the_pipe_surface():
    centre = np.array([3.0, 3.45])
    # Links 2..5 as horizontal lines at known heights over the pipe's top (radius 0.5).
    pts = np.array([[2.0, 4.5], [4.0, 4.5], [2.0, 4.2], [4.0, 4.2], [2.0, 4.0], [4.0, 6.0]])
    cl = chain_clearance(pts, _obstacles(centre, 0.5, False), None)
    np.testing.assert_allclose(cl.pipe[:3], [0.55, point_segment_distance(centre, pts[1],
                                                                         pts[2]) - 0.5, 0.25])
    np.testing.assert_allclose(cl.pipe_min, cl.pipe.min())
    assert cl.pipe_min < cl.pipe.max()
