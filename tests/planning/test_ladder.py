"""The ladder's dynamic programmes against brute force on small random grids, and its
angle bookkeeping by hand."""

import itertools
import math

import numpy as np
import pytest

from pipeweld.exceptions import InfeasiblePath
from pipeweld.planning.ladder import (
    LadderSettings,
    bottleneck,
    box_bottleneck,
    edge_routes,
    grid_edges,
    grid_path_angles,
    smoothest_path,
    unwrap_path,
)
from tests.planning.small_arm import (
    enumerate_grid_paths,
    joint_steps,
    offsets,
    rolled_steps,
    wrap,
)


def _settings(n: int) -> LadderSettings:
    return LadderSettings(grid_count=n, reach=1, max_step=10.0, soft_step=10.0, step_weight=0.0)


def _brute_force_bottleneck(cost: np.ndarray, reach: int) -> float:
    """Least peak over every path on a periodic n x n grid, each step within ``reach``."""
    rungs, n, _ = cost.shape
    steps = list(itertools.product(range(-reach, reach + 1), repeat=2))
    best = np.inf
    for start in itertools.product(range(n), repeat=2):
        # Depth-first over the paths (small grids only).
        stack = [(0, start, cost[0][start])]
        while stack:
            r, (i, j), peak = stack.pop()
            if peak >= best:
                continue
            if r == rungs - 1:
                best = peak
                continue
            for a, b in steps:
                nxt = ((i + a) % n, (j + b) % n)
                stack.append((r + 1, nxt, max(peak, cost[r + 1][nxt])))
    return float(best)


def test_bottleneck_equals_brute_force_and_the_box_filter():
    rng = np.random.default_rng(11)
    for _ in range(4):
        n, rungs = 5, 4
        cost = rng.uniform(0.0, 10.0, (rungs, n, n)).astype(np.float32)
        cost[rng.uniform(size=cost.shape) < 0.3] = np.inf  # infeasible nodes
        e = grid_edges(n, 1, _settings(n), 0.1)
        flat = cost.reshape(rungs, n * n)
        gathered = bottleneck(flat, e.gather).value
        boxed = box_bottleneck(cost, 1).value
        assert float(gathered) == float(boxed)
        assert float(gathered) == _brute_force_bottleneck(cost, 1)


def test_bottleneck_routes_forbid_edges_and_report_where_paths_die():
    n, rungs = 4, 3
    cost = np.ones((rungs, n * n), dtype=np.float32)
    e = grid_edges(n, 1, _settings(n), 0.1)
    routes = np.broadcast_to(e.gather, (rungs,) + e.gather.shape).astype(np.int16).copy()
    routes[2] = n * n  # no edge into the last rung
    result = bottleneck(cost, e.gather, routes)
    assert np.isinf(result.value) and result.died_at == 2
    assert float(bottleneck(cost, e.gather).value) == 1.0


# --------------------------------------------------------------------------- edges
def test_grid_edges_gather_the_rolled_grid_and_cost_joints_2_and_3():
    n, m, dphi = 6, 2, 0.4
    s = LadderSettings(grid_count=n, reach=m, max_step=9.0, soft_step=0.5, step_weight=0.3)
    e = grid_edges(n, m, s, dphi)
    h = 2.0 * math.pi / n
    index = np.arange(n * n).reshape(n, n)
    assert [tuple(o) for o in e.offsets] == offsets(m)
    wsoft = s.step_weight / dphi**2
    for o, (a, b) in enumerate(offsets(m)):
        # The predecessor of node (i, j) along (a, b) is node (i - a, j - b), periodic.
        np.testing.assert_array_equal(e.gather[o], np.roll(index, (a, b), axis=(0, 1)).ravel())
        d2, d23 = a * h, (b - a) * h
        over = sum(max(abs(x) - s.soft_step, 0.0) ** 2 for x in (d2, d23))
        assert e.base_cost[o, 0] == pytest.approx(d2**2 + d23**2 + wsoft * over, rel=1e-6)
        assert e.base_big[o, 0] == pytest.approx(max(abs(d2), abs(d23)), rel=1e-6)
        assert e.step3[o, 0] == pytest.approx(b * h, rel=1e-6)


def _random_grid(seed: int, n: int = 4, rungs: int = 4):
    rng = np.random.default_rng(seed)
    t4 = rng.uniform(-math.pi, math.pi, (rungs, n, n))
    t5 = rng.uniform(-math.pi, math.pi, (rungs, n, n))
    theta45 = (t4.reshape(rungs, -1).astype(np.float32), t5.reshape(rungs, -1).astype(np.float32))
    return rng, t4.astype(np.float32), t5.astype(np.float32), theta45


