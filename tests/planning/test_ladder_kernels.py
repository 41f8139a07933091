"""The compiled ladder kernels against the array code they replace (kept here as the reference).

The reference functions are the planner's array implementations before the kernels (issue
28), unchanged but for their names; the kernels must give the same values, routes and paths
to the last bit on random grids.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.typing import NDArray

from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.kinematics import wrap_angle, wrap_angle_float32
from pipeweld.planning.ladder import (
    GridEdges,
    LadderPath,
    LadderSettings,
    bottleneck,
    edge_routes,
    grid_edges,
    smoothest_path,
    unwrap_path,
)
from pipeweld.planning.window import Window, refine_path
from tests.planning.small_arm import hand_nodes

Array = NDArray[np.float64]
F32 = NDArray[np.float32]


# --------------------------------------------------------------------- the reference code
def _wrist_steps(
    theta45: tuple[F32, F32], r: int, e: GridEdges, live: NDArray[np.int64]
) -> tuple[F32, F32]:
    """(O, K) wrapped Theta4, Theta5 steps from every predecessor to rung r's ``live`` nodes."""
    t4, t5 = theta45
    gather = e.gather[:, live]
    d4 = wrap_angle_float32(t4[r][live][None] - t4[r - 1][gather])
    d5 = wrap_angle_float32(t5[r][live][None] - t5[r - 1][gather])
    return d4, d5


def _edge_costs(d4: F32, d5: F32, dphi: float, e: GridEdges, s: LadderSettings) -> tuple[F32, F32]:
    """Edge costs and largest joint steps of one rung's edges (overwrites d4, d5)."""
    soft = np.float32(s.soft_step)
    wsoft = np.float32(s.step_weight / dphi**2)
    s4 = d4 - e.step3
    s5 = np.subtract(d5, d4, out=d4)
    s6 = np.subtract(np.float32(dphi), d5, out=d5)
    a4, a5, a6 = np.abs(s4), np.abs(s5), np.abs(s6)

    def over(magnitude: F32) -> F32:
        excess = magnitude - soft
        np.maximum(excess, np.float32(0.0), out=excess)
        return np.multiply(excess, excess, out=excess)

    edge = np.multiply(s4, s4, out=s4)
    edge += e.base_cost
    edge += np.multiply(s5, s5, out=s5)
    edge += np.multiply(s6, s6, out=s6)
    penalty = over(a4)
    penalty += over(a5)
    penalty += over(a6)
    penalty *= wsoft
    edge += penalty
    big = np.maximum(a4, e.base_big, out=a4)
    np.maximum(big, np.maximum(a5, a6, out=a5), out=big)
    return edge, big


def reference_bottleneck(
    cost: F32, gather: NDArray[np.int64], routes: NDArray[np.int16] | None = None
):
    """Least peak cost over the ladder's paths, for one or several cost grids at once.

    Args:
        cost: (..., S, N) node costs, +inf where a node is not allowed.
        gather: (O, N) predecessor index of each node per edge offset.
        routes: (S, O, N) the predecessor index of the edges into each rung, N where the
            edge is not allowed (:func:`edge_routes`); None: every edge of ``gather``.

    Returns:
        The bottleneck value per leading index, and the first rung where all paths died.
    """
    nodes = cost.shape[-1]
    best = np.full(cost.shape[:-2] + (nodes + 1,), np.inf, dtype=cost.dtype)
    best[..., :nodes] = cost[..., 0, :]
    died = -1 if np.isfinite(best).any() else 0
    lead = tuple(range(cost.ndim - 2))
    for r in range(1, cost.shape[-2] if died < 0 else 1):
        # Only the nodes allowed on rung r (for some leading index) can carry a path on.
        live = np.flatnonzero(np.isfinite(cost[..., r, :]).any(axis=lead) if lead else
                              np.isfinite(cost[r]))  # fmt: skip
        edges = (gather if routes is None else routes[r])[:, live]
        cand = best[..., edges]  # (..., O, K)
        best[..., :nodes] = np.inf
        best[..., live] = np.maximum(cand.min(axis=-2), cost[..., r, live])
        if died < 0 and not np.isfinite(best).any():
            died = r
            break  # every path has died: the value is +inf
    return best[..., :nodes].min(axis=-1).astype(float), died


