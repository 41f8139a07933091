"""The 1-D fix searches: windows by closed form, the scan and bisections against a known
feasible set, and on the small arm against a reference feasibility (the wrist circle's
closed-form limits, and a path by the reference programme)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.config.job_config import Config
from pipeweld.geometry.seam import seam_from_config
from pipeweld.planning import fix_search
from pipeweld.planning.fix_search import (
    COARSE_GRID,
    COARSE_STEPS,
    NUDGE,
    SCAN_POINTS,
    TOLERANCE,
    SettingFix,
    current_value,
    refine_nearest,
    search_feasible,
    search_fixes,
    search_setting,
    search_window,
)
from pipeweld.planning.search import build_ladder
from tests.planning.small_arm import (
    allowed_without,
    coarse_cfg,
    rate_edges,
    reference_minimax,
)


def _nudged(lo: float, hi: float) -> tuple[float, float]:
    return lo + NUDGE * max(abs(lo), 1.0), hi - NUDGE * max(abs(hi), 1.0)


# --------------------------------------------------------------------------- windows
def test_search_windows_are_the_pre_checks_closed_form_limits(paper_cfg):
    cfg = paper_cfg
    pl, w = cfg.planner, cfg.seam_radius + cfg.robot.lengths[4]
    reach = sum(cfg.robot.lengths[:4])
    want = _nudged(cfg.pipe.radius + pl.clearance_margin, reach - w)
    assert search_window(cfg, "pipe.distance") == pytest.approx(want, rel=1e-15)
    column = cfg.replace(**{"construction.column": "in_plane"})
    want = _nudged(w + pl.plinth_margin + cfg.robot.width, reach - w)
    assert search_window(column, "pipe.distance") == pytest.approx(want, rel=1e-15)
    want = _nudged(w + 0.5 * cfg.robot.width + pl.floor_margin, cfg.robot.plinth_travel[1])
    assert search_window(cfg, "pipe.centre_height") == pytest.approx(want, rel=1e-15)
    turned = cfg.replace(**{"weld.start_angle": 1.0})
    want = (1.0 - math.pi, 1.0 + math.pi * (1.0 - 2.0 / SCAN_POINTS))
    assert search_window(turned, "weld.start_angle") == pytest.approx(want, rel=1e-15)


def test_an_empty_window_is_none(paper_cfg):
    short = paper_cfg.replace(**{"robot.link_lengths": [0.5, 0.5, 0.5, 0.5, 2.3]})
    assert search_window(short, "pipe.distance") is None  # reach - wrist < 0
    fix = search_setting(short, "pipe.distance", "m")
    assert fix.ranges == () and fix.nearest is None and fix.evaluations == 0
    assert fix.window == (3.0, 3.0) and fix.relative_change == math.inf


def test_current_value_reads_the_dotted_field(paper_cfg):
    assert current_value(paper_cfg, "pipe.distance") == paper_cfg.pipe.distance
    assert current_value(paper_cfg, "weld.start_angle") == 0.0


# --------------------------------------------------------------------------- a known set
class _Known:
    """A stand-in for search_feasible: works on known intervals of one field, per grid step."""

    def __init__(self, field: str, coarse: list[tuple[float, float]],
                 fine: list[tuple[float, float]] | None = None) -> None:  # fmt: skip
        self.field, self.coarse, self.fine = field, coarse, fine or coarse
        self.grids: list[float] = []

    def __call__(self, cfg: Config, seam_of=None) -> bool:
        self.grids.append(cfg.planner.grid_step)
        ranges = self.fine if math.isclose(cfg.planner.grid_step, STEP) else self.coarse
        value = current_value(cfg, self.field)
        return any(lo <= value <= hi for lo, hi in ranges)


STEP = math.radians(4.0)  # the paper's grid step: the fine oracle's


@pytest.fixture
def known(monkeypatch):
    def install(field, coarse, fine=None):
        oracle = _Known(field, coarse, fine)
        monkeypatch.setattr(fix_search, "search_feasible", oracle)
        return oracle

    return install


def _width(fix: SettingFix) -> float:
    return fix.window[1] - fix.window[0]


def test_the_scan_and_bisection_bracket_a_known_high_edge(paper_cfg, known):
    cfg = paper_cfg.replace(**{"pipe.distance": 8.0})
    oracle = known("pipe.distance", [(1.0, 6.3)])
    fix = search_setting(cfg, "pipe.distance", "m")
    assert set(oracle.grids) == {COARSE_GRID}  # the paper's 4 deg is finer than the scan's
    (r,) = fix.ranges
    bracket = _width(fix) / (SCAN_POINTS - 1) / 2**COARSE_STEPS
    assert fix.nearest == r.high and r.high <= 6.3 < r.above
    assert r.above - r.high == pytest.approx(bracket, rel=1e-9)
    assert r.below is not None and r.below < 1.0 <= r.low  # the far edge to the scan's step
    assert r.low - r.below == pytest.approx(_width(fix) / (SCAN_POINTS - 1), rel=1e-9)
    assert fix.evaluations == SCAN_POINTS + COARSE_STEPS == len(oracle.grids)
    assert not fix.fine_edge
    assert fix.relative_change == pytest.approx((8.0 - r.high) / _width(fix), rel=1e-12)


def test_a_low_edge_and_the_nearer_of_two_ranges(paper_cfg, known):
    cfg = paper_cfg.replace(**{"pipe.distance": 4.3})
    known("pipe.distance", [(1.0, 2.0), (5.0, 7.0)])
    fix = search_setting(cfg, "pipe.distance", "m")
    assert len(fix.ranges) == 2
    near = fix.ranges[1]
    assert fix.nearest == near.low and near.below < 5.0 <= near.low
    assert near.low - near.below == pytest.approx(
        _width(fix) / (SCAN_POINTS - 1) / 2**COARSE_STEPS, rel=1e-9
    )
    # The far range keeps the scan's resolution.
    assert fix.ranges[0].above - fix.ranges[0].high == pytest.approx(
        _width(fix) / (SCAN_POINTS - 1), rel=1e-9
    )


def test_a_range_to_the_windows_end_recommends_the_end(paper_cfg, known):
    cfg = paper_cfg.replace(**{"pipe.distance": 9.0})  # beyond the window's high end
    known("pipe.distance", [(5.0, 100.0)])
    fix = search_setting(cfg, "pipe.distance", "m")
    (r,) = fix.ranges
    assert r.above is None and fix.nearest == fix.window[1]
    assert fix.evaluations == SCAN_POINTS  # nothing to bisect at an analytic limit


def test_no_fix_when_the_current_value_works_or_nothing_does(paper_cfg, known):
    known("pipe.distance", [(2.0, 4.0)])
    fix = search_setting(paper_cfg, "pipe.distance", "m")
    assert fix.nearest is None and fix.ranges[0].low <= 3.0 <= fix.ranges[0].high
    known("pipe.distance", [])
    fix = search_setting(paper_cfg, "pipe.distance", "m")
    assert fix.ranges == () and fix.nearest is None and fix.relative_change == math.inf


@pytest.mark.parametrize("fine_edge", [6.28, 6.36])  # inside, then beyond the coarse bracket
def test_refine_nearest_finds_the_fine_grids_edge(paper_cfg, known, fine_edge):
    cfg = paper_cfg.replace(**{"pipe.distance": 6.6})
    oracle = known("pipe.distance", [(1.0, 6.3)], [(1.0, fine_edge)])
    coarse = search_setting(cfg, "pipe.distance", "m")
    fix = refine_nearest(cfg, coarse)
    assert fix.fine_edge and oracle.grids[coarse.evaluations:] == [STEP] * (
        fix.evaluations - coarse.evaluations
    )
    (r,) = fix.ranges
    assert fix.nearest == r.high and r.high <= fine_edge < r.above
    assert r.above - r.high <= TOLERANCE * _width(fix)


def test_search_fixes_refines_the_setting_needing_the_least_change(paper_cfg, monkeypatch):
    sets = {
        "pipe.distance": (5.0, 6.0),  # 2 m away in a 8.1 m window
        "pipe.centre_height": (3.6, 4.0),  # 0.15 m away in a 7.1 m window: the least change
        "weld.start_angle": (10.0, 11.0),  # outside its window: nothing works
    }

    base = paper_cfg

    def works(cfg: Config, seam_of=None) -> bool:
        """Works when exactly one setting is changed, into its set."""
        changed = [f for f in sets if current_value(cfg, f) != current_value(base, f)]
        if len(changed) != 1:
            return False
        lo, hi = sets[changed[0]]
        return lo <= current_value(cfg, changed[0]) <= hi

    monkeypatch.setattr(fix_search, "search_feasible", works)
    fixes = search_fixes(base)
    by_field = {f.field: f for f in fixes}
    assert [f.field for f in fixes] == [f for f, _ in fix_search.SETTINGS]
    assert by_field["pipe.centre_height"].fine_edge
    assert not by_field["pipe.distance"].fine_edge
    assert by_field["weld.start_angle"].nearest is None
    height = by_field["pipe.centre_height"]
    assert height.nearest <= 3.6 + TOLERANCE * _width(height) and height.nearest >= 3.6
    distance = by_field["pipe.distance"].nearest
    bracket = _width(by_field["pipe.distance"]) / (SCAN_POINTS - 1) / 2**COARSE_STEPS
    assert distance is not None and 5.0 <= distance <= 5.0 + bracket


# --------------------------------------------------------------------------- the small arm
def _reference_feasible(cfg: Config) -> bool:
    """The wrist circle's closed-form limits, then a grid path by the reference programme."""
    d, h = cfg.pipe.distance, cfg.pipe.centre_height
    w, pl = cfg.seam_radius + cfg.robot.lengths[4], cfg.planner
    lengths = cfg.robot.lengths[:4]
    reach, inner = sum(lengths), 2.0 * max(lengths) - sum(lengths)
    if d - cfg.pipe.radius < pl.clearance_margin or d + w > reach or abs(d - w) < inner:
        return False
    if h - w - 0.5 * cfg.robot.width < pl.floor_margin:
        return False
    seam = seam_from_config(cfg)
    ladder = build_ladder(cfg, seam)
    dphi = float(ladder.phi[1] - ladder.phi[0])
    for grid in ladder.branches:
        edges = rate_edges(grid.nodes.theta4, grid.nodes.theta5, 2, dphi,
                           ladder.settings.max_step)  # fmt: skip
        for k in ladder.windings:
            cost = np.where(allowed_without(grid.nodes, k), 0.0, np.inf)
            if math.isfinite(reference_minimax(cost, edges, 2)[0]):
                return True
    return False


