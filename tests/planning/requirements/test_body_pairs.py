import numpy as np

from pipeweld.planning.requirements.body_pairs import KEY, BodyPairs
from pipeweld.planning.requirements.requirement import HARD, SampledClearance
from pipeweld.planning.requirements.requirement_set import requirement_set
from tests.planning.requirements.small_arm import (
    clearance,
    dense,
    hinge_sample,
    joints,
    node_measures,
    path_sample,
    random_q,
    small_cfg,
)

COPLANAR = {"construction.kind": "coplanar"}


def _to_segment(p, a, b):
    """Exact distance of points p (..., N, 2) to segments a-b (..., 2)."""
    ab, ap = (b - a)[..., None, :], p - a[..., None, :]
    t = np.clip((ap * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-300), 0.0, 1.0)
    return np.linalg.norm(ap - t[..., None] * ab, axis=-1)


def test_reads_its_key():
    assert requirement_set(small_cfg(**{"planner.link_margin": 0.02})).of(BodyPairs).margin == 0.02
    assert BodyPairs.keys == (KEY,)


def test_the_pair_slack_is_the_brute_force_minimum_less_the_margins():
    cfg = small_cfg(**COPLANAR)
    reqs = requirement_set(cfg)
    pts = joints(cfg, random_q(cfg, 30, seed=4))
    clear = clearance(cfg, pts)
    tip, j6 = pts[:, 5], pts[:, 4]
    axis = (tip - j6) / np.linalg.norm(tip - j6, axis=-1, keepdims=True)
    back, nozzle = tip - 0.215 * axis, tip - 0.015 * axis
    seg = {f"link{k}": (pts[:, k - 2], pts[:, k - 1], 0.05) for k in range(2, 6)}
    seg["link6"], seg["torch"] = (j6, back, 0.05), (back, nozzle, 0.015)
    slack = []
    for a, b in reqs.obstacles.pairs:
        if a == "column":
            continue
        (a0, a1, wa), (b0, b1, wb) = seg[a], seg[b]
        d = np.minimum(_to_segment(dense(a0, a1), b0, b1).min(-1),
                       _to_segment(dense(b0, b1), a0, a1).min(-1))
        slack.append(d - wa - wb - reqs.pair_margin(a, b)[0])
    brute = np.min(slack, axis=0)
    assert np.all(clear.pair_slack_min <= brute + 1e-12)
    assert np.all(brute - clear.pair_slack_min < 2.5e-4)


def test_two_parallel_links_by_hand():
    cfg = small_cfg(**COPLANAR)
    # Links 2 and 4 parallel, 0.3 m apart (a zig-zag): slack 0.3 - 0.1 - link_margin.
    pts = np.array([[[0.0, 1.2], [1.0, 1.2], [1.0, 1.5], [0.0, 1.5], [0.0, 2.5], [0.6, 2.5]]])
    clear = clearance(cfg, pts)
    i = requirement_set(cfg).obstacles.pairs.index(("link2", "link4"))
    assert abs(clear.pairs[0, i] - (0.3 - 0.1)) < 1e-12
    assert clear.pair_slack_min[0] <= 0.3 - 0.1 - 0.01 + 1e-12


def test_its_verdicts():
    pairs = BodyPairs(0.01)
    m = node_measures(n=3, pair_slack=np.array([-1e-9, 0.0, 0.2]))
    np.testing.assert_array_equal(pairs.node_pass(m), [False, True, True])
    assert pairs.pair_margin("link2", "link5") == (0.01, KEY)
    assert pairs.pair_margin("link2", "torch") is None
    assert pairs.pair_margin("column", "link3") is None
    cfg = small_cfg(**COPLANAR)
    pts = np.array([[[0.0, 1.2], [1.0, 1.2], [1.0, 1.5], [0.0, 1.5], [0.0, 2.5], [0.6, 2.5]]])
    clear = clearance(cfg, pts)
    (hard,) = pairs.hinges(hinge_sample(clear, 1, clearance_target=0.6, headroom=0.0))
    assert hard.group == HARD  # no soft barrier between bodies
    np.testing.assert_allclose(hard.values, np.maximum(-clear.pair_slack_min, 0.0) * 1000.0)
    (check,) = pairs.path_checks(path_sample(clear, np.zeros((1, 6))))
    assert check.ok[0] == (clear.pair_slack_min[0] >= 0.0)
    assert pairs.sampled_margin(SampledClearance(np.ones(2), None, None, np.full(2, np.inf))) \
        is None  # no pairs