def reference_edge_routes(
    theta45: tuple[F32, F32], e: GridEdges, s: LadderSettings, dphi: float,
    feasible: NDArray[np.bool_],
) -> NDArray[np.int16]:  # fmt: skip
    """(S, O, N) predecessor index of each edge into rung r, N where it is not allowed.

    An edge is not allowed where a joint steps more than ``max_step`` along it, or where
    it ends on a node that is not ``feasible`` (S, N); index N is a sentinel node of cost
    +inf (:func:`bottleneck`). Only the edges into feasible nodes are computed.
    """
    rungs, nodes = theta45[0].shape
    routes = np.full((rungs,) + e.gather.shape, nodes, dtype=np.int16)
    limit = np.float32(s.max_step)
    for r in range(1, rungs):
        live = np.flatnonzero(feasible[r])
        d4, d5 = _wrist_steps(theta45, r, e, live)
        s4 = np.abs(d4 - e.step3)
        s5 = np.abs(d5 - d4)
        s6 = np.abs(np.float32(dphi) - d5)
        ok = (np.maximum(np.maximum(s4, s5), np.maximum(s6, e.base_big))) <= limit
        routes[r][:, live] = np.where(ok, e.gather[:, live], nodes)
    return routes


def reference_smoothest_path(
    allowed: NDArray[np.bool_], penalty: F32, theta45: tuple[F32, F32], e: GridEdges,
    s: LadderSettings, phi: Array,
) -> tuple[NDArray[np.int64], float]:  # fmt: skip
    """The smoothest path through the allowed nodes: flat node index per rung, and its cost.

    Raises:
        InfeasiblePath: when no path through the allowed nodes exists.
    """
    dphi = float(phi[1] - phi[0])
    rungs, nn = allowed.shape
    inf = np.float32(np.inf)
    cost = np.where(allowed[0], penalty[0], inf).astype(np.float32)
    back = np.zeros((rungs, nn), dtype=np.int16)
    for r in range(1, rungs):
        live = np.flatnonzero(allowed[r])
        d4, d5 = _wrist_steps(theta45, r, e, live)
        edge, big = _edge_costs(d4, d5, dphi, e, s)
        cand = cost[e.gather[:, live]]
        cand += edge
        cand = np.where(big <= np.float32(s.max_step), cand, inf)
        arg = np.argmin(cand, axis=0)
        cost = np.full(nn, inf, dtype=np.float32)
        cost[live] = cand[arg, np.arange(live.size)] + penalty[r][live]
        back[r][live] = arg
        if not np.isfinite(cost).any():
            raise InfeasiblePath("ladder search: no continuous path", phi=float(phi[r]))
    flat = np.zeros(rungs, dtype=np.int64)
    flat[-1] = int(np.argmin(cost))
    n = int(round(np.sqrt(nn)))
    for r in range(rungs - 1, 0, -1):
        a, b = e.offsets[back[r, flat[r]]]
        i, j = divmod(int(flat[r]), n)
        flat[r - 1] = ((i - a) % n) * n + (j - b) % n
    return flat, float(cost[flat[-1]])



def _steps(win: Window, r: int, dphi: float) -> tuple[Array, ...]:
    """Joint steps 2..6 of every edge (from, to) into rung r, each (K, K) [rad]."""
    k = win.theta2.shape[1]
    th4 = win.nodes.theta4.reshape(-1, k)
    th5 = win.nodes.theta5.reshape(-1, k)
    d2 = win.theta2[r][None, :] - win.theta2[r - 1][:, None]
    d3 = win.theta3[r][None, :] - win.theta3[r - 1][:, None]
    d4 = wrap_angle(th4[r][None, :] - th4[r - 1][:, None])
    d5 = wrap_angle(th5[r][None, :] - th5[r - 1][:, None])
    return d2, d3 - d2, d4 - d3, d5 - d4, dphi - d5


def _edge_ok(steps: tuple[Array, ...], s: LadderSettings) -> NDArray[np.bool_]:
    reach = (s.reach + 0.5) * 2.0 * np.pi / s.grid_count
    big = np.maximum.reduce([np.abs(x) for x in steps])
    d3 = steps[0] + steps[1]
    return (big <= s.max_step) & (np.abs(steps[0]) <= reach) & (np.abs(d3) <= reach)


def _reference_capped(
    win: Window, phi: Array, levels: tuple[Array, ...], allowed: NDArray[np.bool_],
    valid: NDArray[np.bool_], slack: float,
) -> NDArray[np.bool_]:  # fmt: skip
    """The window's nodes within each level's bottleneck cap, level by level."""
    rungs = allowed.shape[0]
    for cost in levels:
        best = np.where(allowed[0], cost[0], np.inf)
        for r in range(1, rungs):
            best = np.maximum(np.where(valid[r], best[:, None], np.inf).min(axis=0), cost[r])
            best = np.where(allowed[r], best, np.inf)
        peak = float(best.min())
        if not np.isfinite(peak):
            raise InfeasiblePath("fine ladder search: no feasible path", phi=float(phi[-1]))
        allowed = allowed & (cost <= peak * (1.0 + slack) + 1e-12)
    return allowed