@pytest.fixture(scope="module")
def too_far(paper_cfg):
    cfg = coarse_cfg(paper_cfg, **{"pipe.distance": 9.0})
    return cfg, search_fixes(cfg)


def test_search_feasible_agrees_with_the_reference_on_a_scan(paper_cfg):
    cfg = coarse_cfg(paper_cfg)
    window = search_window(cfg, "pipe.distance")
    assert window is not None
    results = []
    for value in np.linspace(window[0] - 0.1, window[1] + 0.1, 7):
        changed = cfg.replace(**{"pipe.distance": float(value)})
        results.append(search_feasible(changed))
        assert results[-1] == _reference_feasible(changed), value
    assert any(results) and not all(results)


def test_the_small_arms_distance_fix_is_where_the_reference_changes(too_far):
    cfg, fixes = too_far
    fix = fixes[0]
    assert fix.field == "pipe.distance" and fix.fine_edge and fix.nearest is not None
    (r,) = [r for r in fix.ranges if r.high == fix.nearest]
    assert r.above is not None and r.above - r.high <= TOLERANCE * _width(fix)
    assert _reference_feasible(cfg.replace(**{"pipe.distance": fix.nearest}))
    assert not _reference_feasible(cfg.replace(**{"pipe.distance": r.above}))
    # The other settings cannot bring a pipe 9 m away into reach.
    assert all(f.nearest is None for f in fixes[1:])


def test_search_feasible_tries_every_candidate(paper_cfg):
    """Starting at -3 rad, the first (branch, winding) has a rung without nodes; others work."""
    cfg = coarse_cfg(paper_cfg, **{"weld.start_angle": -3.0})
    ladder = build_ladder(cfg, seam_from_config(cfg))
    first = ladder.branches[0].allowed(ladder.windings[0])
    assert not first.any(axis=1).all()
    assert search_feasible(cfg) and _reference_feasible(cfg)
