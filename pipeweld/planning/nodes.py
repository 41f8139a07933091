"""The ladder's nodes: every arm pose on a grid of the free link angles, checked and costed.

A node is a rung (a seam angle phi) and a pair of absolute angles (Theta2, Theta3)
of links 2 and 3. Joints 4..6 follow from the closed form
(:mod:`pipeweld.geometry.ik`) for one elbow branch. Each node carries, separately,
the outcome of every node constraint of the weld's requirements
(:data:`pipeweld.planning.requirements.requirement_set.NODE_CONSTRAINTS`: reach, the
elbow singularity, the pipe, the floor, the bodies that share a plane), so that a
refusal can name the one that binds; here the nodes are measured
(:class:`~pipeweld.planning.requirements.requirement.NodeMeasures`), the requirements
judge them.

Each node also carries the winding number k of the chain about the pipe (a path keeps
one k), the gravity efforts of joints 2..6
(:func:`pipeweld.dynamics.planar_effort.gravity_efforts_by_joint`), the smallest surface
clearance less its margin and sin theta5.

Links 2 and 3 do not depend on the rung: they are evaluated once per grid and
broadcast (:func:`proximal_links`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pipeweld.dynamics.planar_effort import PlanarArm, gravity_efforts_by_joint
from pipeweld.geometry.clearance import (
    ObstacleModel,
    body_segments,
    column_distance,
    pipe_distance,
    point_segment_distance,
    segment_segment_distance,
    subtended_angle,
)
from pipeweld.geometry.ik import TwoLinkSolution, solve_two_link, unit
from pipeweld.geometry.seam import Seam, seam_points
from pipeweld.planning.requirements.reach import Reach
from pipeweld.planning.requirements.requirement import NodeMeasures
from pipeweld.planning.requirements.requirement_set import NODE_CONSTRAINTS, RequirementSet
from pipeweld.planning.requirements.singularity import ElbowSingularity

Array = NDArray[np.float64]


@dataclass(frozen=True)
class NodeModel:
    """What a node evaluation needs: the arm, its obstacles and the elbow branch.

    Attributes:
        lengths: L2..L6 [m].
        arm: mass properties for the efforts.
        obstacles: pipe, floor and in-plane pairs with their margins.
        sigma: elbow sign of the 2R closed form (+1 down, -1 up).
        requirements: the weld's requirements, which judge the nodes.
        column_height: top of the plinth column (q1) [m].
    """

    lengths: tuple[float, float, float, float, float]
    arm: PlanarArm
    obstacles: ObstacleModel
    sigma: float
    requirements: RequirementSet
    column_height: float


@dataclass(frozen=True)
class Proximal:
    """Links 2 and 3 at the nodes, which do not depend on the rung.

    Attributes:
        theta2: Theta2 [rad], broadcastable node shape.
        theta3: Theta3 [rad].
        joint3_in_world: (..., 2) joint 3 [m].
        joint4_in_world: (..., 2) joint 4 [m].
        pipe: (...) smallest surface distance of links 2 and 3 to the pipe [m].
        floor: (...) lowest point of links 2 and 3 above the floor [m].
        winding: (...) angle links 2 and 3 subtend at the pipe centre [rad].
    """

    theta2: Array
    theta3: Array
    joint3_in_world: Array
    joint4_in_world: Array
    pipe: Array
    floor: Array
    winding: Array


def proximal_links(seam: Seam, theta2: Array, theta3: Array, m: NodeModel) -> Proximal:
    """Evaluate links 2 and 3 at nodes (Theta2, Theta3), broadcasting their shapes."""
    l2, l3 = m.lengths[:2]
    o = m.obstacles
    c, j2 = seam.centre_in_world, seam.joint2_in_world
    j3 = j2 + l2 * unit(theta2)
    p4 = j3 + l3 * unit(theta3)
    j2b = np.broadcast_to(j2, j3.shape)
    radius = o.pipe_radius
    pipe = np.minimum(pipe_distance(j2b, j3, c, radius), pipe_distance(j3, p4, c, radius))
    floor = np.minimum(j3[..., 1], p4[..., 1]) - o.half_width
    wind = subtended_angle(j2b, j3, c) + subtended_angle(j3, p4, c)
    return Proximal(theta2, theta3, j3, p4, pipe - o.half_width, floor, wind)


@dataclass(frozen=True)
class Nodes:
    """Every node of a block of rungs, shape (S, ...) (the broadcast node shape).

    Attributes:
        theta4: raw absolute Theta4 [rad].
        theta5: raw absolute Theta5 [rad].
        passes: constraint name -> True where the node meets it (:data:`NODE_CONSTRAINTS`).
        winding: the chain's winding number k about the pipe.
        efforts: (5, S, ...) gravity efforts of joints 2..6 [N m], float32.
        clearance: smallest surface clearance less its margin over every obstacle [m].
        elbow_sine: sin(theta5).
    """

    theta4: Array
    theta5: Array
    passes: dict[str, NDArray[np.bool_]]
    winding: NDArray[np.int8]
    efforts: NDArray[np.float32]
    clearance: Array
    elbow_sine: Array

    @property
    def feasible(self) -> NDArray[np.bool_]:
        """True where every constraint passes (the winding is the path's to choose)."""
        ok = np.ones(self.theta4.shape, dtype=bool)
        for mask in self.passes.values():
            ok &= mask
        return ok


def evaluate_nodes(
    seam: Seam, phi: Array, prox: Proximal, m: NodeModel, complete: bool = True
) -> Nodes:
    """Evaluate the nodes on rungs ``phi`` [rad] for links 2 and 3 at ``prox``.

    Args:
        seam: the seam.
        phi: (S,) rung angles [rad].
        prox: links 2 and 3 at the nodes.
        m: the node model.
        complete: False: links 4 and 5 are evaluated only at the nodes that meet reach,
            the singularity and the pipe and floor constraints of links 2 and 3 (the others
            are infeasible whatever links 4 and 5 do): elsewhere the pipe, floor and bodies
            constraints read False, the winding 0, the efforts 0 and the clearance -inf.
            Every evaluated node, and :attr:`Nodes.feasible`, is the same as with True.
    """
    _, _, l4, l5, _ = m.lengths
    p4 = prox.joint4_in_world
    extra = (1,) * (p4.ndim - 2)
    pts = seam_points(seam, phi)
    rung = (len(phi),) + extra
    p6 = pts.joint6_position_in_world.reshape(rung + (2,))
    tip = pts.tip_position_in_world.reshape(rung + (2,))
    sol = solve_two_link(p6 - p4, l4, l5, m.sigma)
    th4 = sol.theta4_abs
    shape = th4.shape
    points = (prox.joint3_in_world, p4, p6, tip)
    if complete:
        passes, winding, efforts, clearance = _outer_links(
            seam, phi.reshape(rung), points, th4, sol.valid, sol.elbow_sine, prox, m, shape
        )
    else:
        passes, winding, efforts, clearance = _outer_links_where_needed(
            seam, phi.reshape(rung), points, sol, prox, m, shape
        )
    return Nodes(
        theta4=th4,
        theta5=th4 + sol.theta5_rel,
        passes={k_: np.broadcast_to(v, shape) for k_, v in passes.items()},
        winding=winding,
        efforts=efforts,
        clearance=clearance,
        elbow_sine=sol.elbow_sine,
    )


def _outer_links(
    seam: Seam, phi: Array, points: tuple[Array, Array, Array, Array], th4: Array,
    reach: NDArray[np.bool_], sine: Array, prox: Proximal | Array, m: NodeModel,
    shape: tuple[int, ...], compiled: bool = False,
) -> tuple[dict[str, NDArray[np.bool_]], NDArray[np.int8], NDArray[np.float32], Array]:  # fmt: skip
    """Links 4 and 5 at nodes of ``shape``: the passes, winding, efforts and clearance.

    ``points``: joint 3, joint 4, joint 6 and the tip (..., 2) [m]; ``prox``: the
    :class:`Proximal` of links 2 and 3, or a (3, ...) stack of its pipe, floor and winding;
    ``compiled``: the nodes are (K,) rows, their pipe distances and winding by
    :func:`pipeweld.planning.node_kernels.links45_measures`.
    """
    j3, p4, p6, tip = points
    o = m.obstacles
    c, j2 = seam.centre_in_world, seam.joint2_in_world
    near = (prox.pipe, prox.floor, prox.winding) if isinstance(prox, Proximal) else tuple(prox)
    p4b = np.broadcast_to(p4, shape + (2,))
    j5 = p4b + m.lengths[2] * unit(th4)
    if compiled:  # (K,) nodes: the same values in one pass
        # Here, not at the top: numba 0.3-0.5 s more on `pipeweld --help`.
        from pipeweld.planning.node_kernels import links45_measures

        pipe45, wind = links45_measures(p4b, j5, p6, c, o.pipe_radius, near[2])
    else:
        pipe45 = np.minimum(
            pipe_distance(p4b, j5, c, o.pipe_radius), pipe_distance(j5, p6, c, o.pipe_radius)
        )
        wind = near[2] + subtended_angle(p4b, j5, c) + subtended_angle(j5, p6, c)
    pipe = np.minimum(near[0], pipe45 - o.half_width)
    floor = np.minimum(near[1], j5[..., 1] - o.half_width)
    segs = body_segments((j2, j3, p4, j5, p6, tip), o.torch_span)
    slack = _pair_slack(o, segs, m.column_height, shape)
    measures = NodeMeasures(reach, sine, pipe, floor, slack)
    passes = m.requirements.node_passes(measures)
    j2_angle = math.atan2(j2[1] - c[1], j2[0] - c[0])
    k = np.rint((wind - (phi - j2_angle)) / (2.0 * np.pi)).astype(np.int8)
    x = [j2[0], j3[..., 0], p4[..., 0], j5[..., 0], p6[..., 0], tip[..., 0]]
    efforts = gravity_efforts_by_joint(m.arm, x, shape, np.float32)
    return passes, k, efforts, m.requirements.node_clearance(measures)


def _outer_links_where_needed(
    seam: Seam, phi: Array, points: tuple[Array, Array, Array, Array], sol: TwoLinkSolution,
    prox: Proximal, m: NodeModel, shape: tuple[int, ...],
) -> tuple[dict[str, NDArray[np.bool_]], NDArray[np.int8], NDArray[np.float32], Array]:  # fmt: skip
    """:func:`_outer_links` at the nodes that may be feasible, the rest filled in.

    A node fails the pipe (floor) constraint when links 2 and 3 alone do (the measure is a
    least over the links, the pass is "at least the margin"), so the passes with links 2
    and 3 alone and no in-plane pair pick the nodes that may pass every constraint.
    """
    inf = np.full(shape, np.inf)
    alone = NodeMeasures(
        sol.valid, sol.elbow_sine, np.broadcast_to(prox.pipe, shape),
        np.broadcast_to(prox.floor, shape), inf,
    )  # fmt: skip
    first = m.requirements.node_passes(alone)
    may = np.ones(shape, dtype=bool)
    for mask in first.values():
        may &= mask
    pick = np.flatnonzero(may)
    axes = np.unravel_index(pick, shape)
    flat: dict[tuple[int, ...], NDArray[np.intp]] = {}

    def at(v: NDArray[Any], tail: tuple[int, ...] = ()) -> NDArray[Any]:
        """``v`` (broadcastable to shape + tail) at the picked nodes, (K,) + tail."""
        v = np.asarray(v)
        lead = (1,) * (len(shape) + len(tail) - v.ndim) + v.shape[: v.ndim - len(tail)]
        if lead not in flat:  # the picked nodes' flat index into v's own (non-broadcast) axes
            index = tuple(a if n > 1 else np.zeros_like(a) for a, n in zip(axes, lead, strict=True))
            flat[lead] = np.ravel_multi_index(index, lead)
        return np.take(v.reshape((-1,) + tail), flat[lead], axis=0)  # (a row gather: fast)

    near = np.stack([at(prox.pipe), at(prox.floor), at(prox.winding)])
    j3, p4, p6, tip = (at(v, (2,)) for v in points)
    passes_k, wind_k, efforts_k, clear_k = _outer_links(
        seam, at(phi), (j3, p4, p6, tip), at(sol.theta4_abs), at(sol.valid),
        at(sol.elbow_sine), near, m, (len(pick),), compiled=True,
    )  # fmt: skip
    passes = {}
    for name, mask in passes_k.items():
        full = np.zeros(shape, dtype=bool)
        full.reshape(-1)[pick] = mask
        passes[name] = first[name] if name in (Reach.name, ElbowSingularity.name) else full
    winding = np.zeros(shape, dtype=np.int8)
    winding.reshape(-1)[pick] = wind_k
    efforts = np.zeros((5,) + shape, dtype=np.float32)
    efforts.reshape(5, -1)[:, pick] = efforts_k
    clearance = np.full(shape, -np.inf)
    clearance.reshape(-1)[pick] = clear_k
    return passes, winding, efforts, clearance


def _pair_slack(
    o: ObstacleModel, segs: dict[str, tuple[Array, Array]], column_height: float,
    shape: tuple[int, ...],
) -> Array:  # fmt: skip
    """Smallest distance less margin over the in-plane pairs, (...) [m] (+inf: no pairs).

    A pair's distance is at least the distance of one segment to the other's middle, less
    that one's half length; where this bound already clears the margin it stands in for the
    distance
    (the nodes are feasible for the pair either way), and the exact distance is computed
    only for the nodes where it does not.
    """
    slack = np.full(shape, np.inf)
    for (a, b), margin in zip(o.pairs, o.pair_margins, strict=True):
        widths = o.half_width_of(a) + o.half_width_of(b) + margin
        if a == "column":
            slack = np.minimum(slack, column_distance(*segs[b], column_height) - widths)
            continue
        (a0, a1), (b0, b1) = segs[a], segs[b]
        db = b1 - b0
        # The distance to segment b is at least the distance to its middle less its half length.
        half_b = 0.5 * np.hypot(db[..., 0], db[..., 1])
        bound = point_segment_distance(0.5 * (b0 + b1), a0, a1) - half_b - widths
        bound = np.broadcast_to(bound, shape)
        near = np.nonzero(bound < 0.0)
        exact = bound.copy()
        if near[0].size:
            pick = [np.broadcast_to(v, shape + (2,))[near] for v in (a0, a1, b0, b1)]
            exact[near] = segment_segment_distance(*pick) - widths
        slack = np.minimum(slack, exact)
    return slack


def grid_angles(count: int) -> Array:
    """The periodic grid of a free angle: ``count`` points from -pi, spaced 2 pi / count [rad]."""
    return -np.pi + 2.0 * np.pi * np.arange(count) / count


def node_grid(
    seam: Seam, phi: Array, count: int, m: NodeModel, block: int = 16, complete: bool = True
) -> Nodes:
    """Every node of the periodic (Theta2, Theta3) grid on every rung: shape (S, n, n).

    Rungs are evaluated ``block`` at a time, which bounds the temporaries' memory;
    ``complete``: as :func:`evaluate_nodes`.
    """
    grid = grid_angles(count)
    prox = proximal_links(seam, grid[None, :, None], grid[None, None, :], m)
    parts = [
        evaluate_nodes(seam, phi[i : i + block], prox, m, complete)
        for i in range(0, len(phi), block)
    ]
    return Nodes(
        theta4=np.concatenate([p.theta4 for p in parts]),
        theta5=np.concatenate([p.theta5 for p in parts]),
        passes={k: np.concatenate([p.passes[k] for p in parts]) for k in NODE_CONSTRAINTS},
        winding=np.concatenate([p.winding for p in parts]),
        efforts=np.concatenate([p.efforts for p in parts], axis=1),
        clearance=np.concatenate([p.clearance for p in parts]),
        elbow_sine=np.concatenate([p.elbow_sine for p in parts]),
    )
