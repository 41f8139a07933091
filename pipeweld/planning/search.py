"""The search stage of the planner: node grids, candidates, and the least-effort grid path.

For each allowed elbow branch the node grid (:func:`pipeweld.planning.nodes.node_grid`)
is evaluated once; each winding number k that the seam admits then makes a
candidate (branch, k) whose allowed nodes are the feasible ones with that
winding. With ``planner.objective: torque`` a candidate's node cost is the
weighted peak effort ``max_j w_j |tau_j|`` (gravity: at weld speed the inertial
part is below 1e-4 of it), and its bottleneck value is the least peak any grid
path of that candidate can have. Candidates are tried in order of that value
(``objective: clearance``: in order of least wrap, as before); the chosen one's
smoothest path under the cap is then refined on a 4x finer grid in a window
(:mod:`pipeweld.planning.window`), again minimax first.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.dynamics.planar_effort import effort_weights, planar_arm
from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.ik import ELBOW_SIGN
from pipeweld.geometry.kinematics import wrap_angle
from pipeweld.geometry.seam import Seam, seam_angles
from pipeweld.planning.ladder import (
    GridEdges,
    LadderPath,
    LadderSettings,
    bottleneck,
    edge_routes,
    grid_edges,
    grid_path_angles,
    smoothest_path,
    unwrap_path,
)
from pipeweld.planning.nodes import NodeModel, Nodes, grid_angles, node_grid
from pipeweld.planning.requirements.joint_rate import JointRate
from pipeweld.planning.requirements.pipe_clearance import PipeClearance
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.planning.requirements.singularity import ElbowSingularity
from pipeweld.planning.window import refine_path, window_nodes

Array = NDArray[np.float64]
F32 = NDArray[np.float32]

#: Rungs are this many grid steps apart, so that a grid step per rung is a joint rate of
#: 1 / RUNG_STEPS [rad/rad] and the rate limit is resolved in steps of that size.
RUNG_STEPS = 2
#: Fewest rungs of a ladder: an arc shorter than three rung spacings gets rungs closer
#: together, as the smoothing's cubic spline needs four points (a full turn never does).
MIN_RUNGS = 4
#: Slack of the smoothness pass's cap over the coarse and the fine bottleneck value.
COARSE_SLACK = 0.02
FINE_SLACK = 0.005
#: Fine grid of the window search: this many steps per coarse step, and the half-width.
FINE_FACTOR, FINE_HALF = 4, 6
#: The coarse search's edges allow joint rates up to this multiple of planner.max_joint_rate
#: (its grid cannot resolve them better); the window's up to the second number, a little
#: below the limit, so that the smooth path keeps it.
COARSE_RATE, WINDOW_MAX_RATE = 1.0 + 1e-6, 1.0 + 1e-6
#: A path asked to start (end) near a pose starts (ends) at a node whose links 2..5 are
#: each within this angle of that pose's (16 deg: four grid steps) [rad].
NEAR_SPREAD = math.radians(16.0)
#: The window search penalises joint rates above this fraction of planner.max_joint_rate,
#: with this weight per squared excess rate.
WINDOW_RATE, WINDOW_STEP_WEIGHT = 0.85, 1000.0


def grid_count(cfg: Config) -> int:
    """Grid points per free angle over 2 pi (at least 12)."""
    return max(12, int(round(2.0 * math.pi / cfg.planner.grid_step)))


def ladder_settings(cfg: Config) -> LadderSettings:
    """The search's settings from ``cfg.planner`` and the joint-rate requirement."""
    limit = requirement_set(cfg).of(JointRate).limit
    h = RUNG_STEPS * 2.0 * math.pi / grid_count(cfg)  # the rung spacing [rad]
    return LadderSettings(
        grid_count=grid_count(cfg),
        reach=2,
        max_step=COARSE_RATE * limit * h,
        soft_step=0.8 * limit * h,
        step_weight=10.0,
    )


