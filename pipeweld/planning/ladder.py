"""Ladder-graph dynamic programming over the free link angles (Theta2, Theta3).

As in ROS-Industrial Descartes, each rung is a seam angle ``phi_s`` and its
nodes are the points of a periodic grid of the absolute angles of links 2 and 3
(:mod:`pipeweld.planning.nodes`). A node is allowed when it meets every
constraint and has the path's winding number k; that rule stops links from
jumping through the pipe between rungs. Edges join a node to the (2m+1)^2 nodes
within m grid steps on the next rung, if no joint steps more than ``max_step``.

Two passes, the second restricted by the first:

1. **Bottleneck** (minimax): the least, over all paths, of the largest node cost on
   the path: ``B_r(v) = max(c_r(v), min_{u -> v} B_{r-1}(u))``. With the weighted
   joint efforts as node costs this is the least peak effort any path on the grid
   can have (:func:`bottleneck`).
2. **Smoothest path under the cap**: the least sum of squared joint steps (plus a
   soft rate penalty and the node penalty) over the nodes whose cost is within
   the cap (the bottleneck value, with a little slack): :func:`smoothest_path`.

The search is vectorised: one gather of the cost grid per rung, no loop over nodes.
:func:`refine_ladder` repeats both passes on a finer grid within a window about a path.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.kinematics import wrap_angle

Array = NDArray[np.float64]
F32 = NDArray[np.float32]


@dataclass(frozen=True)
class LadderSettings:
    """Settings of one ladder search.

    Attributes:
        grid_count: grid points per free angle over 2 pi.
        reach: m, the largest grid step of Theta2 or Theta3 between rungs.
        max_step: largest joint step between rungs [rad].
        soft_step: joint step between rungs above which a quadratic penalty acts [rad].
        step_weight: weight of that penalty per squared excess joint rate (excess step / rung
            spacing, [rad/rad]).
    """

    grid_count: int
    reach: int
    max_step: float
    soft_step: float
    step_weight: float


@dataclass(frozen=True)
class LadderPath:
    """A path through the ladder.

    Attributes:
        phi: (S,) rung seam angles [rad].
        index: (S, 2) grid indices (or window indices, (S, 1)) of the path's nodes.
        link_angles: (S, 5) unwrapped Theta2..Theta6 [rad] along the path.
        cost: (S,) weighted peak effort of the path's nodes [N m].
        peaks: the largest cost of each objective level on the path [N m].
        total: the path's smoothness cost.
    """

    phi: Array
    index: NDArray[np.int64]
    link_angles: Array
    cost: Array
    peaks: tuple[float, ...]
    total: float


@dataclass(frozen=True)
class GridEdges:
    """The edge offsets of a periodic n x n grid with reach m.

    Attributes:
        offsets: (O, 2) grid steps (a, b) of Theta2, Theta3.
        gather: (O, n*n) flat index of each node's predecessor for each offset.
        base_cost: (O, 1) squared steps of joints 2 and 3 plus their soft penalty.
        base_big: (O, 1) larger |step| of joints 2 and 3 [rad].
        step3: (O, 1) Theta3 step [rad], float32.
    """

    offsets: NDArray[np.int64]
    gather: NDArray[np.int64]
    base_cost: F32
    base_big: F32
    step3: F32


def grid_edges(n: int, m: int, s: LadderSettings, dphi: float) -> GridEdges:
    """Edges of the periodic grid: each node's predecessors within m steps."""
    h = 2.0 * np.pi / n
    off = np.array([(a, b) for a in range(-m, m + 1) for b in range(-m, m + 1)])
    ii, jj = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    gather = ((ii[None] - off[:, 0, None, None]) % n) * n + (jj[None] - off[:, 1, None, None]) % n
    d2 = (off[:, 0] * h)[:, None].astype(np.float32)
    d3 = (off[:, 1] * h)[:, None].astype(np.float32)
    soft = np.float32(s.soft_step)
    wsoft = np.float32(s.step_weight / dphi**2)

    def over(step: F32) -> F32:
        return np.maximum(np.abs(step) - soft, np.float32(0.0)) ** 2

    base_cost = d2**2 + (d3 - d2) ** 2 + wsoft * (over(d2) + over(d3 - d2))
    base_big = np.maximum(np.abs(d2), np.abs(d3 - d2))
    return GridEdges(off, gather.reshape(len(off), n * n), base_cost, base_big, d3)


@dataclass(frozen=True)
class Bottleneck:
    """Result of a bottleneck (minimax) pass.

    Attributes:
        value: (...) least achievable peak node cost (+inf when no path exists).
        died_at: rung index where every path died, or -1.
    """

    value: Array
    died_at: int


def bottleneck(
    cost: F32, gather: NDArray[np.int64], routes: NDArray[np.int16] | None = None
) -> Bottleneck:
    """Least peak cost over the ladder's paths, for one or several cost grids at once.

    Args:
        cost: (..., S, N) node costs, +inf where a node is not allowed.
        gather: (O, N) predecessor index of each node per edge offset.
        routes: (S, O, N) the predecessor index of the edges into each rung, N where the
            edge is not allowed (:func:`edge_routes`); None: every edge of ``gather``.

    Returns:
        The bottleneck value per leading index, and the first rung where all paths died.
    """
    # Here, not at the top: numba 0.3-0.5 s more on `pipeweld --help`.
    from pipeweld.planning.ladder_kernels import bottleneck_values

    rungs, nodes = cost.shape[-2:]
    flat = np.ascontiguousarray(cost).reshape((-1, rungs, nodes))
    table = np.broadcast_to(gather, (rungs,) + gather.shape) if routes is None else routes
    values, died = bottleneck_values(flat, table)
    return Bottleneck(value=values.reshape(cost.shape[:-2]), died_at=int(died))


