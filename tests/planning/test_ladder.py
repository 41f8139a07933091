"""The ladder's dynamic programmes against brute force on small random grids."""

import itertools

import numpy as np

from pipeweld.planning.ladder import LadderSettings, bottleneck, box_bottleneck, grid_edges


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
