"""The cycle's phases (pipeweld.cycle.plan): order, joins, limits, and TOPP-RA against
closed-form and conservative trapezoids."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.cycle.plan import (
    PHASES,
    TOPPRA_PHASES,
    check_cycle_config,
    lift_must_keep,
    plan_cycle,
)
from pipeweld.exceptions import ConfigError
from pipeweld.geometry.kinematics import tip_pose
from pipeweld.motion.time_law import time_law_from_config


@pytest.fixture(scope="module")
def cycle(paper_cfg, paper_plan, paper_robot):
    law = time_law_from_config(paper_cfg)
    return plan_cycle(paper_cfg, paper_plan.joint_path, law, paper_robot.model)


def test_the_phases_follow_each_other_in_cycle_order(cycle, paper_cfg):
    assert cycle.names == PHASES  # no zero dwell in the paper's config
    for a, b in zip(cycle.phases, cycle.phases[1:], strict=False):
        assert b.start == a.end
    np.testing.assert_allclose(cycle.phase("weld").motion.duration,
                               time_law_from_config(paper_cfg).duration, rtol=0, atol=0)
    s = cycle.states(np.array([0.0, cycle.duration]))
    np.testing.assert_allclose(s.q[0], s.q[1], rtol=0, atol=1e-12)  # back to the park pose
    # the default park (cycle.park: []): the torch park_lift off the seam start, radial
    jp = cycle.weld_path
    tip = tip_pose(s.q[:1], paper_cfg.robot.lengths)[0]
    radial = np.array([math.cos(jp.phi_start), math.sin(jp.phi_start)])
    want = jp.seam.centre_in_world + (jp.seam.radius + paper_cfg.cycle.park_lift) * radial
    np.testing.assert_allclose(tip[:2], want, rtol=0, atol=1e-9)
    np.testing.assert_allclose(s.q[0], [3.45, 1.82, -2.31, 0.04, 0.23, 3.35], atol=0.006)


def test_the_joins_are_continuous_at_rest_by_finite_differences(cycle):
    h = 1e-4
    for phase in cycle.phases[1:]:
        t = phase.start + h * np.arange(-2, 3)
        s = cycle.states(t)
        assert s.phase[1] < s.phase[2] == s.phase[3]  # the join belongs to the later phase
        jump = np.abs(s.q[3] - s.q[1])
        assert jump.max() <= 1e-6, phase.name  # O(h^2 ddq): no step in the position
        np.testing.assert_allclose(s.dq[2], 0.0, atol=1e-9)  # at rest at every join
        fd = (s.q[2:] - s.q[:-2]) / (2.0 * h)  # velocity from the positions on either side
        assert np.abs(fd).max() <= 1e-3, phase.name
        # continuous acceleration: zero at the join, O(jerk h) beside it on both sides
        np.testing.assert_allclose(s.ddq[2], 0.0, atol=1e-9)
        assert np.abs(s.ddq).max() <= 0.02, phase.name
        fd2 = (s.dq[2:] - s.dq[:-2]) / (2.0 * h)
        assert np.abs(fd2).max() <= 0.02, phase.name


def test_a_dwell_of_zero_is_left_out(paper_cfg, paper_plan, paper_robot):
    cfg = paper_cfg.replace(**{"cycle.pre_flow": 0.0, "cycle.park_dwell": 0.0})
    plan = plan_cycle(cfg, paper_plan.joint_path, time_law_from_config(cfg), paper_robot.model)
    assert plan.names == tuple(n for n in PHASES if n not in ("pre_flow", "park"))


@pytest.mark.parametrize("name", TOPPRA_PHASES)
def test_toppra_moves_keep_the_limits_on_a_dense_sampling(cycle, paper_cfg, name):
    move = cycle.phase(name).motion
    c = paper_cfg.cycle
    s = move.states(np.linspace(0.0, move.duration, 20001))
    assert (np.abs(s.dq).max(axis=0) <= 1.005 * np.array(c.velocity_limits)).all()
    assert (np.abs(s.ddq).max(axis=0) <= 1.005 * np.array(c.acceleration_limits)).all()


def _trapezoid_time(distance: float, speed: float, accel: float) -> float:
    """Rest-to-rest time of a trapezoid (or triangle) over ``distance``."""
    if distance * accel <= speed**2:
        return 2.0 * math.sqrt(distance / accel)
    return distance / speed + speed / accel


def test_the_approach_takes_the_synchronised_trapezoids_time(cycle, paper_cfg, paper_robot):
    """A straight joint line: time-optimal = the slowest joint's own trapezoid (closed form)."""
    cfg = paper_cfg.replace(**{"cycle.park": [3.45, 1.82, -2.31, 0.04, 0.23, 3.35]})
    c = cfg.cycle
    cycle = plan_cycle(cfg, cycle.weld_path, cycle.time_law, paper_robot.model)
    move = cycle.phase("approach").motion
    dist = np.abs(move.waypoints[1] - move.waypoints[0])
    times = [_trapezoid_time(d, v, a) for d, v, a in
             zip(dist, c.velocity_limits, c.acceleration_limits, strict=True) if d > 0]
    # + the acceleration ramps, which add cycle.ramp_time (and tighten the limits a little)
    assert max(times) <= move.duration <= 1.2 * (max(times) + c.ramp_time)
    bang = plan_cycle(cfg.replace(**{"cycle.ramp_time": 0.0}), cycle.weld_path,
                      cycle.time_law, None).phase("approach").motion
    np.testing.assert_allclose(bang.duration, max(times), rtol=0.02)


