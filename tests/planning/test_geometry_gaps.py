"""The pre-check's seam gaps against the closed-form geometry of the wrist circle.

Joint 6 lies at ``centre + w (cos phi, sin phi)``, ``w = R + standoff + L6``, and joint 2 at
``(0, h)``, ``h`` the pipe centre's height, ``d`` its distance. So

* reach: ``|p6 - j2|^2 = d^2 + w^2 + 2 d w cos phi`` exceeds ``(L2+..+L5)^2`` where
  ``cos phi > (reach^2 - d^2 - w^2) / (2 d w)`` (and is below the inner limit likewise);
* floor: ``h + w sin phi - width / 2 < floor_margin``;
* bodies (in-plane column): ``d + w cos phi < plinth_margin + width``;
* pipe: ``d - R < clearance_margin`` everywhere or nowhere.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.seam import seam_angles, seam_from_config
from pipeweld.planning.geometry_gaps import SPACING, geometry_gaps, pose_free_shortfall
from pipeweld.planning.path_checks import check_geometry

TWO_PI = 2.0 * math.pi


def _wrist(cfg) -> float:
    return cfg.pipe.radius + cfg.weld.standoff + cfg.robot.lengths[4]


def _fails(cfg, constraint: str, phi: float) -> bool:
    """The closed form of each condition at seam angle ``phi``."""
    d, h, w = cfg.pipe.distance, cfg.pipe.centre_height, _wrist(cfg)
    pl = cfg.planner
    if constraint == "reach":
        reach = sum(cfg.robot.lengths[:4])
        inner = 2.0 * max(cfg.robot.lengths[:4]) - reach
        dist = math.sqrt(d * d + w * w + 2.0 * d * w * math.cos(phi))
        return dist > reach or dist < inner
    if constraint == "floor":
        return h + w * math.sin(phi) - 0.5 * cfg.robot.width < pl.floor_margin
    if constraint == "bodies":
        return d + w * math.cos(phi) < pl.plinth_margin + cfg.robot.width
    return d - cfg.pipe.radius < pl.clearance_margin


def _check_gap_edges(cfg, gap) -> None:
    """A gap's samples fail and its neighbours pass, one evaluation step apart."""
    assert _fails(cfg, gap.constraint, gap.phi_from) and _fails(cfg, gap.constraint, gap.phi_to)
    for ok, end in ((gap.last_ok, gap.phi_from), (gap.next_ok, gap.phi_to)):
        if ok is not None:
            assert not _fails(cfg, gap.constraint, ok)
            assert 0.999 * SPACING < abs(ok - end) <= SPACING * (1.0 + 1e-9)


def _gaps(cfg):
    return geometry_gaps(cfg, seam_from_config(cfg))


def test_the_paper_weld_has_no_gap(paper_cfg):
    assert _gaps(paper_cfg) == []


def test_too_far_leaves_two_reach_gaps_about_phi_zero(paper_cfg):
    cfg = paper_cfg.replace(**{"pipe.distance": 9.0})
    d, w, reach = 9.0, _wrist(cfg), sum(cfg.robot.lengths[:4])
    edge = math.acos((reach**2 - d**2 - w**2) / (2.0 * d * w))
    first, last = _gaps(cfg)
    assert (first.constraint, last.constraint) == ("reach", "reach")
    assert first.phi_from == 0.0 and first.last_ok is None
    assert first.phi_to < edge < first.next_ok
    assert last.phi_from > TWO_PI - edge > last.last_ok
    assert last.phi_to == TWO_PI and last.next_ok is None
    assert first.pair is None and last.pair is None
    for gap in (first, last):
        _check_gap_edges(cfg, gap)


def test_folding_inside_the_inner_limit_is_a_reach_gap(paper_cfg):
    cfg = paper_cfg.replace(**{"robot.link_lengths": [5.0, 0.5, 0.5, 0.5, 1.0]})
    d, w = cfg.pipe.distance, _wrist(cfg)
    inner = 2.0 * 5.0 - 6.5
    edge = math.acos((inner**2 - d**2 - w**2) / (2.0 * d * w))
    (gap,) = _gaps(cfg)
    assert gap.constraint == "reach"
    assert gap.last_ok < edge < gap.phi_from
    assert gap.phi_to < TWO_PI - edge < gap.next_ok
    _check_gap_edges(cfg, gap)


def test_a_low_pipe_puts_the_wrist_circle_under_the_floor_margin(paper_cfg):
    cfg = paper_cfg.replace(**{"pipe.centre_height": 2.0})
    w, pl = _wrist(cfg), cfg.planner
    s = (pl.floor_margin + 0.5 * cfg.robot.width - 2.0) / w  # sin phi below this fails
    lo, hi = math.pi - math.asin(s), TWO_PI + math.asin(s)
    (gap,) = _gaps(cfg)
    assert gap.constraint == "floor"
    assert gap.last_ok < lo < gap.phi_from
    assert gap.phi_to < hi < gap.next_ok
    _check_gap_edges(cfg, gap)
    # Symmetric about the bottom of the pipe, to the evaluation's spacing.
    assert 0.5 * (gap.phi_from + gap.phi_to) == pytest.approx(1.5 * math.pi, abs=SPACING)


