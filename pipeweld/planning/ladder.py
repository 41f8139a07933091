"""Ladder-graph dynamic programming over the free link angles (Theta2, Theta3).

As in ROS-Industrial Descartes, each rung is a seam angle ``phi_s`` and its
nodes are the points of a periodic grid of the absolute angles of links 2 and 3.
Joints 4..6 follow from the closed form (:mod:`pipeweld.geometry.ik`) for one elbow
branch. A node is feasible when the IK is valid and not near-singular, every
clearance is above its margin and the chain is wound about the pipe as the
path requires (:func:`pipeweld.geometry.clearance.chain_winding` equals
``phi - pi + 2 pi k`` for the plan's fixed ``k``); that rule stops links from
jumping through the pipe between rungs.

Edges join a node to the (2m+1)^2 nodes within m grid steps on the next rung;
their cost is the sum of squared joint steps, plus a node penalty that keeps
the arm away from its obstacles. The search is vectorised: one ``np.roll`` of
the cost grid per edge offset and rung, no loop over nodes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.clearance import (
    column_distance,
    column_point_distance,
    pipe_distance,
    subtended_angle,
)
from pipeweld.geometry.ik import solve_two_link, unit
from pipeweld.geometry.kinematics import wrap_angle, wrap_angle_float32
from pipeweld.geometry.seam import Seam, seam_points

Array = NDArray[np.float64]


@dataclass(frozen=True)
class LadderSettings:
    """Settings of one ladder search.

    Attributes:
        grid_count: grid points per free angle over 2 pi.
        reach: m, the largest grid step of Theta2 or Theta3 between rungs.
        sigma: elbow sign of the 2R closed form (+1 down, -1 up).
        winding: k, the required winding number of the chain.
        clearance_margin: pipe margin, links 2..5 [m].
        floor_margin: floor margin, every joint [m].
        plinth_margin: column margin, links 3..6 [m]; None: the column is no obstacle.
        clearance_target: distance below which a node is penalised [m].
        min_elbow_sine: smallest |sin theta5| of a feasible node.
        max_step: largest joint step between rungs [rad].
        soft_step: joint step between rungs above which a quadratic penalty acts [rad].
        step_weight: weight of that penalty per squared excess joint rate (excess step / rung
            spacing, [rad/rad]).
        clearance_weight: weight of the clearance penalty [rad^2/m^2].
    """

    grid_count: int
    reach: int
    sigma: float
    winding: int
    clearance_margin: float
    floor_margin: float
    plinth_margin: float | None
    clearance_target: float
    min_elbow_sine: float
    max_step: float
    soft_step: float
    step_weight: float
    clearance_weight: float


@dataclass(frozen=True)
class LadderPath:
    """Cheapest path through the ladder.

    Attributes:
        phi: (S,) rung seam angles [rad].
        link_angles: (S, 5) unwrapped Theta2..Theta6 [rad] along the path.
        min_clearance: (S,) smallest clearance of the path's nodes to any obstacle [m].
        cost: total cost.
    """

    phi: Array
    link_angles: Array
    min_clearance: Array
    cost: float


@dataclass(frozen=True)
class _Rungs:
    theta4: Array  # (S, n, n) raw absolute Theta4
    theta5: Array
    feasible: NDArray[np.bool_]
    penalty: Array
    clearance: Array


@dataclass(frozen=True)
class _Proximal:
    """Links 2 and 3 at the nodes, which do not depend on the rung.

    Attributes:
        joint4_in_world: (S or 1, ..., 2) joint 4 [m].
        ok: (S or 1, ...) True where links 2 and 3 keep their margins.
        clearance: (S or 1, ...) smallest clearance of links 2 and 3 to any obstacle [m].
        winding: (S or 1, ...) angle links 2 and 3 subtend at the pipe centre [rad].
    """

    joint4_in_world: Array
    ok: NDArray[np.bool_]
    clearance: Array
    winding: Array


def _proximal(
    seam: Seam, theta2: Array, theta3: Array, lengths: tuple, radius: float, s: LadderSettings
) -> _Proximal:
    """Evaluate links 2 and 3 at nodes (Theta2, Theta3), vectorised by broadcasting.

    Args:
        seam: the seam.
        theta2: (S or 1, ...) Theta2 of the nodes [rad]; links 2 and 3 are
            evaluated at this (possibly smaller) shape, so a rung-independent grid is cheap.
        theta3: (S or 1, ...) Theta3 of the nodes [rad], broadcastable with theta2.
        lengths: L2..L6 [m].
        radius: pipe radius R [m].
        s: the settings.
    """
    l2, l3 = lengths[:2]
    c = seam.centre_in_world
    j2 = seam.joint2_in_world
    j3 = j2 + l2 * unit(theta2)
    p4 = j3 + l3 * unit(theta3)
    j2b = np.broadcast_to(j2, j3.shape)
    clear = np.minimum(pipe_distance(j2b, j3, c, radius), pipe_distance(j3, p4, c, radius))
    ok = clear >= s.clearance_margin
    floor = np.minimum(j3[..., 1], p4[..., 1])
    ok &= floor >= s.floor_margin
    wind = subtended_angle(j2b, j3, c) + subtended_angle(j3, p4, c)
    if s.plinth_margin is not None:
        col = column_distance(j3, p4, j2[1])
        ok &= col >= s.plinth_margin
        clear = np.minimum(clear, col)
    clear = np.minimum(clear, floor)
    return _Proximal(p4, ok, clear, wind)


def _nodes(
    seam: Seam, phi: Array, proximal: _Proximal, lengths: tuple, radius: float, s: LadderSettings
) -> _Rungs:
    """Evaluate the nodes on every rung, vectorised by broadcasting.

    Args:
        seam: the seam.
        phi: (S,) rung angles [rad].
        proximal: links 2 and 3 at the nodes, from :func:`_proximal`.
        lengths: L2..L6 [m].
        radius: pipe radius R [m].
        s: the settings.

    Returns:
        Arrays of shape (S, ...) (the broadcast node shape).
    """
    _, _, l4, l5, _ = lengths
    c = seam.centre_in_world
    j2 = seam.joint2_in_world
    p4 = proximal.joint4_in_world
    ok, clear, wind = proximal.ok, proximal.clearance, proximal.winding
    extra = (1,) * (p4.ndim - 2)
    pts = seam_points(seam, phi)
    p6 = pts.joint6_position_in_world.reshape((len(phi),) + extra + (2,))
    sol = solve_two_link(p6 - p4, l4, l5, s.sigma)
    th4 = sol.theta4_abs
    th5 = th4 + sol.theta5_rel
    p4b = np.broadcast_to(p4, th4.shape + (2,))
    j5 = p4b + l4 * unit(th4)
    p6b = np.broadcast_to(p6, j5.shape)
    c45 = np.minimum(pipe_distance(p4b, j5, c, radius), pipe_distance(j5, p6b, c, radius))
    ok = ok & sol.valid & (np.abs(sol.elbow_sine) >= s.min_elbow_sine)
    ok &= c45 >= s.clearance_margin
    f5 = j5[..., 1]
    ok &= f5 >= s.floor_margin
    clear = np.minimum(np.minimum(clear, c45), f5)
    if s.plinth_margin is not None:
        h = j2[1]
        # Joint 4 depends on the node only, joint 6 and link 6 on the rung only: each is
        # evaluated at its own shape and broadcast; joint 5 is shared by links 4 and 5.
        e4, e5, e6 = (column_point_distance(p, h) for p in (p4, j5, p6))
        col = np.minimum(
            column_distance(p4b, j5, h, (e4, e5)), column_distance(j5, p6b, h, (e5, e6))
        )
        tip = pts.tip_position_in_world.reshape(p6.shape)
        col = np.minimum(col, column_distance(p6, tip, h, (e6, column_point_distance(tip, h))))
        ok &= col >= s.plinth_margin
        clear = np.minimum(clear, col)
    wind = wind + subtended_angle(p4b, j5, c) + subtended_angle(j5, p6b, c)
    j2_angle = math.atan2(j2[1] - c[1], j2[0] - c[0])
    k = np.rint((wind - (phi.reshape((len(phi),) + extra) - j2_angle)) / (2.0 * np.pi))
    ok &= k == s.winding
    short = np.maximum(s.clearance_target - clear, 0.0)
    sing = np.maximum(2.0 * s.min_elbow_sine - np.abs(sol.elbow_sine), 0.0)
    penalty = s.clearance_weight * (short**2 + sing**2)
    return _Rungs(th4, th5, ok, penalty, clear)


def _node_grids(
    seam: Seam, phi: Array, lengths: tuple, radius: float, s: LadderSettings, block: int = 16
) -> _Rungs:
    """Evaluate every node of the periodic (Theta2, Theta3) grid on every rung: (S, n, n).

    Rungs are evaluated ``block`` at a time, which bounds the temporaries' memory.
    """
    n = s.grid_count
    grid = -np.pi + 2.0 * np.pi * np.arange(n) / n
    proximal = _proximal(seam, grid[None, :, None], grid[None, None, :], lengths, radius, s)
    parts = [
        _nodes(seam, phi[i : i + block], proximal, lengths, radius, s)
        for i in range(0, len(phi), block)
    ]
    return _Rungs(
        *(np.concatenate([getattr(p, f) for p in parts]) for f in _Rungs.__dataclass_fields__)
    )


def _edge_costs(
    d3: NDArray[np.float32],
    d4: NDArray[np.float32],
    d5: NDArray[np.float32],
    dphi: np.float32,
    base_cost: NDArray[np.float32],
    base_big: NDArray[np.float32],
    soft: np.float32,
    wsoft: np.float32,
) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    """Edge costs and largest joint steps of one rung's edges, float32, overwriting d4 and d5.

    The cost is ``base_cost + s4^2 + s5^2 + s6^2 + wsoft (over(s4) + over(s5) + over(s6))``
    with the joint steps ``s4 = d4 - d3``, ``s5 = d5 - d4``, ``s6 = dphi - d5`` and
    ``over(x) = max(|x| - soft, 0)^2``, summed left to right; the largest step is
    ``max(base_big, |s4|, |s5|, |s6|)``. The operations (and so the roundings) are those of
    the plain expressions, done in place to spare the temporaries.
    """
    s4 = d4 - d3
    s5 = np.subtract(d5, d4, out=d4)
    s6 = np.subtract(dphi, d5, out=d5)
    a4, a5, a6 = np.abs(s4), np.abs(s5), np.abs(s6)

    def over(magnitude: NDArray[np.float32]) -> NDArray[np.float32]:
        excess = magnitude - soft
        np.maximum(excess, np.float32(0.0), out=excess)
        return np.multiply(excess, excess, out=excess)

    edge = np.multiply(s4, s4, out=s4)
    edge += base_cost
    edge += np.multiply(s5, s5, out=s5)
    edge += np.multiply(s6, s6, out=s6)
    penalty = over(a4)
    penalty += over(a5)
    penalty += over(a6)
    penalty *= wsoft
    edge += penalty
    big = np.maximum(a4, base_big, out=a4)
    np.maximum(big, np.maximum(a5, a6, out=a5), out=big)
    return edge, big


def search_ladder(
    seam: Seam, phi: Array, lengths: tuple, radius: float, s: LadderSettings
) -> LadderPath:
    """Find the cheapest feasible path through the ladder.

    Args:
        seam: the seam.
        phi: (S,) rung seam angles [rad], in weld order, evenly spaced.
        lengths: L2..L6 [m].
        radius: pipe radius R [m].
        s: the settings.

    Raises:
        InfeasiblePath: when no path exists, with the first rung where every path dies.
    """
    nodes = _node_grids(seam, phi, lengths, radius, s)
    n, m = s.grid_count, s.reach
    h = 2.0 * np.pi / n
    dphi = np.float32(phi[1] - phi[0])
    offsets = [(a, b) for a in range(-m, m + 1) for b in range(-m, m + 1)]
    # Gather index of the predecessor of every node for every offset: (O, n*n).
    ii, jj = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    off = np.array(offsets)
    gather = (((ii[None] - off[:, 0, None, None]) % n) * n + (jj[None] - off[:, 1, None, None]) % n)
    gather = gather.reshape(len(offsets), n * n)
    d2 = (off[:, 0] * h)[:, None].astype(np.float32)
    d3 = (off[:, 1] * h)[:, None].astype(np.float32)
    soft = np.float32(s.soft_step)
    wsoft = np.float32(s.step_weight / dphi**2)

    def over(step: NDArray[np.float32]) -> NDArray[np.float32]:
        return np.maximum(np.abs(step) - soft, np.float32(0.0)) ** 2

    base_cost = d2**2 + (d3 - d2) ** 2 + wsoft * (over(d2) + over(d3 - d2))
    base_big = np.maximum(np.abs(d2), np.abs(d3 - d2))
    theta4_32 = nodes.theta4.reshape(len(phi), n * n).astype(np.float32)
    theta5_32 = nodes.theta5.reshape(len(phi), n * n).astype(np.float32)
    feasible = nodes.feasible.reshape(len(phi), n * n)
    penalty = nodes.penalty.reshape(len(phi), n * n)
    if not feasible[0].any():
        raise InfeasiblePath(
            f"ladder search: no feasible arm pose at the start "
            f"(elbow sigma {s.sigma:+.0f}, winding {s.winding})",
            phi=float(phi[0]),
        )
    cost = np.where(feasible[0], penalty[0], np.inf).astype(np.float32)
    back = np.zeros((len(phi), n * n), dtype=np.int16)
    cols = np.arange(n * n)
    for r in range(1, len(phi)):
        d4 = wrap_angle_float32(theta4_32[r][None] - theta4_32[r - 1][gather])
        d5 = wrap_angle_float32(theta5_32[r][None] - theta5_32[r - 1][gather])
        edge, big = _edge_costs(d3, d4, d5, dphi, base_cost, base_big, soft, wsoft)
        cand = cost[gather]
        cand += edge  # cost[gather] + edge, in cost's dtype
        cand = np.where(big <= np.float32(s.max_step), cand, np.float32(np.inf))
        arg = np.argmin(cand, axis=0)
        best = cand[arg, cols]
        cost = np.where(feasible[r], best + penalty[r], np.inf)
        back[r] = arg
        if not np.isfinite(cost).any():
            why = "no feasible arm pose" if not feasible[r].any() else "no reachable feasible pose"
            raise InfeasiblePath(
                f"ladder search: {why} (elbow sigma {s.sigma:+.0f}, winding {s.winding})",
                phi=float(phi[r]),
            )
    back_ij = back.reshape(len(phi), n, n)
    flat = int(np.argmin(cost))
    total = float(cost.flat[flat])
    i, j = divmod(flat, n)
    idx_path = np.zeros((len(phi), 2), dtype=int)
    shifts = np.zeros((len(phi), 2), dtype=int)
    for r in range(len(phi) - 1, -1, -1):
        idx_path[r] = (i, j)
        if r > 0:
            a, b = offsets[back_ij[r, i, j]]
            shifts[r] = (a, b)
            i, j = (i - a) % n, (j - b) % n
    grid = -np.pi + h * np.arange(n)
    rows = np.arange(len(phi))
    theta2 = grid[idx_path[0, 0]] + h * np.cumsum(shifts[:, 0])
    theta3_0 = theta2[0] + wrap_angle(grid[idx_path[0, 1]] - theta2[0])
    theta3 = theta3_0 + h * np.cumsum(shifts[:, 1])
    raw4 = nodes.theta4[rows, idx_path[:, 0], idx_path[:, 1]]
    raw5 = nodes.theta5[rows, idx_path[:, 0], idx_path[:, 1]]
    theta4 = np.unwrap(raw4)
    theta4 += theta3[0] + wrap_angle(theta4[0] - theta3[0]) - theta4[0]
    theta5 = np.unwrap(raw5)
    theta5 += theta4[0] + wrap_angle(theta5[0] - theta4[0]) - theta5[0]
    angles = np.column_stack([theta2, theta3, theta4, theta5, phi + np.pi + seam.tool_offset])
    clear = nodes.clearance[rows, idx_path[:, 0], idx_path[:, 1]]
    return LadderPath(phi=phi, link_angles=angles, min_clearance=clear, cost=total)


def refine_ladder(
    seam: Seam,
    coarse: LadderPath,
    lengths: tuple,
    radius: float,
    s: LadderSettings,
    factor: int = 4,
    window: int = 6,
) -> LadderPath:
    """Search again on a grid ``factor`` times finer, within a window about a coarse path.

    The rungs stay those of the coarse path, so the joint steps between rungs
    are resolved ``factor`` times more finely (the coarse grid can only step the
    free angles by 0 or one grid step per rung). Every pair of nodes of
    consecutive rungs is an edge candidate (no periodic grid needed).

    Args:
        seam: the seam.
        coarse: a path from :func:`search_ladder`.
        lengths: L2..L6 [m].
        radius: pipe radius R [m].
        s: the settings of the coarse search.
        factor: grid refinement factor.
        window: half-width of the window, in fine grid steps.

    Returns:
        The cheapest path through the window (the coarse path is inside it, so one exists).

    Raises:
        InfeasiblePath: if the window holds no feasible path (cannot happen unless
            the coarse path itself was infeasible).
    """
    phi = coarse.phi
    rungs = len(phi)
    hf = 2.0 * np.pi / (s.grid_count * factor)
    span = hf * np.arange(-window, window + 1)
    t2 = coarse.link_angles[:, 0, None, None] + span[None, :, None]
    t3 = coarse.link_angles[:, 1, None, None] + span[None, None, :]
    nodes = _nodes(seam, phi, _proximal(seam, t2, t3, lengths, radius, s), lengths, radius, s)
    k = span.size**2
    th2 = np.broadcast_to(t2, (rungs, span.size, span.size)).reshape(rungs, k)
    th3 = np.broadcast_to(t3, (rungs, span.size, span.size)).reshape(rungs, k)
    th4 = nodes.theta4.reshape(rungs, k)
    th5 = nodes.theta5.reshape(rungs, k)
    feasible = nodes.feasible.reshape(rungs, k)
    penalty = nodes.penalty.reshape(rungs, k)
    dphi = float(phi[1] - phi[0])
    reach = (s.reach + 0.5) * 2.0 * np.pi / s.grid_count

    def over(step: Array) -> Array:
        return np.maximum(np.abs(step) - s.soft_step, 0.0) ** 2

    cost = np.where(feasible[0], penalty[0], np.inf)
    back = np.zeros((rungs, k), dtype=np.int32)
    for r in range(1, rungs):
        d2 = th2[r][None, :] - th2[r - 1][:, None]  # (from, to)
        d3 = th3[r][None, :] - th3[r - 1][:, None]
        d4 = wrap_angle(th4[r][None, :] - th4[r - 1][:, None])
        d5 = wrap_angle(th5[r][None, :] - th5[r - 1][:, None])
        steps = (d2, d3 - d2, d4 - d3, d5 - d4, dphi - d5)
        edge = sum(x * x + s.step_weight / dphi**2 * over(x) for x in steps)
        big = np.maximum.reduce([np.abs(x) for x in steps])
        ok = (big <= s.max_step) & (np.abs(d2) <= reach) & (np.abs(d3) <= reach)
        cand = np.where(ok, cost[:, None] + edge, np.inf)
        arg = np.argmin(cand, axis=0)
        cost = np.where(feasible[r], cand[arg, np.arange(k)] + penalty[r], np.inf)
        back[r] = arg
        if not np.isfinite(cost).any():
            raise InfeasiblePath("fine ladder search: no feasible path", phi=float(phi[r]))
    idx = np.zeros(rungs, dtype=int)
    idx[-1] = int(np.argmin(cost))
    total = float(cost[idx[-1]])
    for r in range(rungs - 1, 0, -1):
        idx[r - 1] = back[r, idx[r]]
    rows = np.arange(rungs)
    theta2, theta3 = th2[rows, idx], th3[rows, idx]
    theta4 = np.unwrap(th4[rows, idx])
    theta4 += theta3[0] + wrap_angle(theta4[0] - theta3[0]) - theta4[0]
    theta5 = np.unwrap(th5[rows, idx])
    theta5 += theta4[0] + wrap_angle(theta5[0] - theta4[0]) - theta5[0]
    angles = np.column_stack([theta2, theta3, theta4, theta5, phi + np.pi + seam.tool_offset])
    clear = nodes.clearance.reshape(rungs, k)[rows, idx]
    return LadderPath(phi=phi, link_angles=angles, min_clearance=clear, cost=total)