def node_model(cfg: Config, sigma: float) -> NodeModel:
    """The node evaluation's model of ``cfg`` for elbow sign ``sigma``."""
    reqs = requirement_set(cfg)
    return NodeModel(
        lengths=cfg.robot.lengths,
        arm=planar_arm(cfg),
        obstacles=reqs.obstacles,
        sigma=sigma,
        requirements=reqs,
        column_height=cfg.pipe.centre_height,
    )


def winding_candidates(seam: Seam) -> list[int]:
    """Winding numbers k ordered by how little the arm must wrap (|winding| smallest first)."""
    j2 = seam.joint2_in_world - seam.centre_in_world
    mid = 0.5 * (seam.phi_start + seam.phi_end) - math.atan2(j2[1], j2[0])
    k0 = -mid / (2.0 * math.pi)
    base = math.floor(k0)
    return sorted({base, base + 1}, key=lambda k: (round(abs(k - k0), 9), k))


@dataclass(frozen=True)
class BranchGrid:
    """One elbow branch's node grid over the coarse rungs.

    Attributes:
        sigma: elbow sign.
        model: the node model.
        nodes: the nodes, (S, n, n).
        effort: (S, n*n) weighted peak effort of each node [N m], float32.
        levels: the objective's node costs in priority order, each (S, n*n) float32 [N m]
            (:func:`objective_weights`).
        routes: (S, O, n*n) the edges into each rung (:func:`.ladder.edge_routes`).
        start: (n*n,) the first rung's nodes a path may start from (None: every node;
            :func:`near_nodes`).
    """

    sigma: float
    model: NodeModel
    nodes: Nodes
    effort: F32
    levels: tuple[F32, ...]
    routes: NDArray[np.int16]
    start: NDArray[np.bool_] | None = None
    end: NDArray[np.bool_] | None = None

    def allowed(self, winding: int) -> NDArray[np.bool_]:
        """(S, n*n) nodes that meet every constraint and have winding number ``winding``."""
        ok = (self.nodes.feasible & (self.nodes.winding == winding)).reshape(
            self.nodes.feasible.shape[0], -1)
        if self.start is not None:
            ok[0] &= self.start
        if self.end is not None:
            ok[-1] &= self.end
        return ok


@dataclass(frozen=True)
class Ladder:
    """The coarse ladder of a configuration: rungs, edges and the branch grids.

    Attributes:
        phi: (S,) rung angles [rad], in weld order.
        settings: the search settings.
        edges: the periodic grid's edges.
        branches: one grid per allowed elbow branch.
        windings: the winding numbers tried, least wrap first.
        weights: (5,) effort weights of joints 2..6.
        levels: the objective's weights per level (:func:`objective_weights`).
    """

    phi: Array
    settings: LadderSettings
    edges: GridEdges
    branches: tuple[BranchGrid, ...]
    windings: tuple[int, ...]
    weights: Array
    levels: tuple[Array, ...]


def objective_weights(objective: str, weights: Array) -> tuple[Array, ...]:
    """The effort weights of each level of the objective, in priority order.

    ``torque``: joint 2 alone (it carries the whole arm, and every motor mounted on it),
    then every joint weighted; ``weighted``: every joint weighted; ``clearance``: none.
    """
    if objective == "torque":
        return (np.array([weights[0], 0.0, 0.0, 0.0, 0.0]), weights)
    return (weights,) if objective == "weighted" else ()


def level_costs(efforts: np.ndarray, levels: tuple[Array, ...]) -> tuple[F32, ...]:
    """Node costs max_j w_j |tau_j| of each level, from (5, ...) efforts, float32."""
    tau = np.abs(efforts)
    out: list[F32] = []
    for i, w in enumerate(levels):
        same = [k for k in range(i) if np.array_equal(levels[k], w)]
        if same:  # a level repeated (the torque objective's weighted level is the effort)
            out.append(out[same[0]])
            continue
        w32 = w.astype(np.float32)
        # The running maximum over the weighted joints only: every term is >= 0, so the
        # joints of weight 0 (terms 0) do not change it.
        cost = np.zeros(tau.shape[1:], dtype=np.float32)
        for j in np.flatnonzero(w32):
            np.maximum(cost, tau[j] * w32[j], out=cost)
        out.append(cost)
    return tuple(out)


