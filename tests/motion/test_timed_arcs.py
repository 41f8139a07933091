"""Arcs joined back to back: the times, the columns, and one arc left as it is."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.dynamics.rigid_body import TrajectoryDynamics
from pipeweld.motion.timed_arcs import TimedArc, arc_offsets, join_arcs, join_joints
from pipeweld.motion.trajectory import JointTrajectory, WeldTrajectory


def _arc(n, duration, seed):
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, duration, n)
    six = lambda: rng.normal(size=(n, 6))  # noqa: E731
    joints = JointTrajectory(t=t, phi=rng.normal(size=n), dphi=rng.normal(size=n),
                             ddphi=rng.normal(size=n), q=six(), dq=six(), ddq=six())
    dyn = TrajectoryDynamics(effort=six(), force_in_world=rng.normal(size=(n, 6, 3)),
                             moment_in_world=rng.normal(size=(n, 6, 3)),
                             spatial_force_local=rng.normal(size=(n, 6, 6)),
                             joint_names=tuple(f"joint{i}" for i in range(1, 7)))
    traj = WeldTrajectory(
        t=t, phi=joints.phi, dphi=joints.dphi, ddphi=joints.ddphi, q=joints.q, dq=joints.dq,
        ddq=joints.ddq, tip_position_in_world=rng.normal(size=(n, 2)),
        tool_angle=rng.normal(size=n), tip_error=rng.random(n), tool_angle_error=rng.normal(size=n),
        clearance=rng.random(n), dynamics=dyn, floor_clearance=rng.random(n),
        plinth_clearance=None, pair_slack=rng.random(n))
    return TimedArc(path=None, law=None, joints=joints, trajectory=traj)


def test_one_arc_is_returned_as_it_is():
    a = _arc(5, 2.0, 0)
    assert join_arcs([a], 0.1) is a.trajectory
    assert join_joints([a], 0.1) is a.joints


def test_arcs_follow_one_another_a_gap_apart_with_every_column_in_order():
    arcs = [_arc(5, 2.0, 1), _arc(7, 3.5, 2), _arc(3, 1.0, 3)]
    gap = 0.25
    joined = join_arcs(arcs, gap)
    assert np.allclose(arc_offsets(arcs, gap), [0.0, 2.25, 6.0], atol=1e-15)
    expected_t = np.concatenate([arcs[0].trajectory.t, arcs[1].trajectory.t + 2.25,
                                 arcs[2].trajectory.t + 6.0])
    assert np.array_equal(joined.t, expected_t) and np.all(np.diff(joined.t) > 0.0)
    for name in ("q", "dq", "ddq", "phi", "tip_position_in_world", "clearance", "pair_slack"):
        assert np.array_equal(getattr(joined, name),
                              np.concatenate([getattr(a.trajectory, name) for a in arcs]))
    assert np.array_equal(joined.dynamics.force_in_world,
                          np.concatenate([a.trajectory.dynamics.force_in_world for a in arcs]))
    assert joined.plinth_clearance is None  # unknown in one arc: unknown joined
    joints = join_joints(arcs, gap)
    assert np.array_equal(joints.t, joined.t) and np.array_equal(joints.q, joined.q)


@pytest.mark.parametrize("gap", [0.0, -1.0, float("nan"), float("inf")])
def test_a_gap_that_is_not_positive_and_finite_is_refused(gap):
    with pytest.raises(ValueError, match="gap"):
        join_arcs([_arc(3, 1.0, 0), _arc(3, 1.0, 1)], gap)