def reference_refine_path(
    win: Window, phi: Array, levels: tuple[Array, ...], weighted: Array, penalty: Array,
    allowed: NDArray[np.bool_], s: LadderSettings, slack: float, tool_angle: Array,
) -> LadderPath:  # fmt: skip
    """Bottleneck of each objective level in the window, then the smoothest path within.

    Args:
        win: the window's nodes.
        phi: (S,) rung angles [rad].
        levels: the objective's node costs in priority order, each (S, K) [N m].
        weighted: (S, K) weighted peak effort of the nodes [N m].
        penalty: (S, K) node penalties of the smoothness pass.
        allowed: (S, K) nodes that meet every constraint and the winding.
        s: the coarse search's settings.
        slack: relative slack of each cap over its bottleneck value.
        tool_angle: (S,) Theta6 [rad].

    Raises:
        InfeasiblePath: when the window holds no path (not when the coarse path is valid).
    """
    rungs, k = allowed.shape
    dphi = float(phi[1] - phi[0])
    valid = np.zeros((rungs, k, k), dtype=bool)
    for r in range(1, rungs):
        valid[r] = _edge_ok(_steps(win, r, dphi), s)
    keep = _reference_capped(win, phi, levels, allowed, valid, slack)
    total = np.where(keep[0], penalty[0], np.inf)
    back = np.zeros((rungs, k), dtype=np.int64)
    wsoft = s.step_weight / dphi**2
    for r in range(1, rungs):
        steps = _steps(win, r, dphi)
        edge = sum(x * x + wsoft * np.maximum(np.abs(x) - s.soft_step, 0.0) ** 2 for x in steps)
        cand = np.where(valid[r], total[:, None] + edge, np.inf)
        back[r] = np.argmin(cand, axis=0)
        total = np.where(keep[r], cand[back[r], np.arange(k)] + penalty[r], np.inf)
    if not np.isfinite(total).any():
        raise InfeasiblePath("fine ladder search: no smooth path", phi=float(phi[-1]))
    idx = np.zeros(rungs, dtype=np.int64)
    idx[-1] = int(np.argmin(total))
    for r in range(rungs - 1, 0, -1):
        idx[r - 1] = back[r, idx[r]]
    rows = np.arange(rungs)
    th4 = win.nodes.theta4.reshape(rungs, k)[rows, idx]
    th5 = win.nodes.theta5.reshape(rungs, k)[rows, idx]
    theta23 = np.column_stack([win.theta2[rows, idx], win.theta3[rows, idx]])
    angles = unwrap_path(theta23, np.column_stack([th4, th5]), tool_angle)
    return LadderPath(
        phi=phi,
        index=idx[:, None],
        link_angles=angles,
        cost=weighted[rows, idx],
        peaks=tuple(float(c[rows, idx].max()) for c in levels),
        total=float(total[idx[-1]]),
    )


# --------------------------------------------------------------------------------- tests
N, RUNGS, DPHI = 12, 7, 2.0 * 2.0 * math.pi / 12
SETTINGS = LadderSettings(grid_count=N, reach=2, max_step=1.6, soft_step=0.9, step_weight=10.0)


def _grid(seed: int):
    """Random wrist angles drifting along the rungs, costs with infeasible nodes."""
    rng = np.random.default_rng(seed)
    drift = DPHI * np.arange(RUNGS)[:, None]
    t4 = (drift + rng.uniform(-1.0, 1.0, (RUNGS, N * N))).astype(np.float32)
    t5 = (2.0 * drift + rng.uniform(-1.0, 1.0, (RUNGS, N * N))).astype(np.float32)
    feasible = rng.uniform(size=(RUNGS, N * N)) < 0.7
    cost = np.where(feasible, rng.uniform(1.0, 10.0, feasible.shape), np.inf).astype(np.float32)
    return (t4, t5), feasible, cost


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_routes_bottleneck_and_smoothest_path_equal_the_array_code(seed):
    theta45, feasible, cost = _grid(seed)
    e = grid_edges(N, SETTINGS.reach, SETTINGS, DPHI)
    routes = edge_routes(theta45, e, SETTINGS, DPHI, feasible)
    expect = reference_edge_routes(theta45, e, SETTINGS, DPHI, feasible)
    np.testing.assert_array_equal(routes, expect)
    assert (routes < N * N).any() and (routes == N * N).any()  # some edges kept, some not
    for table in (routes, None):
        got = bottleneck(cost, e.gather, table)
        value, died = reference_bottleneck(cost, e.gather, table)
        assert float(got.value) == float(value) and got.died_at == died
    # Several cost grids at once (a leading axis), float64 as float32.
    stack = np.stack([cost, cost[::-1], np.full_like(cost, np.inf)])
    got = bottleneck(stack, e.gather, routes)
    value, died = reference_bottleneck(stack, e.gather, routes)
    np.testing.assert_array_equal(got.value, value)
    assert got.died_at == died
    got64 = bottleneck(cost.astype(float), e.gather, routes)
    expect64 = reference_bottleneck(cost.astype(float), e.gather, routes)[0]
    assert float(got64.value) == float(expect64)
    penalty = np.random.default_rng(seed).uniform(0.0, 0.3, cost.shape).astype(np.float32)
    phi = DPHI * np.arange(RUNGS)
    flat, total = smoothest_path(feasible, penalty, theta45, e, SETTINGS, phi)
    flat_ref, total_ref = reference_smoothest_path(feasible, penalty, theta45, e, SETTINGS, phi)
    np.testing.assert_array_equal(flat, flat_ref)
    assert total == total_ref


