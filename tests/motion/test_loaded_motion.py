"""LoadedMotion: the weld's states and dynamics carried over unchanged, shapes checked."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from pipeweld.dynamics.rigid_body import rnea_effort, trajectory_dynamics
from pipeweld.motion.loaded_motion import LoadedMotion
from pipeweld.motion.trajectory import JointTrajectory, WeldTrajectory


def _joints(n=7, seed=2):
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 1.0, n)
    q, dq, ddq = (rng.normal(0.0, 0.3, (n, 6)) for _ in range(3))
    q[:, 0] += 3.45
    zero = np.zeros(n)
    return JointTrajectory(t=t, phi=zero, dphi=zero, ddphi=zero, q=q, dq=dq, ddq=ddq)


def test_of_weld_carries_the_dynamics_efforts_and_wrenches(paper_robot):
    j = _joints()
    dyn = trajectory_dynamics(paper_robot.model, j.q, j.dq, j.ddq)
    n = len(j.t)
    weld = WeldTrajectory(t=j.t, phi=j.phi, dphi=j.dphi, ddphi=j.ddphi, q=j.q, dq=j.dq,
                          ddq=j.ddq, tip_position_in_world=np.zeros((n, 2)),
                          tool_angle=np.zeros(n), tip_error=np.zeros(n),
                          tool_angle_error=np.zeros(n), clearance=np.zeros(n), dynamics=dyn)
    m = LoadedMotion.of_weld(weld)
    for got, want in ((m.t, j.t), (m.q, j.q), (m.dq, j.dq), (m.ddq, j.ddq),
                      (m.effort, dyn.effort), (m.wrench_local, dyn.spatial_force_local)):
        assert np.shares_memory(got, want)  # the very arrays: nothing copied or recomputed
        np.testing.assert_array_equal(got, want)
    # the efforts are the inverse dynamics of the states (an independent rnea loop)
    np.testing.assert_allclose(m.effort, rnea_effort(paper_robot.model, j.q, j.dq, j.ddq),
                               rtol=0.0, atol=1e-9)


def test_of_states_makes_float_two_dimensional_arrays():
    j = _joints(n=1)
    one = dataclasses.replace(j, q=j.q[0].tolist(), dq=j.dq[0], ddq=j.ddq[0])
    m = LoadedMotion.of_states(one, np.arange(6))
    assert m.q.shape == m.dq.shape == m.ddq.shape == m.effort.shape == (1, 6)
    assert m.effort.dtype == np.float64 and m.wrench_local is None
    np.testing.assert_array_equal(m.q[0], j.q[0])


@pytest.mark.parametrize("field, shape", [("t", (6,)), ("dq", (7, 5)), ("effort", (6, 6)),
                                          ("wrench_local", (7, 6, 3))])
def test_shapes_that_do_not_agree_are_refused(field, shape):
    j = _joints()
    good = LoadedMotion.of_states(j, np.zeros((7, 6)), np.zeros((7, 6, 6)))
    with pytest.raises(ValueError, match=f"{field} has shape"):
        dataclasses.replace(good, **{field: np.zeros(shape)})