def near_nodes(nodes: Nodes, count: int, near: Array, rung: int = 0) -> NDArray[np.bool_]:
    """(n*n,) a rung's nodes whose links 2..5 lie within :data:`NEAR_SPREAD` of ``near``.

    Args:
        nodes: a branch's nodes, (S, n, n).
        rung: the rung (0: the first, -1: the last).
        count: grid points per free angle.
        near: (4,) absolute angles Theta2..Theta5 of the pose to start near [rad]; each
            node's are compared modulo 2 pi (a joint's whole turns are the same pose).
    """
    grid = grid_angles(count)
    rows = [grid[:, None] + np.zeros((1, count)), grid[None, :] + np.zeros((count, 1)),
            nodes.theta4[rung], nodes.theta5[rung]]
    ok = np.ones((count, count), dtype=bool)
    for angle, target in zip(rows, near, strict=True):
        ok &= np.abs(wrap_angle(np.asarray(angle, dtype=float) - target)) <= NEAR_SPREAD
    return ok.reshape(-1)


def build_ladder(
    cfg: Config, seam: Seam, complete: bool = True, start_near: Array | None = None,
    end_near: Array | None = None,
) -> Ladder:
    """Evaluate the coarse ladder of every allowed elbow branch.

    ``complete``: False evaluates links 4 and 5 only where a node may be feasible
    (:func:`pipeweld.planning.nodes.evaluate_nodes`): the same search, the same
    feasible nodes and their values; the other nodes' constraint outcomes are not all known.
    ``start_near``: (4,) absolute angles Theta2..Theta5 [rad] of a pose the path must start
    near (:func:`near_nodes`); None: any start.
    """
    s = ladder_settings(cfg)
    spacing = RUNG_STEPS * 2.0 * math.pi / s.grid_count
    if seam.span < (MIN_RUNGS - 1) * spacing:  # closer rungs: the same joint rates
        scale = seam.span / (MIN_RUNGS - 1) / spacing
        s = dataclasses.replace(s, max_step=s.max_step * scale, soft_step=s.soft_step * scale)
        spacing = seam.span / (MIN_RUNGS - 1)
    phi = seam_angles(seam, spacing)
    dphi = float(phi[1] - phi[0])
    edges = grid_edges(s.grid_count, s.reach, s, dphi)
    weights = effort_weights(cfg)
    levels = objective_weights(cfg.planner.objective, weights)
    names = ["down", "up"] if cfg.planner.elbow == "auto" else [cfg.planner.elbow]
    grids = []
    for name in names:
        model = node_model(cfg, ELBOW_SIGN[name])
        nodes = node_grid(seam, phi, s.grid_count, model, complete=complete)
        flat = nodes.efforts.reshape(5, len(phi), -1)
        effort, *costs = level_costs(flat, (weights, *levels))
        feasible = nodes.feasible.reshape(len(phi), -1)
        routes = edge_routes(_theta45(nodes), edges, s, dphi, feasible)
        start = None if start_near is None else near_nodes(nodes, s.grid_count, start_near)
        end = None if end_near is None else near_nodes(nodes, s.grid_count, end_near, -1)
        grids.append(BranchGrid(ELBOW_SIGN[name], model, nodes, effort, tuple(costs), routes,
                                start, end))
    return Ladder(phi, s, edges, tuple(grids), tuple(winding_candidates(seam)), weights, levels)


def _theta45(nodes: Nodes) -> tuple[F32, F32]:
    rungs = nodes.theta4.shape[0]
    return (
        nodes.theta4.reshape(rungs, -1).astype(np.float32),
        nodes.theta5.reshape(rungs, -1).astype(np.float32),
    )


@dataclass(frozen=True)
class Candidate:
    """A (branch, winding) choice and the least peaks of its grid paths, level by level.

    Attributes:
        branch: index into :attr:`Ladder.branches`.
        winding: k.
        peaks: bottleneck value of each objective level, each within the caps of the
            levels before it [N m] (+inf: no path); () for the clearance objective.
        feasible: a grid path exists.
        died_at: rung where every path died (-1: a path exists).
        allowed: (S, n*n) the nodes within every level's cap (None until the caps are set).
    """

    branch: int
    winding: int
    peaks: tuple[float, ...]
    feasible: bool
    died_at: int
    allowed: NDArray[np.bool_] | None = None


