import math

import numpy as np
import pytest

from pipeweld.dynamics.rigid_body import trajectory_dynamics
from pipeweld.exceptions import ConfigError
from pipeweld.export.controller_samples import (
    ControllerSamples,
    check_sample_count,
    controller_samples,
    tick_times,
)
from pipeweld.motion.trajectory import joint_trajectory
from tests.export.export_support import fast_weld


def test_ticks_are_k_over_rate_and_the_end():
    t = tick_times(2.0, 250.0)
    assert t.size == 2 * 250 + 1 and t[-1] == 2.0
    np.testing.assert_array_equal(t, np.arange(501) / 250.0)
    t = tick_times(2.003, 250.0)  # not a whole number of periods: the end is added
    assert t.size == math.floor(2.003 * 250) + 2 and t[-1] == 2.003
    np.testing.assert_allclose(np.diff(t[:-1]), 0.004, rtol=0, atol=1e-15)
    assert 0.0 < t[-1] - t[-2] < 0.004
    t = tick_times(2.0 - 1e-13, 250.0)  # a sliver short of a tick: moved onto the end
    assert t.size == 501 and t[-1] == 2.0 - 1e-13


def test_samples_are_the_chain_rule_of_the_analytic_path(paper_cfg, paper_robot):
    cfg, motion = fast_weld(paper_cfg)
    s = controller_samples(motion, 250.0, paper_robot.model)
    assert s.t.size == math.floor(motion.duration * 250.0) + 2
    ref = joint_trajectory(motion.joint_path, motion.law, s.t)
    np.testing.assert_array_equal(s.q, ref.q)
    np.testing.assert_array_equal(s.dq, ref.dq)
    # the derivatives agree with central differences of q at the ticks (0.5 m/s: fast)
    h = 1e-5
    plus = joint_trajectory(motion.joint_path, motion.law, s.t[100:110] + h).q
    minus = joint_trajectory(motion.joint_path, motion.law, s.t[100:110] - h).q
    np.testing.assert_allclose(s.dq[100:110], (plus - minus) / (2 * h), rtol=0, atol=1e-6)
    effort = trajectory_dynamics(paper_robot.model, s.q, s.dq, s.ddq).effort
    np.testing.assert_allclose(s.effort, effort, rtol=0, atol=1e-8 * np.abs(effort).max())
    np.testing.assert_array_equal(s.stamp_ns[:3], [0, 4_000_000, 8_000_000])


def test_samples_refuse_non_finite_values_and_too_many_samples():
    t = np.array([0.0, 1.0])
    good = np.zeros((2, 6))
    bad = good.copy()
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match="dq"):
        ControllerSamples(t=t, q=good, dq=bad, ddq=good, effort=good)
    with pytest.raises(ValueError, match="increasing"):
        ControllerSamples(t=t[::-1].copy(), q=good, dq=good, ddq=good, effort=good)
    check_sample_count(636.6, 250.0, 1_000_000, "export.rate")
    with pytest.raises(ConfigError) as info:
        check_sample_count(636.6, 10000.0, 1_000_000, "export.rate")
    assert info.value.field == "export.rate" and "1570.84 Hz" in str(info.value)


def test_a_repositioning_move_resamples_like_the_weld(paper_robot):
    from pipeweld.motion.repositioning import JointLimits, time_optimal_move

    way = np.array([[3.45, -0.3, 0.4, 0.3, 0.2, 0.1], [3.2, 0.5, -0.2, 0.6, -0.3, 0.4]])
    move = time_optimal_move(way, JointLimits(np.full(6, 1.0), np.full(6, 2.0)))
    s = controller_samples(move, 250.0, paper_robot.model)
    assert s.t.size == math.floor(move.duration * 250.0) + 2 and s.t[-1] == move.duration
    np.testing.assert_array_equal(s.q, move.states(s.t).q)
    np.testing.assert_allclose(s.q[[0, -1]], way, rtol=0, atol=1e-9)