def test_the_unwind_is_faster_than_a_conservative_trapezoid(cycle, paper_cfg):
    """The baseline: a trapezoid in the joint-space arc length s at the smallest limits of
    the moving joints (so no joint exceeds its speed: |dq_j/ds| <= 1), as a controller
    without TOPP-RA would time the move; TOPP-RA uses each joint's own limits."""
    c = paper_cfg.cycle
    move = cycle.phase("unwind").motion
    s = move.states(np.linspace(0.0, move.duration, 20001))
    length = float(np.sum(np.linalg.norm(np.diff(s.q, axis=0), axis=1)))
    baseline = _trapezoid_time(length, min(c.velocity_limits[1:]), min(c.acceleration_limits[1:]))
    assert move.duration < 0.9 * baseline, (move.duration, baseline)


def test_limits_beyond_the_urdf_and_a_park_beyond_the_joints_are_refused(paper_cfg):
    bad = {"cycle.velocity_limits": [0.05, 2.0, 0.5, 0.5, 0.5, 0.5]}
    with pytest.raises(ConfigError, match=r"cycle\.velocity_limits\[1\]"):
        check_cycle_config(paper_cfg.replace(**bad))
    with pytest.raises(ConfigError, match=r"cycle\.park\[3\]"):
        check_cycle_config(paper_cfg.replace(**{"cycle.park": [3.45, 0, 0, 20.0, 0, 0]}))
    with pytest.raises(ConfigError, match=r"cycle\.park\[0\]"):
        check_cycle_config(paper_cfg.replace(**{"cycle.park": [11.0, 0, 0, 0, 0, 0]}))
    with pytest.raises(ConfigError, match=r"cycle\.park_lift"):
        check_cycle_config(paper_cfg.replace(**{"cycle.park_lift": 0.02}))  # below the lift


def test_the_default_approach_comes_down_the_seam_normal(cycle, paper_cfg):
    move = cycle.phase("approach").motion
    s = move.states(np.linspace(0.0, move.duration, 2001))
    jp = cycle.weld_path
    rel = tip_pose(s.q, paper_cfg.robot.lengths)[:, :2] - jp.seam.centre_in_world
    radial = np.array([math.cos(jp.phi_start), math.sin(jp.phi_start)])
    across = rel @ np.array([-radial[1], radial[0]])
    np.testing.assert_allclose(across, 0.0, atol=1e-4)  # a spline through lifted poses
    off = rel @ radial - jp.seam.radius
    assert off[0] == pytest.approx(paper_cfg.cycle.park_lift, abs=1e-9)
    assert off[-1] == pytest.approx(paper_cfg.cycle.lift, abs=1e-9)


def test_a_clockwise_weld_has_a_clear_cycle_too(paper_cfg, paper_robot):
    from pipeweld.cycle.clearance_check import check_cycle
    from pipeweld.planning.planner import plan_weld_path

    cfg = paper_cfg.replace(**{"weld.direction": "cw"})
    path = plan_weld_path(cfg)
    plan = plan_cycle(cfg, path.joint_path, time_law_from_config(cfg), paper_robot.model)
    clear = check_cycle(plan, cfg)  # raises CycleCollision otherwise
    assert [c.name for c in clear] == list(PHASES)
    assert min(c.pipe for c in clear) >= cfg.planner.clearance_margin


def test_only_a_path_whose_least_norm_lift_breaks_a_margin_keeps(example_plans, paper_cfg,
                                                                  paper_plan):
    cfg, plans = example_plans
    assert not lift_must_keep(paper_cfg, paper_plan.joint_path)  # the paper's lifts unchanged
    assert lift_must_keep(cfg, plans[0].path.joint_path)
