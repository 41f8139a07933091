import numpy as np
import pytest

from pipeweld.dynamics.rigid_body import gravity_torques, rnea_effort
from pipeweld.exceptions import InfeasiblePath
from pipeweld.motion.repositioning import JointLimits, path_parameter, time_optimal_move

TOL = 1.02  # the limits hold at TOPP-RA's grid points; between them within 2 %


def _dense(move, n=4001):
    return move.states(np.linspace(0.0, move.duration, n))


def test_one_joint_takes_the_closed_form_trapezoid_time():
    way = np.zeros((2, 6))
    way[1, 2] = 2.0  # 2 rad at 1 rad/s, 2 rad/s^2: 1 s + 2 x 0.5 s ramps... = 2.5 s
    limits = JointLimits(velocity=np.ones(6), acceleration=np.full(6, 2.0))
    move = time_optimal_move(way, limits, gridpoints=400)
    assert move.duration == pytest.approx(2.5, rel=0.01)
    s = _dense(move)
    np.testing.assert_allclose(s.q[[0, -1]], way, rtol=0, atol=1e-9)
    np.testing.assert_allclose(s.dq[[0, -1]], 0.0, rtol=0, atol=1e-9)
    assert np.abs(s.dq[:, 2]).max() == pytest.approx(1.0, rel=0.02)  # cruises at the limit
    np.testing.assert_allclose(np.delete(s.q, 2, axis=1), 0.0, rtol=0, atol=1e-12)


def test_limits_hold_densely_and_one_is_active_everywhere():
    rng = np.random.default_rng(16)
    way = np.cumsum(rng.normal(scale=0.8, size=(4, 6)), axis=0)
    limits = JointLimits(velocity=rng.uniform(0.5, 2.0, 6), acceleration=rng.uniform(1.0, 4.0, 6))
    move = time_optimal_move(way, limits)
    s = _dense(move)
    vel = np.abs(s.dq) / limits.velocity
    acc = np.abs(s.ddq) / limits.acceleration
    assert vel.max() <= TOL and acc.max() <= TOL
    active = np.maximum(vel.max(axis=1), acc.max(axis=1))
    assert np.median(active) > 0.95  # time-optimal: some limit is (nearly) active
    h = 1e-6  # dq is the derivative of q (toppra's analytic evaluation)
    t = np.linspace(0.1, move.duration - 0.1, 7)
    dq_fd = (move.states(t + h).q - move.states(t - h).q) / (2 * h)
    np.testing.assert_allclose(move.states(t).dq, dq_fd, rtol=0, atol=1e-5)
    for k, point in enumerate(way):  # the path passes through every waypoint
        assert np.min(np.linalg.norm(s.q - point, axis=1)) < 2e-3, k
    before_after = move.states([-1.0, move.duration + 1.0])
    np.testing.assert_array_equal(before_after.q, way[[0, -1]])
    np.testing.assert_array_equal(before_after.dq, 0.0)


def test_effort_limits_slow_the_move_and_hold(paper_robot):
    model = paper_robot.model
    start = np.array([3.45, -0.3, 0.4, 0.3, 0.2, 0.1])
    end = np.array([3.2, 0.5, -0.2, 0.6, -0.3, 0.4])
    way = np.array([start, end])
    line = start + np.linspace(0.0, 1.0, 201)[:, None] * (end - start)
    gravity = np.abs(gravity_torques(model, line)).max(axis=0)
    effort = np.maximum(1.3 * gravity, 1.0)
    fast = JointLimits(velocity=np.full(6, 2.0), acceleration=np.full(6, 50.0))
    limited = JointLimits(velocity=fast.velocity, acceleration=fast.acceleration, effort=effort)
    free = time_optimal_move(way, fast)
    slow = time_optimal_move(way, limited, model)
    assert slow.duration > 1.2 * free.duration
    s = _dense(slow)
    tau = rnea_effort(model, s.q, s.dq, s.ddq)  # independent: rnea on the dense samples
    assert (np.abs(tau) <= TOL * effort + 1e-6).all()
    assert (np.abs(tau) / effort).max() > 0.95  # the effort limit is what binds
    with pytest.raises(InfeasiblePath, match="repositioning"):
        time_optimal_move(way, JointLimits(velocity=fast.velocity, acceleration=fast.acceleration,
                                           effort=0.5 * np.maximum(gravity, 1e-3)), model)


def test_bad_waypoints_and_limits_are_refused():
    with pytest.raises(ValueError, match="equal"):
        path_parameter(np.zeros((2, 6)))
    with pytest.raises(ValueError, match="velocity"):
        JointLimits(velocity=np.array([1.0, 0.0]), acceleration=np.ones(2))
    with pytest.raises(ValueError, match="effort"):
        JointLimits(velocity=np.ones(2), acceleration=np.ones(2), effort=np.array([1.0, np.nan]))


