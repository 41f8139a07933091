"""Which constraint binds where the seam has no feasible arm pose, and the closest poses.

The planner's node grid (:func:`pipeweld.planning.nodes.node_grid`, the planner's own
grid step and rungs, both elbow branches) says, node by node and constraint by
constraint (:data:`pipeweld.planning.requirements.requirement_set.NODE_CONSTRAINTS`),
what each arm pose meets.
Here that is reduced to what a refusal must say:

* the seam intervals in which no rung has a feasible pose, their edges refined by
  bisection over the seam angle (:func:`infeasible_intervals`);
* the constraint that binds there: the one whose removal, all others kept, gives back
  the most poses; if none alone gives any back, the pair that gives back the most
  (:func:`binding_constraint`); for ``bodies``, the pair of bodies that binds
  (:func:`binding_pair`);
* the poses that come closest to feasible at a seam angle (:func:`closest_poses`):
  fewest constraints failed, then the least shortfall [m].
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.geometry.clearance import body_segments, pair_clearances
from pipeweld.geometry.ik import ELBOW_SIGN, unit
from pipeweld.geometry.seam import Seam, seam_points
from pipeweld.planning.geometry_gaps import pose_free_shortfall
from pipeweld.planning.nodes import NodeModel, Nodes, node_grid, proximal_links
from pipeweld.planning.requirements.requirement_set import NODE_CONSTRAINTS
from pipeweld.planning.requirements.singularity import ElbowSingularity
from pipeweld.planning.search import grid_count, node_model

Array = NDArray[np.float64]

#: Poses drawn differ by at least this much at some joint [m].
DISTINCT = 0.25
#: Bisection steps on each edge of an infeasible seam interval (rung spacing / 2^steps).
EDGE_STEPS = 5


def branch_models(cfg: Config) -> list[tuple[str, NodeModel]]:
    """(name, node model) of each elbow branch the planner searches."""
    names = ["down", "up"] if cfg.planner.elbow == "auto" else [cfg.planner.elbow]
    return [(name, node_model(cfg, ELBOW_SIGN[name])) for name in names]


def node_passes(nodes: Nodes) -> dict[str, NDArray[np.bool_]]:
    """The nodes' passes, with ``singularity`` counted as met where ``reach`` fails.

    An out-of-reach node is clamped to the stretched (or folded) elbow, whose sine is 0:
    its singularity failure is the reach failure's echo, not a second constraint.
    """
    out = dict(nodes.passes)
    out["singularity"] = nodes.passes["singularity"] | ~nodes.passes["reach"]
    return out


def _pass_stack(nodes: Nodes) -> NDArray[np.bool_]:
    """(C, S, N) passes of each constraint, in :data:`NODE_CONSTRAINTS` order."""
    rungs = nodes.theta4.shape[0]
    passes = node_passes(nodes)
    return np.stack([passes[c].reshape(rungs, -1) for c in NODE_CONSTRAINTS])


@dataclass(frozen=True)
class RungCounts:
    """Pose counts per rung over every elbow branch.

    Attributes:
        phi: (S,) rung seam angles [rad], in weld order.
        feasible: (S,) poses meeting every constraint.
        without: constraint name, or "a+b" for a pair -> (S,) poses that meet every
            constraint but that one (or those two).
    """

    phi: Array
    feasible: NDArray[np.int64]
    without: dict[str, NDArray[np.int64]]


def rung_counts(cfg: Config, seam: Seam, phi: Array) -> RungCounts:
    """Count, at rungs ``phi``, the poses that meet every constraint, and all but one or two."""
    n = grid_count(cfg)
    total = np.zeros(len(phi), dtype=np.int64)
    pairs = itertools.combinations(NODE_CONSTRAINTS, 2)
    keys = list(NODE_CONSTRAINTS) + [f"{a}+{b}" for a, b in pairs]
    without = {k: np.zeros(len(phi), dtype=np.int64) for k in keys}
    for _, model in branch_models(cfg):
        p = _pass_stack(node_grid(seam, phi, n, model))
        total += p.all(axis=0).sum(axis=-1)
        for i, c in enumerate(NODE_CONSTRAINTS):
            without[c] += np.delete(p, i, axis=0).all(axis=0).sum(axis=-1)
        for (i, a), (j, b) in itertools.combinations(enumerate(NODE_CONSTRAINTS), 2):
            without[f"{a}+{b}"] += np.delete(p, [i, j], axis=0).all(axis=0).sum(axis=-1)
    return RungCounts(phi=phi, feasible=total, without=without)


def binding_constraint(counts: RungCounts, rungs: NDArray[np.int64]) -> tuple[tuple[str, ...],
                                                                               dict[str, int]]:
    """The constraint(s) that bind at ``rungs`` and the poses each removal gives back.

    Returns:
        The binding constraint as a 1-tuple, a pair when no single one gives a pose back,
        or () when no pair does either; and the poses given back per constraint (and per
        pair, when the pairs were needed).
    """
    single = {c: int(counts.without[c][rungs].sum()) for c in NODE_CONSTRAINTS}
    best = max(NODE_CONSTRAINTS, key=lambda c: single[c])  # ties: the constraints' order
    if single[best] > 0:
        return (best,), single
    pairs = {k: int(v[rungs].sum()) for k, v in counts.without.items() if "+" in k}
    pair = max(pairs, key=lambda k: pairs[k])
    given = {**single, **pairs}
    return (tuple(pair.split("+")) if pairs[pair] > 0 else ()), given


def _bisect_edge(feasible_at, inside: float, outside: float, steps: int) -> tuple[float, float]:
    """Shrink [feasible phi, infeasible phi] by bisection; return the final pair [rad]."""
    for _ in range(steps):
        mid = 0.5 * (inside + outside)
        if feasible_at(mid):
            inside = mid
        else:
            outside = mid
    return inside, outside


@dataclass(frozen=True)
class SeamGap:
    """A seam interval in which no rung of the node grid has a feasible pose.

    Attributes:
        phi_from: first infeasible seam angle found [rad] (weld order).
        phi_to: last infeasible seam angle found [rad].
        last_feasible: feasible seam angle just before it [rad], or None (the start).
        next_feasible: feasible seam angle just after it [rad], or None (the end).
        rungs: (K,) the infeasible rungs' indices.
    """

    phi_from: float
    phi_to: float
    last_feasible: float | None
    next_feasible: float | None
    rungs: NDArray[np.int64]


def infeasible_intervals(cfg: Config, seam: Seam, counts: RungCounts) -> list[SeamGap]:
    """The runs of rungs without a feasible pose, their edges refined by bisection over phi."""
    bad = counts.feasible == 0
    phi = counts.phi
    gaps: list[SeamGap] = []

    def feasible_at(value: float) -> bool:
        return bool(rung_counts(cfg, seam, np.array([value])).feasible[0] > 0)

    start = None
    for r in range(len(phi) + 1):
        if r < len(phi) and bad[r]:
            start = r if start is None else start
            continue
        if start is None:
            continue
        first, last = start, r - 1
        lo, before = float(phi[first]), None
        if first > 0:
            before, lo = _bisect_edge(feasible_at, float(phi[first - 1]), lo, EDGE_STEPS)
        hi, after = float(phi[last]), None
        if last < len(phi) - 1:
            after, hi = _bisect_edge(feasible_at, float(phi[last + 1]), hi, EDGE_STEPS)
        gaps.append(SeamGap(lo, hi, before, after, np.arange(first, last + 1)))
        start = None
    return gaps


def binding_pair(cfg: Config, seam: Seam, phi: float) -> str | None:
    """The pair of in-plane bodies that binds ``bodies`` at ``phi`` (e.g. 'column and link6').

    Among the poses that fail ``bodies`` (those meeting every other constraint, if any),
    the pair that is too close in the most of them; None when no pose fails ``bodies``.
    """
    votes: dict[str, int] = {}
    n = grid_count(cfg)
    grid = -np.pi + 2.0 * np.pi * np.arange(n) / n
    pts = seam_points(seam, np.array([phi]))
    for _, m in branch_models(cfg):
        o = m.obstacles
        if not o.pairs:
            return None
        prox = proximal_links(seam, grid[None, :, None], grid[None, None, :], m)
        nodes = node_grid(seam, np.array([phi]), n, m)
        j5 = prox.joint4_in_world + m.lengths[2] * unit(nodes.theta4[0])
        p6 = np.broadcast_to(pts.joint6_position_in_world[0], j5.shape)
        tip = np.broadcast_to(pts.tip_position_in_world[0], j5.shape)
        points = (seam.joint2_in_world, prox.joint3_in_world[0], prox.joint4_in_world[0], j5,
                  p6, tip)
        slack = pair_clearances(o, body_segments(points, o.torch_span), m.column_height)
        others = np.ones(nodes.theta4.shape[1:], dtype=bool)
        for c in NODE_CONSTRAINTS:
            if c != "bodies":
                others &= nodes.passes[c][0]
        failing = ~nodes.passes["bodies"][0]
        chosen = failing & others if (failing & others).any() else failing
        for (a, b), s, margin in zip(o.pairs, slack, o.pair_margins, strict=True):
            key = f"{a} and {b}"
            hits = int((np.broadcast_to(s - margin < 0.0, chosen.shape) & chosen).sum())
            votes[key] = votes.get(key, 0) + hits
    if not votes or max(votes.values()) == 0:
        return None
    return max(votes, key=lambda k: votes[k])


@dataclass(frozen=True)
class ClosestPose:
    """An arm pose at a seam angle that comes close to feasible.

    Attributes:
        phi: seam angle [rad].
        branch: elbow branch, 'up' or 'down'.
        theta: (5,) absolute link angles Theta2..Theta6 [rad].
        joints_in_world: (6, 2) joints 2..6 and the tip, from the angles [m] (joint 6 and
            the tip miss their targets when ``reach`` fails).
        failed: the constraints it fails (none when feasible).
        shortfall: how far it is from meeting them [m] (clearance shortfall, plus the
            missing reach, plus (min |sin theta5| - |sin theta5|) * min(L4, L5)).
    """

    phi: float
    branch: str
    theta: Array
    joints_in_world: Array
    failed: tuple[str, ...]
    shortfall: float


def closest_poses(
    cfg: Config, seam: Seam, phi: float, count: int = 4, also_failed: tuple[str, ...] = ()
) -> list[ClosestPose]:
    """Up to ``count`` distinct poses at ``phi`` that come closest to feasible.

    Ranked by the number of constraints failed, then by the shortfall; each next pose
    has a joint at least :data:`DISTINCT` from where it is in each pose chosen before.
    ``also_failed`` names constraints every pose fails (the pre-check's, which do not
    depend on the pose).
    """
    n = grid_count(cfg)
    grid = -np.pi + 2.0 * np.pi * np.arange(n) / n
    pts = seam_points(seam, np.array([phi]))
    p6, tool = pts.joint6_position_in_world[0], float(pts.tool_angle[0])
    ranked = []
    extra = sum(pose_free_shortfall(cfg, seam, phi, c) for c in also_failed)
    for name, m in branch_models(cfg):
        l2, l3, l4, l5, l6 = m.lengths
        nodes = node_grid(seam, np.array([phi]), n, m)
        passes = node_passes(nodes)
        prox = proximal_links(seam, grid[None, :, None], grid[None, None, :], m)
        fails = np.stack([~passes[c][0] for c in NODE_CONSTRAINTS])  # (C, n, n)
        dist = np.hypot(*np.moveaxis(p6 - prox.joint4_in_world[0], -1, 0))
        reach = np.maximum(np.maximum(dist - (l4 + l5), abs(l4 - l5) - dist), 0.0)
        least = m.requirements.of(ElbowSingularity).search_sine
        sine = np.maximum(least - np.abs(nodes.elbow_sine[0]), 0.0) * min(l4, l5)
        short = np.maximum(-nodes.clearance[0], 0.0) + reach + sine + extra
        for i, j in zip(*np.unravel_index(np.arange(n * n), (n, n)), strict=True):
            ranked.append((int(fails[:, i, j].sum()), float(short[i, j]), name, i, j, m, nodes,
                           passes))
    ranked.sort(key=lambda t: (t[0], t[1]))
    chosen: list[ClosestPose] = []
    for _, short, name, i, j, m, nodes, passes in ranked:
        t4, t5 = float(nodes.theta4[0, i, j]), float(nodes.theta5[0, i, j])
        theta = np.array([float(grid[i]), float(grid[j]), t4, t5, tool])
        joints = [seam.joint2_in_world]
        for angle, length in zip(theta, m.lengths, strict=True):
            joints.append(joints[-1] + length * unit(angle))
        pts_ij = np.array(joints)
        if any(np.abs(p.joints_in_world - pts_ij).max() < DISTINCT for p in chosen):
            continue
        failed = tuple(c for c in NODE_CONSTRAINTS if not passes[c][0, i, j])
        failed += tuple(c for c in also_failed if c not in failed)
        chosen.append(ClosestPose(phi, name, theta, pts_ij, failed, short))
        if len(chosen) == count:
            break
    return chosen
