"""Why the ladder's paths die although every rung has feasible poses.

When every rung of the planner's ladder has feasible poses but no (branch, winding)
candidate has a path (:func:`pipeweld.planning.search.candidates`), either the joint-rate
limit cuts every edge into some rung, or the feasible poses on either side are not
connected at all. :func:`continuity_failure` tells which: it reruns the candidates'
bottleneck pass with the edge validity ignored (``valid=None``); if paths then exist,
the rate limit binds, and a bisection on ``planner.max_joint_rate`` (edge validity
recomputed on the same nodes) finds the smallest rate at which the grid has a path.
Otherwise it names the constraint whose removal, all others kept, restores a path.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.geometry.seam import Seam
from pipeweld.planning.ladder import bottleneck, edge_routes
from pipeweld.planning.requirements.joint_rate import JointRate
from pipeweld.planning.requirements.requirement_set import NODE_CONSTRAINTS, requirement_set
from pipeweld.planning.search import COARSE_RATE, BranchGrid, Ladder, build_ladder, candidates

#: Relative resolution of the joint rate needed.
RATE_TOLERANCE = 0.005


@dataclass(frozen=True)
class ContinuityFailure:
    """Where and why the ladder's paths die.

    Attributes:
        phi_reached: last rung some path reached [rad].
        phi_died: rung where every path died [rad].
        rate_binds: True when paths exist with the joint-rate limit lifted.
        needed_rate: smallest planner.max_joint_rate [rad/rad] with a grid path (to the
            bisection's resolution), or None when the rate does not bind.
        constraint: when the rate does not bind, the constraint whose removal restores a
            path, or None when none alone does (the poses are not connected on the grid).
    """

    phi_reached: float
    phi_died: float
    rate_binds: bool
    needed_rate: float | None
    constraint: str | None


def _theta45(grid: BranchGrid) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    rungs = grid.nodes.theta4.shape[0]
    return (
        grid.nodes.theta4.reshape(rungs, -1).astype(np.float32),
        grid.nodes.theta5.reshape(rungs, -1).astype(np.float32),
    )


def _has_path(
    allowed: NDArray[np.bool_], gather: NDArray[np.int64], routes: NDArray[np.int16] | None
) -> bool:
    cost = np.where(allowed, np.float32(0.0), np.float32(np.inf))
    return bool(np.isfinite(bottleneck(cost, gather, routes).value))


def _any_path(ladder: Ladder, routes: list[NDArray[np.int16] | None]) -> bool:
    return any(
        _has_path(grid.allowed(k), ladder.edges.gather, route)
        for grid, route in zip(ladder.branches, routes, strict=True)
        for k in ladder.windings
    )


def _routes(ladder: Ladder, grid: BranchGrid, nodes: NDArray[np.bool_]) -> NDArray[np.int16]:
    """The edges into ``nodes`` (S, N) that keep the ladder's joint-rate limit."""
    dphi = float(ladder.phi[1] - ladder.phi[0])
    return edge_routes(_theta45(grid), ladder.edges, ladder.settings, dphi, nodes)


def _without(grid: BranchGrid, winding: int, skip: str) -> NDArray[np.bool_]:
    ok = grid.nodes.winding == winding
    for c in NODE_CONSTRAINTS:
        if c != skip:
            ok = ok & grid.nodes.passes[c]
    return ok.reshape(ok.shape[0], -1)


def needed_joint_rate(ladder: Ladder, rate: float) -> float:
    """Smallest max_joint_rate [rad/rad] above ``rate`` with a path on the ladder's nodes.

    The rate is doubled until a path exists (at most up to the rate at which every edge
    is valid), then bisected geometrically to :data:`RATE_TOLERANCE`; the returned value
    is the upper end of the final bracket (a path exists there).
    """
    phi = ladder.phi
    dphi = float(phi[1] - phi[0])
    h = abs(dphi)
    theta45 = [_theta45(g) for g in ladder.branches]

    def feasible(r: float) -> bool:
        settings = dataclasses.replace(ladder.settings, max_step=COARSE_RATE * r * h)
        routes: list[NDArray[np.int16] | None] = [
            edge_routes(t, ladder.edges, settings, dphi, g.nodes.feasible.reshape(len(phi), -1))
            for t, g in zip(theta45, ladder.branches, strict=True)
        ]
        return _any_path(ladder, routes)

    top = 1.01 * math.pi / (COARSE_RATE * h)  # every wrapped step is <= pi: all edges valid
    lo, hi = rate, min(2.0 * rate, top)
    while hi < top and not feasible(hi):
        lo, hi = hi, min(2.0 * hi, top)
    while hi / lo > 1.0 + RATE_TOLERANCE:
        mid = math.sqrt(lo * hi)
        lo, hi = (lo, mid) if feasible(mid) else (mid, hi)
    return hi


def continuity_failure(cfg: Config, seam: Seam) -> ContinuityFailure | None:
    """Why no path crosses the ladder of ``cfg``; None when a candidate has a path."""
    ladder = build_ladder(cfg, seam)
    cands = candidates(ladder)
    if any(c.feasible for c in cands):
        return None
    died = max(max(c.died_at for c in cands), 0)
    phi = ladder.phi
    reached, dead = float(phi[max(died - 1, 0)]), float(phi[died])
    if _any_path(ladder, [None] * len(ladder.branches)):
        rate = needed_joint_rate(ladder, requirement_set(cfg).of(JointRate).limit)
        return ContinuityFailure(reached, dead, True, rate, None)
    for c in NODE_CONSTRAINTS:
        if any(
            _has_path(relaxed, ladder.edges.gather, _routes(ladder, g, relaxed))
            for g in ladder.branches
            for k in ladder.windings
            for relaxed in (_without(g, k, c),)
        ):
            return ContinuityFailure(reached, dead, False, None, c)
    return ContinuityFailure(reached, dead, False, None, None)
