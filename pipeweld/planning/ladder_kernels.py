"""Compiled (numba) inner loops of the ladder search: the same arithmetic as the array code.

:mod:`pipeweld.planning.ladder` states the passes as whole-rung array operations (a
gather of every node's predecessors, a min or argmin over the edge offsets); these
kernels run the same recurrences node by node, with the same operations in the same
order and the same float32 roundings, so that they give the same values and the same
paths to the last bit (``tests/planning/test_ladder_kernels.py`` holds them to the array
versions, kept there as the reference):

* :func:`bottleneck_values`: ``B_r(v) = max(c_r(v), min_{u -> v} B_{r-1}(u))``, a node of
  cost +inf carrying no path, the sentinel predecessor N of cost +inf;
* :func:`route_table`: an edge into a feasible node is kept where no joint steps more than
  the limit (the float32 wrap of :func:`pipeweld.geometry.kinematics.wrap_angle_float32`);
* :func:`smoothest_rungs`: the least sum of edge and node costs, the first least offset
  on ties (``numpy.argmin``);
* :func:`window_edges`, :func:`window_peak`, :func:`window_smoothest`: the same passes in
  the window of :mod:`pipeweld.planning.window`, every node pair of consecutive rungs an
  edge candidate (float64, the wrap of :func:`pipeweld.geometry.kinematics.wrap_angle`).

The kernels are compiled on first use and cached on disk (``cache=True``), as
:mod:`pipeweld.simulation.chain_kernels`; importing this module compiles nothing.
"""

from __future__ import annotations

import math

import numba
import numpy as np

_TWO_PI = np.float32(2.0 * np.pi)
_INV_TWO_PI = np.float32(0.5 / np.pi)
#: 1.5 * 2^23: adding and subtracting it rounds a float32 of magnitude below 2^22 to the
#: nearest integer, ties to even, as ``rint`` does (float32 has 23 fraction bits).
_ROUNDER = np.float32(1.5 * 2.0**23)
_ROUNDS = np.float32(2.0**22)


@numba.njit(cache=True)
def _wrap32(angle):
    """:func:`pipeweld.geometry.kinematics.wrap_angle_float32` of one float32 angle."""
    turns = np.float32(angle * _INV_TWO_PI)
    if abs(turns) < _ROUNDS:  # always on the ladder: the two roundings are rint's
        turns = np.float32(np.float32(turns + _ROUNDER) - _ROUNDER)
    else:
        turns = np.float32(np.rint(turns))
    return np.float32(angle - np.float32(_TWO_PI * turns))


@numba.njit(cache=True)
def bottleneck_values(cost, routes):
    """Least peak cost per leading index, and the rung where every path died (-1: none).

    Args:
        cost: (L, S, N) node costs (float32 or float64), +inf where a node is not allowed.
        routes: (S, O, N) predecessor index of each edge into rung r, N for no edge
            (any integer type, any strides: a broadcast gather serves every rung).
    """
    lead, rungs, nodes = cost.shape
    offsets = routes.shape[1]
    inf = np.inf
    best = np.full((lead, nodes + 1), inf, dtype=cost.dtype)
    new = np.full((lead, nodes + 1), inf, dtype=cost.dtype)
    alive = False
    for a in range(lead):
        for v in range(nodes):
            best[a, v] = cost[a, 0, v]
            if best[a, v] < inf:
                alive = True
    died = -1 if alive else 0
    if died < 0:
        for r in range(1, rungs):
            alive = False
            for a in range(lead):
                for v in range(nodes):
                    c = cost[a, r, v]
                    if not c < inf:
                        new[a, v] = inf
                        continue
                    least = inf
                    for o in range(offsets):
                        b = best[a, routes[r, o, v]]
                        if b < least:
                            least = b
                    new[a, v] = c if c > least else least
                    if new[a, v] < inf:
                        alive = True
            best, new = new, best
            if not alive:
                died = r
                break
    values = np.empty(lead)
    for a in range(lead):
        least = inf
        for v in range(nodes):
            if best[a, v] < least:
                least = best[a, v]
        values[a] = least
    return values, died


