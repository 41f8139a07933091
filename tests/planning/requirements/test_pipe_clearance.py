import numpy as np
import pytest

from pipeweld.planning.requirements.pipe_clearance import FIELD, KEY, PipeClearance
from pipeweld.planning.requirements.requirement import HARD, SOFT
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


def test_reads_its_keys():
    cfg = small_cfg(**{"planner.clearance_margin": 0.07, "planner.clearance_target": 0.2})
    pipe = requirement_set(cfg).of(PipeClearance)
    assert (pipe.margin, pipe.target, pipe.soft_target) == (0.07, 0.2, 0.2)
    assert KEY == f"planner.{FIELD}" and KEY in PipeClearance.keys
    assert PipeClearance(0.3, 0.2).soft_target == 0.3  # never below the margin


def test_a_horizontal_link_over_the_pipe_by_hand():
    cfg = small_cfg()
    c, r, w = np.array([1.5, 1.2]), 0.3, 0.05
    # Links 2..5 along z = 1.9 from x = 0.5 to 4.5: link 3 passes over the pipe's top.
    x = np.array([0.5, 1.0, 2.0, 3.0, 4.0, 4.5])
    pts = np.column_stack([x, np.full(6, 1.9)])[None]
    clear = clearance(cfg, pts)
    expected = [np.hypot(*(c - [1.0, 1.9])) - r - w, 1.9 - 1.2 - r - w,
                np.hypot(*(c - [2.0, 1.9])) - r - w, np.hypot(*(c - [3.0, 1.9])) - r - w]
    np.testing.assert_allclose(clear.pipe[0], expected, rtol=0, atol=1e-12)
    assert clear.pipe_min[0] == pytest.approx(0.35, abs=1e-12)


def test_the_vectorised_margin_is_the_brute_force_minimum():
    cfg = small_cfg()
    pts = joints(cfg, random_q(cfg, 200, seed=1))
    clear = clearance(cfg, pts)
    p = dense(pts[:, 0:4], pts[:, 1:5])  # (200, 4, N, 2)
    brute = np.hypot(p[..., 0] - 1.5, p[..., 1] - 1.2).min(axis=(-1, -2)) - 0.3 - 0.05
    # The dense samples are 1 m / 4000 apart: the true minimum is at most that below.
    assert np.all(clear.pipe_min <= brute + 1e-12)
    assert np.all(brute - clear.pipe_min < 1e-6)


def test_its_verdicts_at_every_stage():
    pipe = PipeClearance(0.05, 0.6)
    m = node_measures(pipe=np.array([0.049, 0.05, 0.2, -0.1, 1.0]))
    np.testing.assert_array_equal(pipe.node_pass(m), [False, True, True, False, True])
    np.testing.assert_allclose(pipe.node_slack(m), m.pipe - 0.05)
    assert pipe.pair_margin("link3", "pipe") == (0.05, KEY)
    assert pipe.pair_margin("torch", "pipe") is None  # the torch's own margin
    assert pipe.pair_margin("link3", "floor") is None


def test_the_path_check_flags_the_samples_within_the_margin():
    cfg = small_cfg(**{"planner.clearance_margin": 0.4})
    pts = np.column_stack([[0.5, 1.0, 2.0, 3.0, 4.0, 4.5], np.full(6, 1.9)])
    z = np.array([1.9, 2.1, 1.8])  # pipe clearances 0.35, 0.55, 0.25
    chain = np.stack([pts + [0.0, dz - 1.9] for dz in z])
    clear = clearance(cfg, chain)
    (check,) = requirement_set(cfg).of(PipeClearance).path_checks(
        path_sample(clear, np.zeros((3, 6))))
    np.testing.assert_array_equal(check.ok, [False, True, False])
    assert check.valid == ">= planner.clearance_margin 0.4 m"


def test_hinges_are_the_shortfalls():
    cfg = small_cfg()
    pts = np.column_stack([[0.5, 1.0, 2.0, 3.0, 4.0, 4.5], np.full(6, 1.9)])
    chain = np.stack([pts + [0.0, dz] for dz in (-0.3, 0.0, 0.5)])
    clear = clearance(cfg, chain)
    v = clear.pipe_min  # 0.05, 0.35, 0.85
    pipe = PipeClearance(0.1, 0.6)
    soft, hard = pipe.hinges(hinge_sample(clear, 3, clearance_target=0.6))
    assert (soft.group, hard.group) == (SOFT, HARD)
    np.testing.assert_allclose(soft.values, np.maximum(0.6 - v, 0.0) / 0.6)
    np.testing.assert_allclose(hard.values, np.maximum(0.1 + 0.02 - v, 0.0) * 1000.0)
    assert hard.values[1] == 0.0 and hard.values[0] > 0.0
    (only,) = pipe.hinges(hinge_sample(clear, 3))  # no target: no soft barrier
    assert only.group == HARD