def capped(
    allowed: NDArray[np.bool_], levels: tuple[F32, ...], gather: NDArray[np.int64],
    routes: NDArray[np.int16] | None, slack: float, first: int = 0,
) -> tuple[NDArray[np.bool_], tuple[float, ...], int]:  # fmt: skip
    """Lexicographic bottleneck: each level's least peak within the caps of the levels before.

    Args:
        allowed: (S, N) the nodes a path may use.
        levels: the objective's node costs, in priority order.
        gather: (O, N) the edges' predecessor index.
        routes: (S, O, N) the edges into each rung, or None (every edge).
        slack: relative slack of each cap over its level's peak.
        first: the levels before this one are not capped (their peaks are +inf in the result
            when they are not computed).

    Returns:
        The nodes within every cap (peak times 1 + slack), the peaks, and the rung where
        every path died (-1: a path exists).
    """
    inf = np.float32(np.inf)
    costs = levels if levels else (np.zeros(allowed.shape, dtype=np.float32),)
    peaks: list[float] = []
    died = -1
    for i, cost in enumerate(costs):
        if i < first:
            peaks.append(np.inf)
            continue
        result = bottleneck(np.where(allowed, cost, inf), gather, routes)
        if i == 0:
            died = result.died_at
        peak = float(result.value)
        peaks.append(peak)
        if not np.isfinite(peak):
            return allowed, tuple(peaks + [np.inf] * (len(costs) - i - 1)), died
        allowed = allowed & (cost <= np.float32(peak * (1.0 + slack)))
    return allowed, tuple(peaks) if levels else (), died


def candidates(ladder: Ladder) -> list[Candidate]:
    """Every (branch, winding), best first: least peaks level by level, then least wrap.

    Every candidate's first level is computed; the later levels only for the candidates
    whose first-level peak ties with the best (within the slack), the others cannot win.
    """
    firsts = []
    for b, grid in enumerate(ladder.branches):
        for k in ladder.windings:
            first = grid.levels[:1]
            _, peaks, died = capped(grid.allowed(k), first, ladder.edges.gather, grid.routes, 0.0)
            firsts.append((b, k, peaks[0] if peaks else (0.0 if died < 0 else np.inf), died))
    best = min(p for _, _, p, _ in firsts)
    out = []
    for b, k, peak, died in firsts:
        grid = ladder.branches[b]
        if np.isfinite(peak) and peak <= best * (1.0 + COARSE_SLACK):
            allowed, peaks, died = capped(
                grid.allowed(k), grid.levels, ladder.edges.gather, grid.routes, COARSE_SLACK
            )
            out.append(Candidate(b, k, peaks, died < 0, died, allowed))
        else:
            rest = (peak,) + (np.inf,) * (len(grid.levels) - 1) if grid.levels else ()
            out.append(Candidate(b, k, rest, bool(np.isfinite(peak)), died))
    order = {k: i for i, k in enumerate(ladder.windings)}
    return sorted(out, key=lambda c: (not c.feasible, c.peaks, order[c.winding], c.branch))


def _penalty(grid: BranchGrid, cfg: Config, rungs: int) -> F32:
    """Node penalty of the smoothness pass.

    Near-singular elbows (:attr:`ElbowSingularity.penalty_sine`), and with the clearance
    objective poses closer than :attr:`PipeClearance.soft_target` to any obstacle.
    """
    reqs = grid.model.requirements
    sine = np.abs(grid.nodes.elbow_sine).reshape(rungs, -1)
    pen = np.maximum(reqs.of(ElbowSingularity).penalty_sine - sine, 0.0) ** 2
    if cfg.planner.objective == "clearance":
        pipe = reqs.of(PipeClearance)
        clear = grid.nodes.clearance.reshape(rungs, -1) + pipe.margin
        pen = pen + np.maximum(pipe.soft_target - clear, 0.0) ** 2
    return (10.0 * pen).astype(np.float32)