@numba.njit(cache=True)
def route_table(t4, t5, gather, step3, base_big, dphi, limit, feasible):
    """(S, O, N) int16 predecessor of each allowed edge into rung r, N where not allowed.

    Args:
        t4: (S, N) float32 raw Theta4 of the nodes [rad].
        t5: (S, N) float32 raw Theta5 of the nodes [rad].
        gather: (O, N) predecessor of each node per edge offset.
        step3: (O,) float32 Theta3 step of each offset [rad].
        base_big: (O,) float32 larger |step| of joints 2 and 3 of each offset [rad].
        dphi: float32 rung spacing [rad].
        limit: float32 largest joint step [rad].
        feasible: (S, N) the nodes an edge may end on.
    """
    rungs, nodes = t4.shape
    offsets = gather.shape[0]
    routes = np.full((rungs, offsets, nodes), nodes, dtype=np.int16)
    for r in range(1, rungs):
        for v in range(nodes):
            if not feasible[r, v]:
                continue
            h4, h5 = t4[r, v], t5[r, v]
            for o in range(offsets):
                u = gather[o, v]
                d4 = _wrap32(np.float32(h4 - t4[r - 1, u]))
                d5 = _wrap32(np.float32(h5 - t5[r - 1, u]))
                s4 = abs(np.float32(d4 - step3[o]))
                s5 = abs(np.float32(d5 - d4))
                s6 = abs(np.float32(dphi - d5))
                big = max(max(s4, s5), max(s6, base_big[o]))
                if big <= limit:
                    routes[r, o, v] = u
    return routes


@numba.njit(cache=True)
def _over(magnitude, soft):
    excess = np.float32(magnitude - soft)
    if excess < np.float32(0.0):
        excess = np.float32(0.0)
    return np.float32(excess * excess)


@numba.njit(cache=True)
def smoothest_rungs(allowed, penalty, t4, t5, gather, step3, base_cost, base_big, dphi, soft,
                    wsoft, max_step):  # fmt: skip
    """The smoothest path's recurrence: the last rung's costs, the back pointers, the dead rung.

    Args:
        allowed: (S, N) the nodes a path may use.
        penalty: (S, N) float32 node penalties.
        t4: (S, N) float32 raw Theta4 [rad].
        t5: (S, N) float32 raw Theta5 [rad].
        gather: (O, N) predecessor of each node per edge offset.
        step3: (O,) float32 Theta3 step of each offset [rad].
        base_cost: (O,) float32 squared steps of joints 2 and 3 and their soft penalty.
        base_big: (O,) float32 larger |step| of joints 2 and 3 [rad].
        dphi: float32 rung spacing [rad].
        soft: float32 step above which the soft penalty acts [rad].
        wsoft: float32 weight of the soft penalty [1/rad^2].
        max_step: float32 largest joint step [rad].

    Returns:
        (N,) float32 costs on the last rung reached, (S, N) int16 offsets of the best
        predecessor, and the rung where no node had a finite cost (-1: none).
    """
    rungs, nodes = allowed.shape
    offsets = gather.shape[0]
    inf = np.float32(np.inf)
    cost = np.empty(nodes, dtype=np.float32)
    for v in range(nodes):
        cost[v] = penalty[0, v] if allowed[0, v] else inf
    new = np.empty(nodes, dtype=np.float32)
    back = np.zeros((rungs, nodes), dtype=np.int16)
    for r in range(1, rungs):
        alive = False
        for v in range(nodes):
            new[v] = inf
            if not allowed[r, v]:
                continue
            least = inf
            arg = 0
            first = True
            h4, h5 = t4[r, v], t5[r, v]
            for o in range(offsets):
                u = gather[o, v]
                if not cost[u] < inf:
                    continue  # the candidate is +inf whatever the edge costs: arg stays first
                d4 = _wrap32(np.float32(h4 - t4[r - 1, u]))
                d5 = _wrap32(np.float32(h5 - t5[r - 1, u]))
                s4 = np.float32(d4 - step3[o])
                s5 = np.float32(d5 - d4)
                s6 = np.float32(dphi - d5)
                a4, a5, a6 = abs(s4), abs(s5), abs(s6)
                edge = np.float32(s4 * s4)
                edge = np.float32(edge + base_cost[o])
                edge = np.float32(edge + np.float32(s5 * s5))
                edge = np.float32(edge + np.float32(s6 * s6))
                pen = _over(a4, soft)
                pen = np.float32(pen + _over(a5, soft))
                pen = np.float32(pen + _over(a6, soft))
                pen = np.float32(pen * wsoft)
                edge = np.float32(edge + pen)
                big = max(max(a4, base_big[o]), max(a5, a6))
                cand = np.float32(cost[u] + edge) if big <= max_step else inf
                if first or cand < least:
                    least, arg, first = cand, o, False
            back[r, v] = arg
            new[v] = np.float32(least + penalty[r, v])
            if new[v] < inf:
                alive = True
        cost, new = new, cost
        if not alive:
            return cost, back, r
    return cost, back, -1


