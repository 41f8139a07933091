"""The diagnosis of a refused weld: where, what binds, and what to change, with numbers.

Each case is refused by the planner for one reason; the diagnosis must name the seam
interval (checked against the closed-form limit of joint 6 on the wrist circle), the
binding constraint, and a range of a setting that works (checked by planning inside it,
and by the planner refusing just outside it).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.config.job_config import Config
from pipeweld.exceptions import InfeasiblePath
from pipeweld.planning.binding import RungCounts, binding_constraint
from pipeweld.planning.diagnosis import Diagnosis, diagnose
from pipeweld.planning.planner import plan_weld_path
from pipeweld.planning.requirements.requirement_set import NODE_CONSTRAINTS

pytestmark = pytest.mark.slow


def _refused(cfg: Config) -> InfeasiblePath:
    with pytest.raises(InfeasiblePath) as info:
        plan_weld_path(cfg)
    return info.value


def _diagnosis(cfg: Config) -> tuple[Config, Diagnosis]:
    return cfg, diagnose(cfg, _refused(cfg))


def _fix(d: Diagnosis, field: str):
    (fix,) = [f for f in d.fixes if f.field == field]
    return fix


def _wrist(cfg: Config) -> float:
    return cfg.seam_radius + cfg.robot.lengths[4]


@pytest.fixture(scope="module")
def too_far(paper_cfg):
    return _diagnosis(paper_cfg.replace(**{"pipe.distance": 9.0}))


@pytest.fixture(scope="module")
def too_low(paper_cfg):
    return _diagnosis(paper_cfg.replace(**{"pipe.centre_height": 1.0}))


@pytest.fixture(scope="module")
def column_close(paper_cfg):
    return _diagnosis(paper_cfg.replace(**{"construction.column": "in_plane",
                                           "pipe.distance": 2.8}))


@pytest.fixture(scope="module")
def slow_joints(paper_cfg):
    return _diagnosis(paper_cfg.replace(**{"planner.max_joint_rate": 0.3}))


# --------------------------------------------------------------------------- out of reach
def test_too_far_names_reach_over_the_closed_form_interval(too_far):
    cfg, d = too_far
    assert d.kind == "no feasible pose"
    assert all(iv.binding == ("reach",) for iv in d.intervals)
    # |joint 6 - joint 2| = reach on the wrist circle: cos phi* = (r^2 - d^2 - w^2) / (2 d w)
    reach, dist, w = sum(cfg.robot.lengths[:4]), cfg.pipe.distance, _wrist(cfg)
    edge = math.acos((reach**2 - dist**2 - w**2) / (2.0 * dist * w))
    first, last = d.intervals[0], d.intervals[-1]
    assert first.phi_from == 0.0 and first.last_ok is None
    step = math.radians(0.05)  # the evaluation's spacing
    assert first.phi_to <= edge <= first.next_ok + 1e-12
    np.testing.assert_allclose(first.phi_to, edge, atol=step)
    np.testing.assert_allclose(last.phi_from, 2.0 * math.pi - edge, atol=step)
    assert last.next_ok is None and last.phi_to == pytest.approx(2.0 * math.pi, abs=1e-12)


def test_too_far_distance_range_plans_inside_and_is_refused_just_outside(too_far):
    cfg, d = too_far
    fix = _fix(d, "pipe.distance")
    assert d.best_fix is fix and fix.fine_edge
    top = max(fix.ranges, key=lambda r: r.high)
    assert fix.nearest == top.high < cfg.pipe.distance
    assert top.above is not None and 0.0 < top.above - top.high <= 0.02
    path = plan_weld_path(cfg.replace(**{"pipe.distance": fix.nearest}))
    assert path.feasible and path.max_tip_error <= 1e-9
    with pytest.raises(InfeasiblePath):
        plan_weld_path(cfg.replace(**{"pipe.distance": top.above}))
    # Reach does not depend on the pipe's height or the start: no change of them works.
    assert _fix(d, "pipe.centre_height").ranges == ()
    assert _fix(d, "weld.start_angle").ranges == ()


# --------------------------------------------------------------------------- floor
def test_too_low_names_the_floor_over_the_closed_form_interval(too_low):
    cfg, d = too_low
    (iv,) = d.intervals
    assert iv.binding == ("floor",)
    # Joint 6 below the floor margin: h + w sin(phi) - width / 2 < floor_margin.
    s = (cfg.planner.floor_margin + 0.5 * cfg.robot.width - cfg.pipe.centre_height) / _wrist(cfg)
    lo, hi = math.pi - math.asin(s), 2.0 * math.pi + math.asin(s)
    np.testing.assert_allclose([iv.phi_from, iv.phi_to], [lo, hi], atol=math.radians(0.05))
    assert all("floor" in p.failed for p in d.closest)


def test_too_low_height_range_starts_at_the_pre_check_limit_and_plans(too_low):
    cfg, d = too_low
    fix = _fix(d, "pipe.centre_height")
    assert d.best_fix is fix
    limit = _wrist(cfg) + 0.5 * cfg.robot.width + cfg.planner.floor_margin  # check_geometry's
    (r,) = fix.ranges
    np.testing.assert_allclose(r.low, limit, rtol=1e-8)
    assert r.high == pytest.approx(cfg.robot.plinth_travel[1], rel=1e-8)
    assert fix.nearest == r.low
    path = plan_weld_path(cfg.replace(**{"pipe.centre_height": fix.nearest}))
    assert float(path.floor_clearance.min()) >= cfg.planner.floor_margin - 1e-12


# --------------------------------------------------------------------------- column
def test_column_in_plane_binds_and_the_distance_range_starts_at_check_geometry(column_close):
    cfg, d = column_close
    (iv,) = d.intervals
    assert iv.binding == ("bodies",) and iv.pair == "column and link6"
    # Joint 6 within plinth_margin + width of the column axis: d + w cos(phi) < that.
    need = cfg.planner.plinth_margin + cfg.robot.width
    half = math.acos((need - cfg.pipe.distance) / _wrist(cfg))
    np.testing.assert_allclose([iv.phi_from, iv.phi_to], [half, 2.0 * math.pi - half],
                               atol=math.radians(0.05))
    fix = _fix(d, "pipe.distance")
    assert d.best_fix is fix
    with pytest.raises(InfeasiblePath) as info:
        plan_weld_path(cfg)
    assert info.value.valid == f"pipe.distance >= {_wrist(cfg) + need:.4g} m"
    low = min(r.low for r in fix.ranges)
    np.testing.assert_allclose(low, _wrist(cfg) + need, rtol=1e-8)
    path = plan_weld_path(cfg.replace(**{"pipe.distance": fix.nearest}))
    assert float(path.plinth_clearance.min()) >= cfg.planner.plinth_margin - 1e-12


# --------------------------------------------------------------------------- joint rate
def test_small_joint_rate_binds_with_the_rate_needed(slow_joints):
    from pipeweld.geometry.seam import seam_from_config
    from pipeweld.planning.search import build_ladder, candidates

    cfg, d = slow_joints
    assert d.kind == "no continuous path"
    (iv,) = d.intervals
    assert iv.binding == ("joint rate",)
    c = d.continuity
    assert c is not None and c.rate_binds and c.needed_rate is not None
    assert c.phi_reached < c.phi_died and iv.phi_to == c.phi_died
    seam = seam_from_config(cfg)

    def grid_path(rate: float) -> bool:
        ladder = build_ladder(cfg.replace(**{"planner.max_joint_rate": rate}), seam)
        return any(cand.feasible for cand in candidates(ladder))

    # Independently, through the planner's own search: a path just above, none below.
    assert grid_path(c.needed_rate * 1.002)
    assert not grid_path(c.needed_rate * 0.99)
    # The poses at the rung where the paths die are feasible: continuity, not a pose, fails.
    assert d.closest and all(p.failed == () for p in d.closest)


# --------------------------------------------------------------------------- the parts
def test_closest_poses_are_chains_of_the_link_lengths(too_far):
    cfg, d = too_far
    assert 1 <= len(d.closest) <= 4
    for p in d.closest:
        steps = np.hypot(*np.diff(p.joints_in_world, axis=0).T)
        np.testing.assert_allclose(steps, cfg.robot.lengths, rtol=1e-12)
        np.testing.assert_allclose(p.joints_in_world[0], [0.0, cfg.pipe.centre_height])
    shortfalls = [p.shortfall for p in d.closest]
    assert shortfalls == sorted(shortfalls) and shortfalls[0] > 0.0


def test_binding_constraint_single_and_pair():
    phi = np.zeros(3)
    zero = {k: np.zeros(3, dtype=np.int64) for k in NODE_CONSTRAINTS}
    pairs = {f"{a}+{b}": np.zeros(3, dtype=np.int64)
             for i, a in enumerate(NODE_CONSTRAINTS) for b in NODE_CONSTRAINTS[i + 1:]}
    rungs = np.array([1, 2])
    single = dict(zero, pipe=np.array([0, 4, 1]), floor=np.array([9, 0, 2]))
    counts = RungCounts(phi, np.zeros(3, dtype=np.int64), {**single, **pairs})
    assert binding_constraint(counts, rungs)[0] == ("pipe",)  # 5 given back against 2
    both = dict(pairs, **{"floor+bodies": np.array([0, 3, 0])})
    counts = RungCounts(phi, np.zeros(3, dtype=np.int64), {**zero, **both})
    binding, given = binding_constraint(counts, rungs)
    assert binding == ("floor", "bodies") and given["floor+bodies"] == 3
    counts = RungCounts(phi, np.zeros(3, dtype=np.int64), {**zero, **pairs})
    assert binding_constraint(counts, rungs)[0] == ()