def test_the_unwind_goes_back_along_the_weld_path(paper_cfg, paper_plan, paper_robot):
    from pipeweld.geometry.kinematics import forward_kinematics
    from pipeweld.motion.repositioning import time_optimal_path_move

    jp = paper_plan.joint_path
    limits = JointLimits(velocity=np.array([0.1, *[0.5] * 5]), acceleration=np.full(6, 1.0),
                         effort=np.array([5000.0, *[2000.0] * 5]))
    move = time_optimal_path_move(jp, jp.phi_end, jp.phi_start, limits, paper_robot.model)
    ends = jp.evaluate(np.array([jp.phi_end, jp.phi_start])).q
    s = _dense(move)
    np.testing.assert_allclose(s.q[[0, -1]], ends, rtol=0, atol=1e-9)
    np.testing.assert_allclose(s.dq[[0, -1]], 0.0, rtol=0, atol=1e-9)
    assert (np.abs(s.dq) <= TOL * limits.velocity).all()
    assert (np.abs(s.ddq) <= TOL * limits.acceleration).all()
    # on the seam all the way back: the tip at the standoff (by forward kinematics)
    tip = forward_kinematics(s.q, paper_cfg.robot.lengths).tip_position_in_world
    centre = np.array([paper_cfg.pipe.distance, paper_cfg.pipe.centre_height])
    radius = np.linalg.norm(tip - centre, axis=1)
    np.testing.assert_allclose(radius, paper_cfg.seam_radius, rtol=0, atol=1e-6)
    weld_time = paper_cfg.seam_radius * (jp.phi_end - jp.phi_start) / paper_cfg.weld.travel_speed
    assert move.duration < 0.2 * weld_time  # joint 3 turns back ~260 deg at 0.5 rad/s
    assert move.duration > np.abs(ends[1] - ends[0]).max() / 0.5  # no faster than the limit
    with pytest.raises(ValueError, match="phi_to"):
        time_optimal_path_move(jp, 1.0, 1.0, limits)


def test_the_ramped_move_starts_and_ends_with_zero_acceleration_continuously():
    rng = np.random.default_rng(7)
    way = np.cumsum(rng.normal(scale=0.5, size=(3, 6)), axis=0)
    limits = JointLimits(velocity=np.full(6, 0.8), acceleration=np.full(6, 1.5))
    bang = time_optimal_move(way, limits)
    ramped = time_optimal_move(way, limits, ramp=0.4)
    assert ramped.ramp == 0.4 and ramped.duration >= bang.duration + 0.4 - 1e-12
    t = np.linspace(0.0, ramped.duration, 40001)
    s = ramped.states(t)
    np.testing.assert_allclose(s.q[[0, -1]], way[[0, -1]], rtol=0, atol=1e-9)
    np.testing.assert_allclose(s.ddq[[0, -1]], 0.0, rtol=0, atol=1e-12)
    assert np.abs(s.ddq[:40]).max() < 0.05 * 1.5  # ramps up from 0: no jump at the start
    vel = np.abs(s.dq) / limits.velocity
    acc = np.abs(s.ddq) / limits.acceleration
    assert vel.max() <= 1.005 and acc.max() <= 1.005  # re-timed until the warp keeps them
    dt = t[1] - t[0]
    np.testing.assert_allclose(np.gradient(s.q, dt, axis=0)[1:-1], s.dq[1:-1], atol=1e-4)
    inner = slice(int(0.45 / ramped.duration * t.size), None)  # past the first ramp
    assert np.abs(np.diff(s.ddq[:inner.start], axis=0)).max() < 0.01  # continuous there


def test_a_speed_dependent_effort_limit_holds_and_slows_the_move(paper_robot):
    """A pull-out-like curve: 2x gravity at rest, falling linearly to 0 at 3 rad/s."""
    model = paper_robot.model
    start = np.array([3.45, -0.3, 0.4, 0.3, 0.2, 0.1])
    end = np.array([3.45, 0.5, -0.2, 0.6, -0.3, 0.4])
    way = np.array([start, end])
    line = start + np.linspace(0.0, 1.0, 201)[:, None] * (end - start)
    at_rest = np.maximum(2.0 * np.abs(gravity_torques(model, line)).max(axis=0), 1.0)

    def curve(speed):
        return at_rest * np.clip(1.0 - np.asarray(speed) / 3.0, 0.0, None)

    fast = JointLimits(velocity=np.full(6, 2.5), acceleration=np.full(6, 20.0))
    free = time_optimal_move(way, fast, model)
    curved = JointLimits(velocity=fast.velocity, acceleration=fast.acceleration,
                         effort_at_speed=curve)
    slow = time_optimal_move(way, curved, model)
    s = _dense(slow, 20001)
    tau = np.abs(rnea_effort(model, s.q, s.dq, s.ddq))  # independent: rnea on dense samples
    f = _dense(free, 20001)
    assert (np.abs(rnea_effort(model, f.q, f.dq, f.ddq)) / curve(np.abs(f.dq))).max() > 1.05
    assert (tau <= 1.005 * curve(np.abs(s.dq)) + 1e-9).all()
    assert slow.duration > free.duration
    weak = JointLimits(velocity=fast.velocity, acceleration=fast.acceleration,
                       effort_at_speed=lambda speed: 0.4 * curve(speed))  # below gravity
    with pytest.raises(InfeasiblePath, match="pull-out"):
        time_optimal_move(way, weak, model)