def box_bottleneck(cost: F32, reach: int) -> Bottleneck:
    """:func:`bottleneck` when every edge within ``reach`` grid steps is allowed.

    The predecessors of a node are then a (2m+1)^2 box of the periodic grid, so the least
    cost over them is a separable minimum filter (``scipy.ndimage.minimum_filter``, mode
    ``wrap``): the same values as :func:`bottleneck` with :func:`grid_edges`' gather, at a
    fraction of the work.

    Args:
        cost: (..., S, n, n) node costs, +inf where a node is not allowed.
        reach: m.
    """
    # Here, not at the top: scipy 0.1-0.5 s more on `pipeweld --help`.
    from scipy.ndimage import minimum_filter

    size = (1,) * (cost.ndim - 3) + (2 * reach + 1, 2 * reach + 1)
    best = cost[..., 0, :, :].copy()
    died = -1 if np.isfinite(best).any() else 0
    for r in range(1, cost.shape[-3] if died < 0 else 1):
        best = np.maximum(minimum_filter(best, size=size, mode="wrap"), cost[..., r, :, :])
        if not np.isfinite(best).any():
            died = r
            break
    return Bottleneck(value=best.min(axis=(-2, -1)).astype(float), died_at=died)


def edge_routes(
    theta45: tuple[F32, F32], e: GridEdges, s: LadderSettings, dphi: float,
    feasible: NDArray[np.bool_],
) -> NDArray[np.int16]:  # fmt: skip
    """(S, O, N) predecessor index of each edge into rung r, N where it is not allowed.

    An edge is not allowed where a joint steps more than ``max_step`` along it, or where
    it ends on a node that is not ``feasible`` (S, N); index N is a sentinel node of cost
    +inf (:func:`bottleneck`). Only the edges into feasible nodes are computed.
    """
    # Here, not at the top: numba 0.3-0.5 s more on `pipeweld --help`.
    from pipeweld.planning.ladder_kernels import route_table

    return route_table(
        theta45[0], theta45[1], e.gather, e.step3.ravel(), e.base_big.ravel(), np.float32(dphi),
        np.float32(s.max_step), feasible,
    )  # fmt: skip


def smoothest_path(
    allowed: NDArray[np.bool_], penalty: F32, theta45: tuple[F32, F32], e: GridEdges,
    s: LadderSettings, phi: Array,
) -> tuple[NDArray[np.int64], float]:  # fmt: skip
    """The smoothest path through the allowed nodes: flat node index per rung, and its cost.

    Raises:
        InfeasiblePath: when no path through the allowed nodes exists.
    """
    dphi = float(phi[1] - phi[0])
    # Here, not at the top: numba 0.3-0.5 s more on `pipeweld --help`.
    from pipeweld.planning.ladder_kernels import smoothest_rungs

    rungs, nn = allowed.shape
    cost, back, dead = smoothest_rungs(
        allowed, penalty, theta45[0], theta45[1], e.gather, e.step3.ravel(), e.base_cost.ravel(),
        e.base_big.ravel(), np.float32(dphi), np.float32(s.soft_step),
        np.float32(s.step_weight / dphi**2), np.float32(s.max_step),
    )  # fmt: skip
    if dead >= 0:
        raise InfeasiblePath("ladder search: no continuous path", phi=float(phi[dead]))
    flat = np.zeros(rungs, dtype=np.int64)
    flat[-1] = int(np.argmin(cost))
    n = int(round(np.sqrt(nn)))
    for r in range(rungs - 1, 0, -1):
        a, b = e.offsets[back[r, flat[r]]]
        i, j = divmod(int(flat[r]), n)
        flat[r - 1] = ((i - a) % n) * n + (j - b) % n
    return flat, float(cost[flat[-1]])


def unwrap_path(theta23: Array, raw45: Array, tool_angle: Array) -> Array:
    """(S, 5) continuous Theta2..Theta6 of a path.

    Args:
        theta23: (S, 2) continuous Theta2, Theta3 [rad].
        raw45: (S, 2) raw Theta4, Theta5 [rad] (each within 2 pi of its true value).
        tool_angle: (S,) Theta6 [rad].

    Each angle starts within half a turn of the previous link's and is unwrapped along
    the path.
    """
    theta2, theta3 = theta23[:, 0], theta23[:, 1]
    theta3 = theta3 + (theta2[0] + wrap_angle(theta3[0] - theta2[0]) - theta3[0])
    theta4 = np.unwrap(raw45[:, 0])
    theta4 += theta3[0] + wrap_angle(theta4[0] - theta3[0]) - theta4[0]
    theta5 = np.unwrap(raw45[:, 1])
    theta5 += theta4[0] + wrap_angle(theta5[0] - theta4[0]) - theta5[0]
    return np.column_stack([theta2, theta3, theta4, theta5, tool_angle])


def grid_path_angles(flat: NDArray[np.int64], n: int) -> Array:
    """(S, 2) continuous Theta2, Theta3 [rad] of a grid path given by flat node indices."""
    h = 2.0 * np.pi / n
    ij = np.column_stack(divmod(flat, n))
    steps = (np.diff(ij, axis=0) + n // 2) % n - n // 2  # the wrapped grid step
    start = -np.pi + h * ij[0]
    return start + h * np.vstack([np.zeros((1, 2)), np.cumsum(steps, axis=0)])
