"""The search stage against brute force: every node sequence of a tiny ladder, and a
reference dynamic programme (float64 joint steps, rolled grids) on the small arm."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.seam import Seam, seam_angles, seam_from_config, seam_points
from pipeweld.planning.ladder import LadderSettings, edge_routes, grid_edges
from pipeweld.planning.nodes import evaluate_nodes, proximal_links
from pipeweld.planning.search import (
    COARSE_RATE,
    COARSE_SLACK,
    NEAR_SPREAD,
    RUNG_STEPS,
    WINDOW_MAX_RATE,
    WINDOW_RATE,
    WINDOW_STEP_WEIGHT,
    BranchGrid,
    Ladder,
    build_ladder,
    candidates,
    capped,
    grid_count,
    ladder_settings,
    level_costs,
    near_nodes,
    objective_weights,
    search_paths,
    winding_candidates,
    window_settings,
)
from tests.planning.small_arm import (
    coarse_cfg,
    enumerate_grid_paths,
    hand_nodes,
    joint_steps,
    link_chain,
    rate_edges,
    reference_minimax,
    wrap,
)

N, RUNGS, DPHI, MAX_STEP = 4, 4, 0.5, 2.6


# --------------------------------------------------------------------------- tiny ladder
def _tiny_ladder(seed: int, objective: str = "torque") -> Ladder:
    """A hand-made ladder: 2 branches, 4 rungs of a 4 x 4 grid, random wrist angles and costs."""
    rng = np.random.default_rng(seed)
    s = LadderSettings(grid_count=N, reach=1, max_step=MAX_STEP, soft_step=1.0, step_weight=0.1)
    edges = grid_edges(N, 1, s, DPHI)
    weights = rng.uniform(0.5, 2.0, 5)
    levels = objective_weights(objective, weights)
    grids = []
    for sigma in (1.0, -1.0):
        nodes = hand_nodes(rng, RUNGS, N, infeasible=0.2)
        flat = nodes.efforts.reshape(5, RUNGS, -1)
        (effort,) = level_costs(flat, (weights,))
        theta45 = (nodes.theta4.reshape(RUNGS, -1).astype(np.float32),
                   nodes.theta5.reshape(RUNGS, -1).astype(np.float32))  # fmt: skip
        routes = edge_routes(theta45, edges, s, DPHI, nodes.feasible.reshape(RUNGS, -1))
        # No node model: the tiny ladder is never refined in a window.
        grids.append(BranchGrid(sigma, None, nodes, effort, level_costs(flat, levels), routes))
    phi = DPHI * np.arange(RUNGS)
    return Ladder(phi, s, edges, tuple(grids), (0, 1), weights, levels)


def _path_facts(grid: BranchGrid, winding: int):
    """Every node sequence of the tiny grid: validity, the rung it fails at, level peaks."""
    flat, moves = enumerate_grid_paths(N, RUNGS, 1)
    h = 2.0 * math.pi / N
    rows = np.arange(RUNGS)
    t4 = grid.nodes.theta4.reshape(RUNGS, -1)[rows, flat]
    t5 = grid.nodes.theta5.reshape(RUNGS, -1)[rows, flat]
    steps = joint_steps(moves[..., 0] * h, moves[..., 1] * h, wrap(np.diff(t4, axis=1)),
                        wrap(np.diff(t5, axis=1)), DPHI)  # fmt: skip
    edge_ok = np.abs(steps).max(axis=0) <= MAX_STEP  # (P, S-1)
    node_ok = grid.allowed(winding)[rows, flat]  # (P, S)
    ok = node_ok & np.concatenate([np.ones((len(flat), 1), bool), edge_ok], axis=1)
    fails = np.where(ok.all(axis=1), RUNGS, np.argmin(ok, axis=1))
    peaks = [level[rows, flat].astype(float).max(axis=1) for level in grid.levels]
    return flat, ok.all(axis=1), fails, peaks


def _lexicographic(valid, peaks, slack):
    """Least peak of each level over the valid paths within the caps of the levels before."""
    out, caps = [], []
    keep = valid.copy()
    for p in peaks:
        best = float(p[keep].min()) if keep.any() else math.inf
        out.append(best)
        if not math.isfinite(best):
            return out + [math.inf] * (len(peaks) - len(out)), caps
        caps.append(np.float32(best * (1.0 + slack)))
        keep &= p <= caps[-1]
    return out, caps


def _brute_candidates(ladder: Ladder):
    rows = []
    for b, grid in enumerate(ladder.branches):
        for k in ladder.windings:
            _, valid, fails, peaks = _path_facts(grid, k)
            first, _ = _lexicographic(valid, peaks[:1], 0.0)
            died = int(fails.max()) if not valid.any() else -1
            rows.append((b, k, first[0] if peaks else (0.0 if valid.any() else math.inf), died,
                         valid, peaks))  # fmt: skip
    best = min(r[2] for r in rows)
    out = []
    for b, k, first, died, valid, peaks in rows:
        grid = ladder.branches[b]
        if math.isfinite(first) and first <= best * (1.0 + COARSE_SLACK):
            lex, caps = _lexicographic(valid, peaks, COARSE_SLACK)
            allowed = grid.allowed(k).copy()
            for level, cap in zip(grid.levels, caps, strict=False):
                allowed &= level <= cap
            out.append((b, k, tuple(lex) if peaks else (), died < 0, died, allowed))
        else:
            rest = (first,) + (math.inf,) * (len(peaks) - 1) if peaks else ()
            out.append((b, k, rest, math.isfinite(first), died, None))
    return sorted(out, key=lambda c: (not c[3], c[2], c[1], c[0]))


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("objective", ["torque", "weighted", "clearance"])
def test_candidates_equal_exhaustive_enumeration_of_the_tiny_ladder(seed, objective):
    ladder = _tiny_ladder(seed, objective)
    got = candidates(ladder)
    want = _brute_candidates(ladder)
    assert [(c.branch, c.winding) for c in got] == [(w[0], w[1]) for w in want]
    for c, (_, _, peaks, feasible, died, allowed) in zip(got, want, strict=True):
        assert c.peaks == peaks
        assert (c.feasible, c.died_at) == (feasible, died)
        if allowed is not None:
            np.testing.assert_array_equal(c.allowed, allowed.reshape(RUNGS, -1))


def test_the_tiny_ladders_are_not_trivial():
    """Across the seeds the rate limit cuts edges, and both feasible and dead candidates occur."""
    cut, feasible, dead = 0, 0, 0
    for seed in range(6):
        for grid in _tiny_ladder(seed).branches:
            for k in (0, 1):
                _, valid, fails, _ = _path_facts(grid, k)
                feasible += bool(valid.any())
                dead += not valid.any()
            cut += int((grid.routes[1:] == N * N).sum())
    assert cut > 0 and feasible > 0 and dead > 0


def test_capped_from_a_later_level_ignores_the_earlier_ones():
    ladder = _tiny_ladder(2)
    for grid in ladder.branches:
        for k in (0, 1):
            _, valid, _, peaks = _path_facts(grid, k)
            if not valid.any():
                continue
            _, got, died = capped(grid.allowed(k), grid.levels, ladder.edges.gather,
                                  grid.routes, 0.0, first=1)  # fmt: skip
            assert got[0] == math.inf
            assert got[1] == float(peaks[1][valid].min())
            assert died == -1


# --------------------------------------------------------------------------- settings
def test_grid_count_and_ladder_settings_follow_the_planner_section(paper_cfg):
    assert grid_count(paper_cfg) == 90  # 4 deg
    assert grid_count(paper_cfg.replace(**{"planner.grid_step": math.radians(15.0)})) == 24
    assert grid_count(paper_cfg.replace(**{"planner.grid_step": 0.26})) == 24
    s = ladder_settings(paper_cfg)
    h = RUNG_STEPS * 2.0 * math.pi / 90
    assert s.grid_count == 90 and s.reach == 2
    assert s.max_step == pytest.approx(COARSE_RATE * 2.0 * h, rel=1e-15)
    assert s.soft_step == pytest.approx(0.8 * 2.0 * h, rel=1e-15)


def test_window_settings_make_the_rate_limit_hard_on_the_rung_spacing(small):
    cfg, _, ladder = small
    s = window_settings(cfg, ladder)
    rate = cfg.planner.max_joint_rate * abs(float(ladder.phi[1] - ladder.phi[0]))
    assert s.max_step == pytest.approx(WINDOW_MAX_RATE * rate, rel=1e-15)
    assert s.soft_step == pytest.approx(WINDOW_RATE * rate, rel=1e-15)
    assert s.step_weight == WINDOW_STEP_WEIGHT
    assert (s.grid_count, s.reach) == (ladder.settings.grid_count, ladder.settings.reach)


def test_objective_weights_and_level_costs():
    w = np.array([1.0, 2.0, 3.0, 4.0, 5.0])
    torque = objective_weights("torque", w)
    assert len(torque) == 2
    np.testing.assert_array_equal(torque[0], [1.0, 0.0, 0.0, 0.0, 0.0])
    np.testing.assert_array_equal(torque[1], w)
    assert len(objective_weights("weighted", w)) == 1
    assert objective_weights("clearance", w) == ()
    rng = np.random.default_rng(3)
    efforts = rng.uniform(-10.0, 10.0, (5, 3, 7)).astype(np.float32)
    (got,) = level_costs(efforts, (w,))
    want = np.array([[max(w[j] * abs(efforts[j, s, v]) for j in range(5)) for v in range(7)]
                     for s in range(3)])  # fmt: skip
    np.testing.assert_allclose(got, want, rtol=1e-6)
    assert got.dtype == np.float32


def _seam(phi_start: float, phi_end: float, joint2=(0.0, 3.45)) -> Seam:
    return Seam(np.array([3.0, 3.45]), 0.505, 2.805, phi_start, phi_end, np.array(joint2))


@pytest.mark.parametrize(
    ("start", "end", "want"),
    [
        # Joint 2 at angle pi from the centre; mid-seam pi: k0 = 0 (no wrap), then k = 1.
        (0.0, 2.0 * math.pi, [0, 1]),
        # mid-seam 3 pi / 2: k0 = -1/4, nearer 0 than -1.
        (0.5 * math.pi, 2.5 * math.pi, [0, -1]),
        # mid-seam 2 pi: k0 = -1/2, a tie: the smaller k first.
        (math.pi, 3.0 * math.pi, [-1, 0]),
        # cw from 0: mid-seam -pi, k0 = 1.
        (0.0, -2.0 * math.pi, [1, 2]),
    ],
)
def test_winding_candidates_by_hand(start, end, want):
    assert winding_candidates(_seam(start, end)) == want


def test_winding_candidates_with_joint2_above_the_centre():
    # Joint 2 at angle pi/2 from the centre, mid-seam pi: k0 = -1/4.
    assert winding_candidates(_seam(0.0, 2.0 * math.pi, joint2=(3.0, 6.0))) == [0, -1]


# --------------------------------------------------------------------------- the small arm
@pytest.fixture(scope="module")
def small(paper_cfg):
    cfg = coarse_cfg(paper_cfg)
    seam = seam_from_config(cfg)
    return cfg, seam, build_ladder(cfg, seam)


def test_build_ladder_rungs_and_branches(small):
    cfg, seam, ladder = small
    n = grid_count(cfg)
    np.testing.assert_array_equal(ladder.phi, seam_angles(seam, RUNG_STEPS * 2.0 * math.pi / n))
    assert [g.sigma for g in ladder.branches] == [1.0, -1.0]  # auto: down, then up
    assert ladder.windings == (0, 1)
    for g in ladder.branches:
        assert g.nodes.theta4.shape == (len(ladder.phi), n, n)
    one = build_ladder(cfg.replace(**{"planner.elbow": "up"}), seam)
    assert [g.sigma for g in one.branches] == [-1.0]
    np.testing.assert_array_equal(one.branches[0].effort, ladder.branches[1].effort)


CASES = {
    "paper": {},
    "cw": {"weld.direction": "cw"},
    "start -3 rad": {"weld.start_angle": -3.0},  # some candidates have rungs without nodes
    "start 2 rad": {"weld.start_angle": 2.0},  # the tool angle a turn back (tool_offset)
    "weighted": {"planner.objective": "weighted",
                 "planner.effort_weights": [1.0, 2.0, 0.5, 3.0, 1.5]},
    "clearance": {"planner.objective": "clearance"},
}  # fmt: skip


@pytest.fixture(scope="module", params=list(CASES))
def case(request, paper_cfg):
    cfg = coarse_cfg(paper_cfg, **CASES[request.param])
    seam = seam_from_config(cfg)
    return cfg, seam, build_ladder(cfg, seam)


def _reference_levels(ladder: Ladder, branch: int, winding: int, edges, slack: float):
    """(path exists, died at, lexicographic peaks) of a candidate by the reference programme."""
    grid = ladder.branches[branch]
    allowed = grid.allowed(winding).reshape(grid.nodes.theta4.shape)
    value, died = reference_minimax(np.where(allowed, 0.0, np.inf), edges, 2)
    peaks = []
    for level in grid.levels:
        cost = level.reshape(allowed.shape).astype(float)
        peaks.append(reference_minimax(np.where(allowed, cost, np.inf), edges, 2)[0])
        if not math.isfinite(peaks[-1]):
            break
        allowed = allowed & (cost <= np.float32(peaks[-1] * (1.0 + slack)))
    return math.isfinite(value), died, peaks


def test_candidates_equal_a_reference_programme_on_the_small_arm(case):
    _, _, ladder = case
    dphi = float(ladder.phi[1] - ladder.phi[0])
    edges = [rate_edges(g.nodes.theta4, g.nodes.theta5, 2, dphi, ladder.settings.max_step)
             for g in ladder.branches]  # fmt: skip
    cands = candidates(ladder)
    ref = {(c.branch, c.winding): _reference_levels(ladder, c.branch, c.winding,
                                                   edges[c.branch], COARSE_SLACK)
           for c in cands}  # fmt: skip
    levels = len(ladder.levels)
    firsts = [peaks[0] for _, _, peaks in ref.values() if peaks]
    best = min(firsts) if firsts else 0.0
    for c in cands:
        exists, died, peaks = ref[(c.branch, c.winding)]
        assert (c.feasible, c.died_at) == (exists, died)
        if not levels:
            assert c.peaks == ()
        elif not exists:
            assert c.peaks == (math.inf,) * levels
        elif peaks[0] <= best * (1.0 + COARSE_SLACK):  # a contender: every level capped
            assert c.peaks == tuple(peaks)
        else:  # it cannot win: the first level only
            assert c.peaks == (peaks[0],) + (math.inf,) * (levels - 1)
    assert cands[0].feasible
    feasible = [c.peaks for c in cands if c.feasible]
    assert feasible == sorted(feasible)
    assert [c.feasible for c in cands] == sorted((c.feasible for c in cands), reverse=True)


def test_grid_path_is_a_feasible_pose_sequence_on_the_seam(case):
    cfg, seam, ladder = case
    path, cand = next(search_paths(cfg, seam, ladder))
    # Every pose puts the tip on its seam target, the electrode radial.
    tips = link_chain(seam.joint2_in_world, cfg.robot.lengths, path.link_angles)
    np.testing.assert_allclose(tips, seam_points(seam, ladder.phi).tip_position_in_world,
                               atol=1e-9)  # fmt: skip
    np.testing.assert_allclose(path.link_angles[:, 4], ladder.phi + math.pi + seam.tool_offset)
    # Joint steps keep the rate limit (the window's limit is hard).
    theta = path.link_angles
    q = np.column_stack([theta[:, 0], np.diff(theta, axis=1)])
    dphi = abs(float(ladder.phi[1] - ladder.phi[0]))
    assert np.abs(np.diff(q, axis=0)).max() <= WINDOW_MAX_RATE * cfg.planner.max_joint_rate * dphi
    # Each node meets every constraint with the candidate's winding and costs what it says.
    grid = ladder.branches[cand.branch]
    prox = proximal_links(seam, theta[:, 0][:, None], theta[:, 1][:, None], grid.model)
    nodes = evaluate_nodes(seam, ladder.phi, prox, grid.model)
    assert nodes.feasible.shape == (len(ladder.phi), 1)  # one node per rung
    assert nodes.feasible.all()
    assert (nodes.winding == cand.winding).all()
    weighted = np.max(np.abs(nodes.efforts[..., 0]) * ladder.weights[:, None], axis=0)
    np.testing.assert_allclose(path.cost, weighted, rtol=1e-5)
    # The fine search is no worse than the coarse bottleneck (its window holds the coarse path).
    assert len(path.peaks) == len(ladder.levels)
    if cand.peaks:
        assert path.peaks[0] <= cand.peaks[0] * (1.0 + COARSE_SLACK)


def test_search_paths_yields_the_feasible_candidates_best_first(small):
    cfg, seam, ladder = small
    got = [cand for _, cand in search_paths(cfg, seam, ladder)]
    want = [c for c in candidates(ladder) if c.feasible]
    assert [(c.branch, c.winding) for c in got] == [(c.branch, c.winding) for c in want]
    assert got and all(a.peaks <= b.peaks for a, b in zip(got, got[1:], strict=False))


def test_search_paths_raises_where_the_paths_died(paper_cfg):
    cfg = coarse_cfg(paper_cfg, **{"planner.max_joint_rate": 0.3})
    seam = seam_from_config(cfg)
    ladder = build_ladder(cfg, seam)
    cands = candidates(ladder)
    assert not any(c.feasible for c in cands)
    died = max(c.died_at for c in cands)
    with pytest.raises(InfeasiblePath) as info:
        list(search_paths(cfg, seam, ladder))
    assert info.value.phi == float(ladder.phi[died])
    assert "no reachable feasible pose" in info.value.reason


def test_search_paths_says_when_a_rung_has_no_feasible_pose_at_all(paper_cfg):
    cfg = coarse_cfg(paper_cfg, **{"pipe.distance": 9.0})  # joint 6 out of reach at phi = 0
    seam = seam_from_config(cfg)
    ladder = build_ladder(cfg, seam)
    assert not any(g.nodes.feasible[0].any() for g in ladder.branches)
    with pytest.raises(InfeasiblePath) as info:
        next(search_paths(cfg, seam, ladder))
    assert info.value.phi == float(ladder.phi[0])
    assert "no feasible arm pose" in info.value.reason


def test_start_and_end_nodes_against_a_loop_over_the_grid(small):
    cfg, seam, ladder = small
    n = grid_count(cfg)
    grid = -math.pi + 2.0 * math.pi * np.arange(n) / n
    rng = np.random.default_rng(31)
    g = ladder.branches[0]
    for rung in (0, -1):
        i, j = np.argwhere(g.nodes.feasible[rung])[rng.integers(0, g.nodes.feasible[rung].sum())]
        near = np.array([grid[i], grid[j], g.nodes.theta4[rung, i, j], g.nodes.theta5[rung, i, j]])
        near = near + rng.uniform(-0.1, 0.1, 4) + 2.0 * math.pi * rng.integers(-2, 3, 4)
        got = near_nodes(g.nodes, n, near, rung).reshape(n, n)
        for a in range(n):
            for b in range(n):
                angles = [grid[a], grid[b], g.nodes.theta4[rung, a, b], g.nodes.theta5[rung, a, b]]
                want = all(abs((x - y + math.pi) % (2.0 * math.pi) - math.pi) <= NEAR_SPREAD
                           for x, y in zip(angles, near, strict=True))
                assert got[a, b] == want
        assert got[i, j]
        # the ladder asked to start (end) there allows only those nodes on that rung
        kw = {"start_near": near} if rung == 0 else {"end_near": near}
        limited = build_ladder(cfg, seam, **kw)
        for k in ladder.windings:
            np.testing.assert_array_equal(limited.branches[0].allowed(k)[rung],
                                          g.allowed(k)[rung] & got.reshape(-1))
            np.testing.assert_array_equal(limited.branches[0].allowed(k)[1:-1],
                                          g.allowed(k)[1:-1])
