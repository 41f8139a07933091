"""The window search against brute force: every node sequence of a 3 x 3 window over 4 rungs,
and the window's nodes against the coarse grid's nodes of the small arm."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.seam import seam_from_config
from pipeweld.planning.ladder import LadderPath, LadderSettings
from pipeweld.planning.nodes import grid_angles
from pipeweld.planning.search import build_ladder
from pipeweld.planning.window import Window, refine_path, window_nodes
from tests.planning.small_arm import coarse_cfg, hand_nodes, joint_steps, wrap

RUNGS, HALF, DPHI = 4, 1, 0.3
K = (2 * HALF + 1) ** 2
SETTINGS = LadderSettings(grid_count=24, reach=2, max_step=2.4, soft_step=0.5, step_weight=0.02)


def _hand_window(rng: np.random.Generator) -> Window:
    """Random window: Theta2, Theta3 drift along the rungs, wrist angles anywhere."""
    drift = DPHI * np.arange(RUNGS)[:, None]
    theta2 = drift + rng.uniform(-0.35, 0.35, (RUNGS, K))
    theta3 = -drift + rng.uniform(-0.35, 0.35, (RUNGS, K))
    nodes = hand_nodes(rng, RUNGS, 2 * HALF + 1, infeasible=0.0)
    return Window(theta2=theta2, theta3=theta3, nodes=nodes)


def _problem(seed: int, levels: int = 2):
    rng = np.random.default_rng(seed)
    win = _hand_window(rng)
    costs = tuple(rng.uniform(1.0, 10.0, (RUNGS, K)) for _ in range(levels))
    weighted = rng.uniform(1.0, 10.0, (RUNGS, K))
    penalty = rng.uniform(0.0, 0.5, (RUNGS, K))
    allowed = rng.uniform(size=(RUNGS, K)) < 0.85
    phi = 1.0 + DPHI * np.arange(RUNGS)
    tool = phi + math.pi
    return win, phi, costs, weighted, penalty, allowed, tool


def _brute_force(win, costs, penalty, allowed, slack):
    """The refined path by enumeration: lexicographic caps, then the least smoothness cost."""
    seqs = np.array(list(itertools.product(range(K), repeat=RUNGS)))  # (P, S)
    rows = np.arange(RUNGS)
    t2, t3 = win.theta2[rows, seqs], win.theta3[rows, seqs]
    t4 = win.nodes.theta4.reshape(RUNGS, K)[rows, seqs]
    t5 = win.nodes.theta5.reshape(RUNGS, K)[rows, seqs]
    d2, d3 = np.diff(t2, axis=1), np.diff(t3, axis=1)
    steps = joint_steps(d2, d3, wrap(np.diff(t4, axis=1)), wrap(np.diff(t5, axis=1)), DPHI)
    reach = (SETTINGS.reach + 0.5) * 2.0 * math.pi / SETTINGS.grid_count
    edge_ok = (np.abs(steps).max(axis=0) <= SETTINGS.max_step) & (np.abs(d2) <= reach) & (
        np.abs(d3) <= reach
    )
    keep = allowed[rows, seqs].all(axis=1) & edge_ok.all(axis=1)
    peaks = []
    for c in costs:
        path_peak = c[rows, seqs].max(axis=1)
        peaks.append(float(path_peak[keep].min()))
        keep &= path_peak <= peaks[-1] * (1.0 + slack) + 1e-12
    wsoft = SETTINGS.step_weight / DPHI**2
    over = np.maximum(np.abs(steps) - SETTINGS.soft_step, 0.0)
    smooth = (steps**2 + wsoft * over**2).sum(axis=(0, 2)) + penalty[rows, seqs].sum(axis=1)
    smooth = np.where(keep, smooth, np.inf)
    best = int(np.argmin(smooth))
    return seqs[best], float(smooth[best]), peaks, int(edge_ok.all(axis=1).sum()), len(seqs)


@pytest.mark.parametrize("seed", range(8))
def test_refine_path_equals_exhaustive_enumeration_of_the_window(seed):
    win, phi, costs, weighted, penalty, allowed, tool = _problem(seed)
    slack = 0.05
    got = refine_path(win, phi, costs, weighted, penalty, allowed, SETTINGS, slack, tool)
    idx, total, peaks, smooth_paths, all_paths = _brute_force(win, costs, penalty, allowed, slack)
    assert 0 < smooth_paths < all_paths  # the edge limits cut some paths, not all
    np.testing.assert_array_equal(got.index[:, 0], idx)
    assert got.total == pytest.approx(total, rel=1e-12)
    rows = np.arange(RUNGS)
    # The path's own peaks, each within its level's cap over the least peak.
    assert got.peaks == tuple(float(c[rows, idx].max()) for c in costs)
    assert all(p <= b * (1.0 + slack) + 1e-12 for p, b in zip(got.peaks, peaks, strict=True))
    np.testing.assert_array_equal(got.cost, weighted[rows, idx])
    np.testing.assert_array_equal(got.phi, phi)


def test_refine_path_link_angles_are_the_window_nodes_unwrapped():
    win, phi, costs, weighted, penalty, allowed, tool = _problem(1)
    got = refine_path(win, phi, costs, weighted, penalty, allowed, SETTINGS, 0.05, tool)
    rows, idx = np.arange(RUNGS), got.index[:, 0]
    theta = got.link_angles
    np.testing.assert_allclose(theta[:, 0], win.theta2[rows, idx], rtol=0, atol=1e-15)
    for col, raw in ((2, win.nodes.theta4), (3, win.nodes.theta5)):
        raw = raw.reshape(RUNGS, K)[rows, idx]
        np.testing.assert_allclose(wrap(theta[:, col] - raw), 0.0, atol=1e-12)
        assert np.abs(np.diff(theta[:, col])).max() <= math.pi
        assert abs(theta[0, col] - theta[0, col - 1]) <= math.pi  # within half a turn
    np.testing.assert_array_equal(theta[:, 4], tool)


def test_the_cap_slack_lets_the_smoother_path_win():
    """A zero slack and a wide one give different paths: the caps are applied."""
    differs = 0
    for seed in range(8):
        win, phi, costs, weighted, penalty, allowed, tool = _problem(seed, levels=1)
        tight = refine_path(win, phi, costs, weighted, penalty, allowed, SETTINGS, 0.0, tool)
        wide = refine_path(win, phi, costs, weighted, penalty, allowed, SETTINGS, 10.0, tool)
        assert wide.total <= tight.total
        assert tight.peaks[0] <= wide.peaks[0]
        differs += not np.array_equal(tight.index, wide.index)
    assert differs > 0


def test_refine_path_refuses_an_empty_rung_and_a_window_without_edges():
    win, phi, costs, weighted, penalty, allowed, tool = _problem(0)
    empty = allowed.copy()
    empty[2] = False
    with pytest.raises(InfeasiblePath, match="no feasible path"):
        refine_path(win, phi, costs, weighted, penalty, empty, SETTINGS, 0.05, tool)
    stiff = LadderSettings(24, 2, max_step=1e-3, soft_step=1e-3, step_weight=0.0)
    with pytest.raises(InfeasiblePath, match="no feasible path"):
        refine_path(win, phi, costs, weighted, penalty, allowed, stiff, 0.05, tool)
    with pytest.raises(InfeasiblePath, match="no smooth path"):  # no levels: no cap pass
        refine_path(win, phi, (), weighted, penalty, allowed, stiff, 0.05, tool)


# --------------------------------------------------------------------------- the small arm
@pytest.fixture(scope="module")
def small(paper_cfg):
    cfg = coarse_cfg(paper_cfg)
    seam = seam_from_config(cfg)
    return cfg, seam, build_ladder(cfg, seam)


def test_window_nodes_are_the_coarse_nodes_at_the_centre(small):
    cfg, seam, ladder = small
    grid = ladder.branches[0]
    n = ladder.settings.grid_count
    rungs = len(ladder.phi)
    rng = np.random.default_rng(5)
    i, j = rng.integers(0, n, rungs), rng.integers(0, n, rungs)
    angles = grid_angles(n)
    link = np.zeros((rungs, 5))
    link[:, 0], link[:, 1] = angles[i], angles[j]
    coarse = LadderPath(ladder.phi, np.zeros((rungs, 1), np.int64), link, np.zeros(rungs), (), 0.0)
    factor, half = 4, 2
    win = window_nodes(seam, coarse, grid.model, n, factor, half)
    side = 2 * half + 1
    assert win.theta2.shape == (rungs, side * side)
    fine = 2.0 * math.pi / (n * factor) * np.arange(-half, half + 1)
    full = (rungs, side, side)
    want2 = np.broadcast_to(angles[i][:, None, None] + fine[None, :, None], full)
    want3 = np.broadcast_to(angles[j][:, None, None] + fine[None, None, :], full)
    np.testing.assert_allclose(win.theta2.reshape(full), want2, rtol=0, atol=1e-15)
    np.testing.assert_allclose(win.theta3.reshape(full), want3, rtol=0, atol=1e-15)
    rows = np.arange(rungs)
    centre = (rows, half, half)
    np.testing.assert_allclose(win.nodes.theta4[centre], grid.nodes.theta4[rows, i, j], atol=1e-12)
    np.testing.assert_allclose(win.nodes.theta5[centre], grid.nodes.theta5[rows, i, j], atol=1e-12)
    np.testing.assert_array_equal(win.nodes.feasible[centre], grid.nodes.feasible[rows, i, j])
    np.testing.assert_array_equal(win.nodes.winding[centre], grid.nodes.winding[rows, i, j])
    np.testing.assert_allclose(win.nodes.efforts[(slice(None),) + centre],
                               grid.nodes.efforts[:, rows, i, j], rtol=1e-5, atol=1e-4)
    # A window of half-width one coarse step (factor steps) reaches the next coarse node.
    wide = window_nodes(seam, coarse, grid.model, n, factor, factor)
    corner = (rows, 2 * factor, factor)
    step = wrap(wide.nodes.theta4[corner] - grid.nodes.theta4[rows, (i + 1) % n, j])
    np.testing.assert_allclose(step, 0.0, atol=1e-9)