@pytest.mark.parametrize("overlap", [0.0, 1.0])
def test_a_seam_starting_under_the_floor_margin_has_gaps_at_both_ends(paper_cfg, overlap):
    start = 4.5  # inside the floor gap (3.90, 5.52) of a pipe at 2 m
    cfg = paper_cfg.replace(**{"pipe.centre_height": 2.0, "weld.start_angle": start,
                               "weld.overlap": overlap})  # fmt: skip
    w, pl = _wrist(cfg), cfg.planner
    s = (pl.floor_margin + 0.5 * cfg.robot.width - 2.0) / w
    lo, hi = math.pi - math.asin(s), TWO_PI + math.asin(s)
    first, last = _gaps(cfg)
    assert first.phi_from == start and first.last_ok is None
    assert first.phi_to < hi < first.next_ok
    assert last.last_ok < lo + TWO_PI < last.phi_from
    assert last.phi_to == start + TWO_PI + overlap and last.next_ok is None
    for gap in (first, last):
        assert gap.constraint == "floor"
        _check_gap_edges(cfg, gap)


def test_an_in_plane_column_cuts_link_6_near_phi_pi(paper_cfg):
    changes = {"construction.column": "in_plane", "pipe.distance": 2.8}
    cfg = paper_cfg.replace(**changes)
    w, pl = _wrist(cfg), cfg.planner
    half = math.acos((2.8 - pl.plinth_margin - cfg.robot.width) / w)
    (gap,) = _gaps(cfg)
    assert (gap.constraint, gap.pair) == ("bodies", "column and link6")
    assert gap.last_ok < math.pi - half < gap.phi_from
    assert gap.phi_to < math.pi + half < gap.next_ok
    _check_gap_edges(cfg, gap)
    # A column behind the links is no obstacle to them.
    assert _gaps(cfg.replace(**{"construction.column": "behind"})) == []


def test_joint_2_within_the_margin_of_the_pipe_fails_the_whole_seam(paper_cfg):
    cfg = paper_cfg.replace(**{"pipe.distance": 0.52})
    (gap,) = _gaps(cfg)
    assert gap.constraint == "pipe"
    assert (gap.phi_from, gap.phi_to, gap.last_ok, gap.next_ok) == (0.0, TWO_PI, None, None)


def test_gaps_of_several_conditions_come_in_weld_order(paper_cfg):
    for direction, sign in (("ccw", 1.0), ("cw", -1.0)):
        cfg = paper_cfg.replace(**{"pipe.distance": 9.0, "pipe.centre_height": 2.0,
                                   "weld.direction": direction})  # fmt: skip
        gaps = _gaps(cfg)
        kinds = [g.constraint for g in gaps]
        assert kinds == ["reach", "floor", "reach"]
        starts = [sign * g.phi_from for g in gaps]
        assert starts == sorted(starts) and starts[0] == 0.0
        for gap in gaps:
            assert sign * (gap.phi_to - gap.phi_from) >= 0.0
            _check_gap_edges(cfg, gap)


@pytest.mark.parametrize(
    "changes",
    [
        {},
        {"pipe.distance": 9.0},
        {"pipe.centre_height": 2.0},
        {"construction.column": "in_plane", "pipe.distance": 2.8},
        {"pipe.distance": 0.52},
        {"robot.link_lengths": [5.0, 0.5, 0.5, 0.5, 1.0]},
    ],
)
def test_gaps_exist_exactly_when_the_pre_check_refuses(paper_cfg, changes):
    cfg = paper_cfg.replace(**changes)
    seam = seam_from_config(cfg)
    gaps = geometry_gaps(cfg, seam)
    try:
        check_geometry(cfg, seam, seam_angles(seam, SPACING))
    except InfeasiblePath as refusal:
        assert gaps
        # The pre-check names a failing seam angle (the first for reach, the worst for the
        # column and the floor): it lies in a gap.
        assert any(
            min(g.phi_from, g.phi_to) <= refusal.phi <= max(g.phi_from, g.phi_to) for g in gaps
        )
    else:
        assert gaps == []


def test_pose_free_shortfall_by_hand(paper_cfg):
    w = _wrist(paper_cfg)
    low = paper_cfg.replace(**{"pipe.centre_height": 2.0})
    want = low.planner.floor_margin - (2.0 - w - 0.5 * low.robot.width)
    got = pose_free_shortfall(low, seam_from_config(low), 1.5 * math.pi, "floor")
    assert got == pytest.approx(want, rel=1e-12)
    assert pose_free_shortfall(low, seam_from_config(low), 0.5 * math.pi, "floor") == 0.0
    column = paper_cfg.replace(**{"construction.column": "in_plane", "pipe.distance": 2.8})
    want = column.planner.plinth_margin + column.robot.width - (2.8 - w)
    got = pose_free_shortfall(column, seam_from_config(column), math.pi, "bodies")
    assert got == pytest.approx(want, rel=1e-12)
    assert pose_free_shortfall(column, seam_from_config(column), 0.0, "bodies") == 0.0
    near = paper_cfg.replace(**{"pipe.distance": 0.52})
    want = near.planner.clearance_margin - (0.52 - near.pipe.radius)
    got = pose_free_shortfall(near, seam_from_config(near), 1.0, "pipe")
    assert got == pytest.approx(want, rel=1e-9)
    far = paper_cfg.replace(**{"pipe.distance": 9.0})
    assert pose_free_shortfall(far, seam_from_config(far), 0.0, "reach") == 0.0


def test_the_evaluation_grid_is_the_seam_at_spacing(paper_cfg):
    """Gap ends lie on the samples seam_angles(seam, SPACING) (so they can be cited)."""
    cfg = paper_cfg.replace(**{"pipe.centre_height": 2.0})
    seam = seam_from_config(cfg)
    phi = seam_angles(seam, SPACING)
    (gap,) = geometry_gaps(cfg, seam)
    for value in (gap.phi_from, gap.phi_to, gap.last_ok, gap.next_ok):
        assert np.min(np.abs(phi - value)) == 0.0
