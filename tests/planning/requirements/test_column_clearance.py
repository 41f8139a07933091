import numpy as np
import pytest

from pipeweld.planning.requirements.column_clearance import KEY, ColumnClearance
from pipeweld.planning.requirements.requirement import SampledClearance
from pipeweld.planning.requirements.requirement_set import requirement_set
from tests.planning.requirements.small_arm import (
    clearance,
    dense,
    hinge_sample,
    joints,
    path_sample,
    random_q,
    small_cfg,
)

IN_PLANE = {"construction.kind": "coplanar"}


def test_reads_its_key_and_where_the_column_stands():
    cfg = small_cfg(**{"planner.plinth_margin": 0.08, **IN_PLANE})
    col = requirement_set(cfg).of(ColumnClearance)
    assert (col.margin, col.in_plane) == (0.08, True)
    assert not requirement_set(small_cfg()).of(ColumnClearance).in_plane  # stacked: behind


def _to_column(p, h):
    """Exact distance of points p (..., 2) to the column x = 0, z in [0, h]."""
    return np.hypot(p[..., 0], p[..., 1] - np.clip(p[..., 1], 0.0, h))


def test_the_column_distance_is_the_brute_force_minimum():
    cfg = small_cfg(**IN_PLANE)
    pts = joints(cfg, random_q(cfg, 100, seed=3))
    clear = clearance(cfg, pts)
    tip, j6 = pts[:, 5], pts[:, 4]
    axis = (tip - j6) / np.linalg.norm(tip - j6, axis=-1, keepdims=True)
    nozzle, back = tip - 0.015 * axis, tip - (0.015 + 0.2) * axis
    bodies = [(pts[:, 1], pts[:, 2], 0.05), (pts[:, 2], pts[:, 3], 0.05),
              (pts[:, 3], pts[:, 4], 0.05), (j6, back, 0.05), (back, nozzle, 0.015)]
    brute = np.min([_to_column(dense(a, b), 1.2).min(axis=-1) - w - 0.05
                    for a, b, w in bodies], axis=0)
    # Dense samples 1 m / 4000 apart: the true distance is at most that below theirs.
    assert np.all(clear.plinth_min <= brute + 1e-12)
    assert np.all(brute - clear.plinth_min < 2.5e-4)


def test_a_link_beside_the_column_by_hand():
    cfg = small_cfg(**IN_PLANE)
    # Link 3 vertical at x = 0.4 from z = 2 down to z = 1, beside the column (top at 1.2).
    pts = np.array([[[0.0, 1.2], [0.4, 2.0], [0.4, 1.0], [1.4, 1.0], [2.4, 1.0], [3.0, 1.0]]])
    assert clearance(cfg, pts).plinth_min[0] == pytest.approx(0.4 - 0.1, abs=1e-12)


def test_its_margin_is_the_margin_of_the_pairs_with_the_column():
    col = ColumnClearance(0.05, True)
    assert col.pair_margin("column", "link4") == (0.05, KEY)
    assert col.pair_margin("column", "torch") == (0.05, KEY)
    assert col.pair_margin("link2", "link4") is None
    assert col.pair_margin("column", "pipe") is None and col.pair_margin("column", "floor") is None


def test_checks_hinges_and_the_trajectory_margin():
    cfg = small_cfg(**IN_PLANE)
    pts = np.array([[[0.0, 1.2], [0.4, 2.0], [0.4, 1.0], [1.4, 1.0], [2.4, 1.0], [3.0, 1.0]]])
    clear = clearance(cfg, pts)
    col = ColumnClearance(0.35, True)
    (check,) = col.path_checks(path_sample(clear, np.zeros((1, 6))))
    assert not check.ok[0] and check.valid == ">= planner.plinth_margin 0.35 m"
    soft, hard = col.hinges(hinge_sample(clear, 1, clearance_target=0.6, headroom=0.0))
    np.testing.assert_allclose(hard.values, [(0.35 - 0.3) * 1000.0])
    np.testing.assert_allclose(soft.values, [(0.6 - 0.3) / 0.6])
    s = SampledClearance(np.ones(2), None, np.array([0.2, 0.5]), None)
    assert col.sampled_margin(s).check == "plinth_clearance"
    assert ColumnClearance(0.35, False).sampled_margin(s) is None  # not an obstacle
