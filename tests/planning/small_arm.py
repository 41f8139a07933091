"""A small arm for the planning tests, and brute-force references to check the planner against.

The small arm is the paper's robot on a coarse grid (:data:`COARSE_STEP`: 13 rungs of 24 x 24
nodes, about 20 ms a ladder). The references recompute what the planner's searches compute,
independently of their code: joint steps in float64 from the node angles, predecessors by
rolling the grid (not by the search's gather tables), and, on tiny ladders, every node
sequence enumerated.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.planning.nodes import Nodes
from pipeweld.planning.requirements.requirement_set import NODE_CONSTRAINTS

Array = NDArray[np.float64]

#: Grid step of the small arm's search [rad] (the paper's is 4 deg).
COARSE_STEP = math.radians(15.0)


def coarse_cfg(cfg: Config, **changes: object) -> Config:
    """``cfg`` with the coarse grid step and ``changes`` (dotted keys)."""
    return cfg.replace(**{"planner.grid_step": COARSE_STEP, **changes})


def wrap(angle: Array) -> Array:
    """Angles wrapped to [-pi, pi) [rad] (an independent copy of the planner's wrap)."""
    return np.mod(np.asarray(angle, dtype=float) + math.pi, 2.0 * math.pi) - math.pi


def joint_steps(d2: Array, d3: Array, d4: Array, d5: Array, dphi: float) -> Array:
    """(5, ...) steps of joints 2..6 from steps of the absolute angles Theta2..Theta5 [rad].

    Joint k+1 is Theta(k+1) - Theta(k); Theta6 steps by the seam step ``dphi``.
    """
    d2, d3, d4, d5 = np.broadcast_arrays(d2, d3, d4, d5)
    return np.stack([d2, d3 - d2, d4 - d3, d5 - d4, dphi - d5])


def offsets(reach: int) -> list[tuple[int, int]]:
    """Grid steps (a, b) of Theta2, Theta3 within ``reach``."""
    return list(itertools.product(range(-reach, reach + 1), repeat=2))


def rolled_steps(theta4: Array, theta5: Array, r: int, reach: int, dphi: float) -> Array:
    """(O, 5, n, n) joint steps of the edge into each node of rung r, one per offset.

    Args:
        theta4: (S, n, n) raw Theta4 of the nodes [rad].
        theta5: (S, n, n) raw Theta5 [rad].
        r: the rung (>= 1).
        reach: the largest grid step of Theta2, Theta3.
        dphi: the seam step between rungs [rad].

    The predecessor of node (i, j) along offset (a, b) is node (i - a, j - b) of rung r - 1
    (periodic), found by rolling the previous rung's grid by (a, b).
    """
    n = theta4.shape[-1]
    h = 2.0 * math.pi / n
    out = []
    for a, b in offsets(reach):
        prev4 = np.roll(theta4[r - 1].astype(float), (a, b), axis=(0, 1))
        prev5 = np.roll(theta5[r - 1].astype(float), (a, b), axis=(0, 1))
        d4 = wrap(theta4[r].astype(float) - prev4)
        d5 = wrap(theta5[r].astype(float) - prev5)
        out.append(joint_steps(np.full((n, n), a * h), np.full((n, n), b * h), d4, d5, dphi))
    return np.array(out)


def reference_minimax(node_cost: Array, edge_cost: list[Array], reach: int) -> tuple[float, int]:
    """Least, over the grid paths, of the largest node or edge cost on the path.

    Args:
        node_cost: (S, n, n) node costs, +inf where a node is not allowed.
        edge_cost: per rung r >= 1 (index r - 1), (O, n, n) the cost of the edge from the
            predecessor along each offset of :func:`offsets` into each node (+inf: no edge).
        reach: the offsets' reach.

    Returns:
        The value (+inf when no path exists) and the first rung where every path has died
        (-1 when a path exists).
    """
    best = node_cost[0].astype(float)
    if not np.isfinite(best).any():
        return math.inf, 0
    for r in range(1, node_cost.shape[0]):
        cand = np.full(best.shape, np.inf)
        for o, (a, b) in enumerate(offsets(reach)):
            via = np.maximum(np.roll(best, (a, b), axis=(0, 1)), edge_cost[r - 1][o])
            cand = np.minimum(cand, via)
        best = np.maximum(cand, node_cost[r])
        if not np.isfinite(best).any():
            return math.inf, r
    return float(best.min()), -1


def rate_edges(
    theta4: Array, theta5: Array, reach: int, dphi: float, max_step: float
) -> list[Array]:
    """Edge costs for :func:`reference_minimax`: 0 where every joint step <= max_step, else inf."""
    return [
        np.where(np.abs(rolled_steps(theta4, theta5, r, reach, dphi)).max(axis=1) <= max_step,
                 0.0, np.inf)
        for r in range(1, theta4.shape[0])
    ]  # fmt: skip


def largest_step_edges(theta4: Array, theta5: Array, reach: int, dphi: float) -> list[Array]:
    """Edge costs for :func:`reference_minimax`: the largest |joint step| of each edge [rad]."""
    return [
        np.abs(rolled_steps(theta4, theta5, r, reach, dphi)).max(axis=1)
        for r in range(1, theta4.shape[0])
    ]


def allowed_without(nodes: Nodes, winding: int, skip: str | None = None) -> NDArray[np.bool_]:
    """(S, n, n) nodes of winding ``winding`` that pass every constraint but ``skip``."""
    ok = nodes.winding == winding
    for name in NODE_CONSTRAINTS:
        if name != skip:
            ok = ok & nodes.passes[name]
    return ok


def enumerate_grid_paths(n: int, rungs: int, reach: int) -> tuple[NDArray[np.int64], Array]:
    """Every path of a periodic n x n grid: (P, S) flat node indices, (P, S-1, 2) grid steps.

    Paths step by at most ``reach`` grid steps per rung (2 reach + 1 < n: no edge twice).
    """
    steps = np.array(offsets(reach))
    flat = np.arange(n * n)[:, None]
    moves = np.zeros((n * n, 0, 2), dtype=np.int64)
    for _ in range(rungs - 1):
        i, j = np.divmod(flat[:, -1], n)
        nxt = ((i[:, None] + steps[None, :, 0]) % n) * n + (j[:, None] + steps[None, :, 1]) % n
        flat = np.concatenate([np.repeat(flat, len(steps), axis=0), nxt.reshape(-1, 1)], axis=1)
        moves = np.concatenate(
            [np.repeat(moves, len(steps), axis=0), np.tile(steps, (len(moves), 1))[:, None]], axis=1
        )
    return flat, moves


def hand_nodes(rng: np.random.Generator, rungs: int, n: int, infeasible: float) -> Nodes:
    """Random nodes (S, n, n): wrist angles, winding 0 or 1, a fraction failing a constraint."""
    shape = (rungs, n, n)
    fail = rng.uniform(size=shape) < infeasible
    which = rng.integers(0, len(NODE_CONSTRAINTS), size=shape)
    passes = {c: ~(fail & (which == i)) for i, c in enumerate(NODE_CONSTRAINTS)}
    return Nodes(
        theta4=rng.uniform(-math.pi, math.pi, shape),
        theta5=rng.uniform(-math.pi, math.pi, shape),
        passes=passes,
        winding=rng.integers(0, 2, size=shape).astype(np.int8),
        efforts=rng.uniform(-50.0, 50.0, (5,) + shape).astype(np.float32),
        clearance=rng.uniform(0.0, 1.0, shape),
        elbow_sine=rng.uniform(-1.0, 1.0, shape),
    )


def link_chain(joint2: Array, lengths: tuple[float, ...], link_angles: Array) -> Array:
    """(S, 2) the end of links 2..6 at absolute angles (S, 5) [rad], from joint 2 [m]."""
    ends = np.asarray(joint2, dtype=float) + np.zeros((link_angles.shape[0], 2))
    for k, length in enumerate(lengths):
        ends = ends + length * np.column_stack([np.cos(link_angles[:, k]),
                                                np.sin(link_angles[:, k])])  # fmt: skip
    return ends