def test_a_dead_rung_is_reported_the_same():
    theta45, feasible, cost = _grid(4)
    feasible[3] = False
    e = grid_edges(N, SETTINGS.reach, SETTINGS, DPHI)
    cost = np.where(feasible, cost, np.float32(np.inf))
    assert bottleneck(cost, e.gather).died_at == reference_bottleneck(cost, e.gather)[1] == 3
    phi = DPHI * np.arange(RUNGS)
    penalty = np.zeros(cost.shape, dtype=np.float32)
    with pytest.raises(InfeasiblePath) as got:
        smoothest_path(feasible, penalty, theta45, e, SETTINGS, phi)
    with pytest.raises(InfeasiblePath) as expect:
        reference_smoothest_path(feasible, penalty, theta45, e, SETTINGS, phi)
    assert got.value.phi == expect.value.phi == phi[3]


@pytest.mark.parametrize("seed", [5, 6])
def test_the_window_search_equals_the_array_code(seed):
    rng = np.random.default_rng(seed)
    rungs, half = 6, 2
    k = (2 * half + 1) ** 2
    drift = 0.3 * np.arange(rungs)[:, None]
    win = Window(
        theta2=drift + rng.uniform(-0.3, 0.3, (rungs, k)),
        theta3=-drift + rng.uniform(-0.3, 0.3, (rungs, k)),
        nodes=hand_nodes(rng, rungs, 2 * half + 1, infeasible=0.0),
    )
    costs = tuple(rng.uniform(1.0, 10.0, (rungs, k)) for _ in range(2))
    weighted = rng.uniform(1.0, 10.0, (rungs, k))
    penalty = rng.uniform(0.0, 0.5, (rungs, k))
    allowed = rng.uniform(size=(rungs, k)) < 0.85
    phi = 1.0 + 0.3 * np.arange(rungs)
    s = LadderSettings(grid_count=24, reach=2, max_step=2.4, soft_step=0.5, step_weight=0.02)
    got = refine_path(win, phi, costs, weighted, penalty, allowed, s, 0.05, phi + math.pi)
    expect = reference_refine_path(win, phi, costs, weighted, penalty, allowed, s, 0.05,
                                   phi + math.pi)  # fmt: skip
    np.testing.assert_array_equal(got.index, expect.index)
    np.testing.assert_array_equal(got.link_angles, expect.link_angles)
    assert got.peaks == expect.peaks and got.total == expect.total


def test_the_kernels_float32_wrap_is_wrap_angle_float32():
    """The rounding by 1.5 * 2^23 is rint's, ties to even (half turns included)."""
    from pipeweld.planning.ladder_kernels import _wrap32

    rng = np.random.default_rng(9)
    angles = rng.uniform(-60.0, 60.0, 4000).astype(np.float32)
    half = (np.arange(-9, 10) + 0.5).astype(np.float32) / np.float32(0.5 / np.pi)
    big = np.array([3e7, -5e8, 2.0**22 * 2.0 * np.pi], dtype=np.float32)  # the rint branch
    angles = np.concatenate([angles, half, np.nextafter(half, np.float32(0.0)), big])
    got = np.array([_wrap32(a) for a in angles], dtype=np.float32)
    np.testing.assert_array_equal(got, wrap_angle_float32(angles))


def test_importing_the_planner_loads_no_numba():
    """The kernels load numba when the search first runs, not at import (start-up time)."""
    import subprocess
    import sys

    code = "import sys, pipeweld.planning.planner; print('numba' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
