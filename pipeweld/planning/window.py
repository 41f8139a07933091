"""The ladder again, on a finer grid within a window about a coarse path.

The rungs stay those of the coarse path, so the joint steps between rungs are
resolved ``factor`` times more finely (the coarse grid can only step the free
angles by whole grid steps per rung). Every pair of nodes of consecutive rungs
is an edge candidate (no periodic grid needed). The same two passes as the
coarse search run here: the bottleneck of the node costs within the window,
then the smoothest path under that cap (:mod:`pipeweld.planning.ladder`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.seam import Seam
from pipeweld.planning.ladder import LadderPath, LadderSettings, unwrap_path
from pipeweld.planning.nodes import NodeModel, Nodes, evaluate_nodes, proximal_links

Array = NDArray[np.float64]


@dataclass(frozen=True)
class Window:
    """Nodes of the window about a coarse path, flattened per rung to K = (2w+1)^2.

    Attributes:
        theta2: (S, K) Theta2 [rad] (continuous along the coarse path).
        theta3: (S, K) Theta3 [rad].
        nodes: the evaluated nodes, shape (S, 2w+1, 2w+1).
    """

    theta2: Array
    theta3: Array
    nodes: Nodes


def window_nodes(
    seam: Seam, coarse: LadderPath, m: NodeModel, grid_count: int, factor: int, half: int
) -> Window:
    """Evaluate the nodes within ``half`` fine steps (2 pi / (grid_count factor)) of a path."""
    rungs = len(coarse.phi)
    span = 2.0 * np.pi / (grid_count * factor) * np.arange(-half, half + 1)
    t2 = coarse.link_angles[:, 0, None, None] + span[None, :, None]
    t3 = coarse.link_angles[:, 1, None, None] + span[None, None, :]
    nodes = evaluate_nodes(seam, coarse.phi, proximal_links(seam, t2, t3, m), m)
    k = span.size**2
    th2 = np.broadcast_to(t2, (rungs, span.size, span.size)).reshape(rungs, k)
    th3 = np.broadcast_to(t3, (rungs, span.size, span.size)).reshape(rungs, k)
    return Window(theta2=th2, theta3=th3, nodes=nodes)


def _capped(
    win: Window, phi: Array, levels: tuple[Array, ...], allowed: NDArray[np.bool_],
    valid: NDArray[np.bool_], slack: float,
) -> NDArray[np.bool_]:  # fmt: skip
    """The window's nodes within each level's bottleneck cap, level by level."""
    # Here, not at the top: numba 0.3-0.5 s more on `pipeweld --help`.
    from pipeweld.planning.ladder_kernels import window_peak

    for cost in levels:
        peak = float(window_peak(np.ascontiguousarray(cost, dtype=float), allowed, valid))
        if not np.isfinite(peak):
            raise InfeasiblePath("fine ladder search: no feasible path", phi=float(phi[-1]))
        allowed = allowed & (cost <= peak * (1.0 + slack) + 1e-12)
    return allowed


def refine_path(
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
    # Here, not at the top: numba 0.3-0.5 s more on `pipeweld --help`.
    from pipeweld.planning.ladder_kernels import window_edges, window_smoothest

    rungs, k = allowed.shape
    dphi = float(phi[1] - phi[0])
    th2, th3, th4, th5 = (
        np.ascontiguousarray(a, dtype=float).reshape(rungs, k)
        for a in (win.theta2, win.theta3, win.nodes.theta4, win.nodes.theta5)
    )
    reach = (s.reach + 0.5) * 2.0 * np.pi / s.grid_count
    wsoft = s.step_weight / dphi**2
    valid, edge = window_edges(th2, th3, th4, th5, dphi, s.max_step, reach, s.soft_step, wsoft)
    keep = _capped(win, phi, levels, allowed, valid, slack)
    total, back = window_smoothest(edge, valid, keep, np.ascontiguousarray(penalty, dtype=float))
    if not np.isfinite(total).any():
        raise InfeasiblePath("fine ladder search: no smooth path", phi=float(phi[-1]))
    idx = np.zeros(rungs, dtype=np.int64)
    idx[-1] = int(np.argmin(total))
    for r in range(rungs - 1, 0, -1):
        idx[r - 1] = back[r, idx[r]]
    rows = np.arange(rungs)
    theta23 = np.column_stack([win.theta2[rows, idx], win.theta3[rows, idx]])
    raw45 = np.column_stack([th4[rows, idx], th5[rows, idx]])
    angles = unwrap_path(theta23, raw45, tool_angle)
    return LadderPath(
        phi=phi,
        index=idx[:, None],
        link_angles=angles,
        cost=weighted[rows, idx],
        peaks=tuple(float(c[rows, idx].max()) for c in levels),
        total=float(total[idx[-1]]),
    )