def grid_path(cfg: Config, seam: Seam, ladder: Ladder, cand: Candidate) -> LadderPath:
    """The smoothest coarse path of a candidate within its caps, refined in a window."""
    grid = ladder.branches[cand.branch]
    rungs = len(ladder.phi)
    allowed = cand.allowed
    if allowed is None:
        allowed, _, _ = capped(
            grid.allowed(cand.winding), grid.levels, ladder.edges.gather, grid.routes, COARSE_SLACK
        )
    penalty = _penalty(grid, cfg, rungs)
    theta45 = _theta45(grid.nodes)
    flat, _ = smoothest_path(allowed, penalty, theta45, ladder.edges, ladder.settings, ladder.phi)
    n = ladder.settings.grid_count
    rows = np.arange(rungs)
    raw45 = np.column_stack([theta45[0][rows, flat], theta45[1][rows, flat]]).astype(float)
    tool = ladder.phi + math.pi + seam.tool_offset
    angles = unwrap_path(grid_path_angles(flat, n), raw45, tool)
    cost = grid.effort[rows, flat].astype(float)
    coarse = LadderPath(ladder.phi, flat[:, None], angles, cost, (float(cost.max()),), 0.0)
    win = window_nodes(seam, coarse, grid.model, n, FINE_FACTOR, FINE_HALF)
    nodes = win.nodes
    ok = (nodes.feasible & (nodes.winding == cand.winding)).reshape(rungs, -1)
    efforts = nodes.efforts.reshape(5, rungs, -1).astype(float)
    levels = [np.max(np.abs(efforts) * w[:, None, None], axis=0) for w in ladder.levels]
    reqs = grid.model.requirements
    sine = np.abs(nodes.elbow_sine).reshape(rungs, -1)
    pen = 10.0 * np.maximum(reqs.of(ElbowSingularity).penalty_sine - sine, 0.0) ** 2
    if cfg.planner.objective == "clearance":
        pipe = reqs.of(PipeClearance)
        clear = nodes.clearance.reshape(rungs, -1) + pipe.margin
        pen = pen + 10.0 * np.maximum(pipe.soft_target - clear, 0.0) ** 2
    weighted = np.max(np.abs(efforts) * ladder.weights[:, None, None], axis=0)
    return refine_path(
        win, ladder.phi, tuple(levels), weighted, pen, ok, window_settings(cfg, ladder), FINE_SLACK,
        tool,
    )


def window_settings(cfg: Config, ladder: Ladder) -> LadderSettings:
    """The window search's settings: the joint-rate limit hard (its fine grid resolves it)."""
    dphi = abs(float(ladder.phi[1] - ladder.phi[0]))
    rate = requirement_set(cfg).of(JointRate).limit * dphi
    return dataclasses.replace(
        ladder.settings,
        max_step=WINDOW_MAX_RATE * rate,
        soft_step=WINDOW_RATE * rate,
        step_weight=WINDOW_STEP_WEIGHT,
    )


def search_paths(cfg: Config, seam: Seam, ladder: Ladder) -> Iterator[tuple[LadderPath, Candidate]]:
    """Grid paths of the candidates that have one, best first (lazily).

    Raises:
        InfeasiblePath: when no candidate has a path, after the last yield: at the rung
            where the best candidate's paths died.
    """
    cands = candidates(ladder)
    found = False
    for cand in cands:
        if not cand.feasible:
            continue
        found = True
        yield grid_path(cfg, seam, ladder, cand), cand
    if not found:
        last = max(cands, key=lambda c: c.died_at)
        phi = float(ladder.phi[max(last.died_at, 0)])
        any_pose = any(g.nodes.feasible[max(last.died_at, 0)].any() for g in ladder.branches)
        why = "no reachable feasible pose" if any_pose else "no feasible arm pose"
        raise InfeasiblePath(f"ladder search: {why} on any elbow branch and winding", phi=phi)