@pytest.mark.parametrize("seed", range(4))
def test_edge_routes_keep_exactly_the_edges_within_the_step_limit(seed):
    n, rungs, dphi = 5, 4, 0.5
    rng, t4, t5, theta45 = _random_grid(seed, n, rungs)
    s = LadderSettings(grid_count=n, reach=1, max_step=2.5, soft_step=1.0, step_weight=0.0)
    e = grid_edges(n, 1, s, dphi)
    feasible = rng.uniform(size=(rungs, n * n)) < 0.8
    routes = edge_routes(theta45, e, s, dphi, feasible)
    assert (routes[0] == n * n).all()
    kept = 0
    for r in range(1, rungs):
        steps = rolled_steps(t4, t5, r, 1, dphi)  # (O, 5, n, n)
        ok = (np.abs(steps).max(axis=1) <= s.max_step).reshape(len(e.offsets), -1)
        ok &= feasible[r][None, :]
        np.testing.assert_array_equal(routes[r], np.where(ok, e.gather, n * n))
        kept += int(ok.sum())
    assert 0 < kept < (rungs - 1) * len(e.offsets) * n * n


# --------------------------------------------------------------------------- smoothest path
def _brute_smoothest(t4, t5, allowed, penalty, s, dphi):
    rungs, n, _ = t4.shape
    flat, moves = enumerate_grid_paths(n, rungs, s.reach)
    rows = np.arange(rungs)
    h = 2.0 * math.pi / n
    a4 = t4.reshape(rungs, -1).astype(float)[rows, flat]
    a5 = t5.reshape(rungs, -1).astype(float)[rows, flat]
    steps = joint_steps(moves[..., 0] * h, moves[..., 1] * h, wrap(np.diff(a4, axis=1)),
                        wrap(np.diff(a5, axis=1)), dphi)  # fmt: skip
    over = np.maximum(np.abs(steps) - s.soft_step, 0.0)
    edge = (steps**2 + s.step_weight / dphi**2 * over**2).sum(axis=(0, 2))
    total = edge + penalty.astype(float)[rows, flat].sum(axis=1)
    ok = allowed[rows, flat].all(axis=1) & (np.abs(steps).max(axis=(0, 2)) <= s.max_step)
    total = np.where(ok, total, np.inf)
    best = int(np.argmin(total))
    return flat[best], float(total[best]), int(ok.sum())


@pytest.mark.parametrize("seed", range(6))
def test_smoothest_path_equals_exhaustive_enumeration(seed):
    n, rungs, dphi = 4, 4, 0.5
    rng, t4, t5, theta45 = _random_grid(seed, n, rungs)
    s = LadderSettings(grid_count=n, reach=1, max_step=2.8, soft_step=0.8, step_weight=0.05)
    e = grid_edges(n, 1, s, dphi)
    allowed = rng.uniform(size=(rungs, n * n)) < 0.75
    penalty = rng.uniform(0.0, 2.0, (rungs, n * n)).astype(np.float32)
    phi = dphi * np.arange(rungs)
    flat, total = smoothest_path(allowed, penalty, theta45, e, s, phi)
    want, want_total, paths = _brute_smoothest(t4, t5, allowed, penalty, s, dphi)
    assert 0 < paths < n * n * 9 ** (rungs - 1)  # the limits cut some paths, not all
    np.testing.assert_array_equal(flat, want)
    assert total == pytest.approx(want_total, rel=1e-5)


def test_smoothest_path_refuses_where_no_path_continues():
    n, rungs, dphi = 4, 4, 0.5
    rng, _, _, theta45 = _random_grid(0, n, rungs)
    s = LadderSettings(grid_count=n, reach=1, max_step=2.8, soft_step=0.8, step_weight=0.05)
    e = grid_edges(n, 1, s, dphi)
    allowed = np.ones((rungs, n * n), dtype=bool)
    allowed[2] = False
    penalty = np.zeros((rungs, n * n), dtype=np.float32)
    with pytest.raises(InfeasiblePath) as info:
        smoothest_path(allowed, penalty, theta45, e, s, dphi * np.arange(rungs))
    assert info.value.phi == 2 * dphi


# --------------------------------------------------------------------------- angles
def test_unwrap_path_by_hand():
    two_pi = 2.0 * math.pi
    theta23 = np.array([[0.5, 0.7 + two_pi], [0.6, 0.9 + two_pi]])
    raw45 = np.array([[3.0, -1.5], [-3.0, -1.4]])
    tool = np.array([1.0, 1.1])
    got = unwrap_path(theta23, raw45, tool)
    # Theta3 starts within half a turn of Theta2 (one turn less); Theta4 is unwrapped across
    # +-pi; Theta5 starts within half a turn of Theta4 (one turn more; of Theta3 it would not).
    want = np.array([
        [0.5, 0.7, 3.0, two_pi - 1.5, 1.0],
        [0.6, 0.9, two_pi - 3.0, two_pi - 1.4, 1.1],
    ])  # fmt: skip
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)


def test_grid_path_angles_by_hand():
    n = 8
    h = 2.0 * math.pi / n
    flat = np.array([0 * n + 0, 7 * n + 1, 1 * n + 1])  # steps (-1, +1), then (+2, 0), wrapped
    got = grid_path_angles(flat, n)
    want = -math.pi + h * np.array([[0, 0], [-1, 1], [1, 1]])
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