@numba.njit(cache=True)
def _wrap64(angle):
    """:func:`pipeweld.geometry.kinematics.wrap_angle` of one angle."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


@numba.njit(cache=True)
def _step_cost(x, soft, wsoft):
    """A joint step's smoothness cost: its square plus the soft penalty of its excess."""
    excess = max(abs(x) - soft, 0.0)
    return x * x + wsoft * (excess * excess)


@numba.njit(cache=True)
def window_edges(th2, th3, th4, th5, dphi, max_step, reach, soft, wsoft):
    """The window's allowed edges (from, to) into each rung, and their smoothness costs.

    An edge is allowed where no joint steps more than ``max_step`` and links 2 and 3 no
    more than ``reach`` [rad]; its cost is the sum over joints 2..6 of the step's square
    and ``wsoft`` times the square of its excess over ``soft``.

    Args:
        th2: (S, K) Theta2 of the window's nodes [rad].
        th3: (S, K) Theta3 [rad].
        th4: (S, K) raw Theta4 [rad].
        th5: (S, K) raw Theta5 [rad].
        dphi: rung spacing [rad].
        max_step: largest joint step [rad].
        reach: largest step of Theta2 and Theta3 [rad].
        soft: step above which the soft penalty acts [rad].
        wsoft: weight of the soft penalty [1/rad^2].

    Returns:
        (S, K, K) allowed edges and (S, K, K) their costs (rung 0: none).
    """
    rungs, k = th2.shape
    valid = np.zeros((rungs, k, k), dtype=np.bool_)
    cost = np.zeros((rungs, k, k))
    for r in range(1, rungs):
        for i in range(k):
            for j in range(k):
                d2 = th2[r, j] - th2[r - 1, i]
                d3 = th3[r, j] - th3[r - 1, i]
                d4 = _wrap64(th4[r, j] - th4[r - 1, i])
                d5 = _wrap64(th5[r, j] - th5[r - 1, i])
                s3, s4, s5, s6 = d3 - d2, d4 - d3, d5 - d4, dphi - d5
                big = max(max(max(max(abs(d2), abs(s3)), abs(s4)), abs(s5)), abs(s6))
                valid[r, i, j] = (
                    big <= max_step and abs(d2) <= reach and abs(d2 + s3) <= reach
                )
                edge = 0.0 + _step_cost(d2, soft, wsoft)
                edge = edge + _step_cost(s3, soft, wsoft)
                edge = edge + _step_cost(s4, soft, wsoft)
                edge = edge + _step_cost(s5, soft, wsoft)
                cost[r, i, j] = edge + _step_cost(s6, soft, wsoft)
    return valid, cost


@numba.njit(cache=True)
def window_peak(cost, allowed, valid):
    """The bottleneck value of ``cost`` (S, K) over the window's allowed nodes and edges."""
    rungs, k = cost.shape
    best = np.empty(k)
    new = np.empty(k)
    for j in range(k):
        best[j] = cost[0, j] if allowed[0, j] else np.inf
    for r in range(1, rungs):
        for j in range(k):
            least = np.inf
            for i in range(k):
                if valid[r, i, j] and best[i] < least:
                    least = best[i]
            new[j] = max(least, cost[r, j]) if allowed[r, j] else np.inf
        best, new = new, best
    return best.min()


@numba.njit(cache=True)
def window_smoothest(edge, valid, keep, penalty):
    """The window's smoothest path: the last rung's totals and the (S, K) back pointers.

    Args:
        edge: (S, K, K) edge costs (:func:`window_edges`).
        valid: (S, K, K) allowed edges.
        keep: (S, K) the nodes within every cap.
        penalty: (S, K) node penalties.
    """
    rungs, k = keep.shape
    total = np.empty(k)
    new = np.empty(k)
    for j in range(k):
        total[j] = penalty[0, j] if keep[0, j] else np.inf
    back = np.zeros((rungs, k), dtype=np.int64)
    for r in range(1, rungs):
        for j in range(k):
            least = np.inf
            arg = 0
            first = True
            for i in range(k):
                cand = total[i] + edge[r, i, j] if valid[r, i, j] else np.inf
                if first or cand < least:
                    least, arg, first = cand, i, False
            back[r, j] = arg
            new[j] = least + penalty[r, j] if keep[r, j] else np.inf
        total, new = new, total
    return total, back
