import numpy as np

from pipeweld.geometry.clearance import (
    chain_clearance,
    chain_winding,
    column_distance,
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


def test_chain_clearance_and_winding():
    centre = np.array([3.0, 3.45])
    # A chain wrapped around the centre at radius 2: angles pi, 2.4, 1.5, 0.5, -0.2, then a tip.
    ang = np.array([np.pi, 2.4, 1.5, 0.5, -0.2])
    pts = centre + 2.0 * np.column_stack([np.cos(ang), np.sin(ang)])
    tip = centre + 0.6 * np.array([np.cos(-0.2), np.sin(-0.2)])
    joints = np.vstack([pts, tip])
    np.testing.assert_allclose(chain_winding(joints, centre), -0.2 - np.pi, atol=1e-12)
    np.testing.assert_allclose(subtended_angle(pts[0], pts[1], centre), 2.4 - np.pi, atol=1e-12)
    cl = chain_clearance(joints, centre, 0.5, 3.45)
    chord = 2.0 * np.cos(np.abs(np.diff(ang)) / 2.0) - 0.5  # distance of a chord's middle
    np.testing.assert_allclose(cl.pipe, chord, atol=1e-12)
    np.testing.assert_allclose(cl.floor, joints[:, 1])
    assert cl.plinth.shape == (4,)
    gen = [
        segment_segment_distance(joints[k], joints[k + 1], [0, 0], [0, 3.45]) for k in range(1, 5)
    ]
    np.testing.assert_allclose(cl.plinth, gen, atol=1e-12)
    assert np.all(np.isinf(chain_clearance(joints, centre, 0.5, None).plinth))
    # A link through the pipe has negative clearance.
    through = chain_clearance(
        np.array([[0, 3.45], [6, 3.45], [6, 5], [7, 5], [7, 6], [8, 6]], float), centre, 0.5, None
    )
    np.testing.assert_allclose(through.pipe[0], -0.5)
