"""Tests of the weld job: chain rule, tip velocity, outputs, CLI errors.

The chain-rule tests use an analytic stand-in joint path (two closed-form 2R
solves with implicit derivatives) that is exact on the seam, so they do not
depend on the planner.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from pipeweld.config import Config, load_config
from pipeweld.kinematics import forward_kinematics, task_jacobian
from pipeweld.timing import time_law_from_config
from pipeweld.weld import TRAJECTORY_COLUMNS, joint_trajectory


# --------------------------------------------------------------------------- stand-in path
def _u(a):
    return np.stack([np.cos(a), np.sin(a)], axis=-1)


def _n(a):
    return np.stack([-np.sin(a), np.cos(a)], axis=-1)


def _cross(a, b):
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _two_link(d, d1, d2, la, lb, ref, sign):
    """Absolute angles (A, B) with la u(A) + lb u(B) = d, and their phi-derivatives.

    ``ref`` is a continuous reference for the direction of d (to unwrap atan2).
    """
    r = np.linalg.norm(d, axis=-1)
    alpha = np.arctan2(d[..., 1], d[..., 0])
    alpha = ref + (alpha - ref + np.pi) % (2 * np.pi) - np.pi
    beta = np.arccos(np.clip((la**2 + r**2 - lb**2) / (2 * la * r), -1, 1))
    gamma = np.arccos(np.clip((lb**2 + r**2 - la**2) / (2 * lb * r), -1, 1))
    a, b = alpha + sign * beta, alpha - sign * gamma
    # Implicit derivatives of la u(A) + lb u(B) = d(phi): M [A', B'] = d', with
    # M = [la n(A), lb n(B)];  M [A'', B''] = d'' + la u(A) A'^2 + lb u(B) B'^2.
    m = np.stack([la * _n(a), lb * _n(b)], axis=-1)  # (N, 2, 2)
    first = np.linalg.solve(m, d1[..., None])[..., 0]
    rhs = d2 + la * _u(a) * first[:, :1] ** 2 + lb * _u(b) * first[:, 1:] ** 2
    second = np.linalg.solve(m, rhs[..., None])[..., 0]
    return np.stack([a, b], -1), first, second


@dataclass(frozen=True)
class StandInSample:
    q: np.ndarray
    dq_dphi: np.ndarray
    d2q_dphi2: np.ndarray


@dataclass(frozen=True)
class StandInPath:
    """Exact seam path: joint 4 circles the pipe centre at radius ``a``, joint 6 on the wrist
    circle; links 2-3 and 4-5 are 2R chains solved in closed form."""

    cfg: Config
    a: float = 1.5  # radius of joint 4's circle about the pipe centre [m]

    @property
    def phi_start(self):
        return time_law_from_config(self.cfg).phi_start

    @property
    def phi_end(self):
        return time_law_from_config(self.cfg).phi_end

    def evaluate(self, phi):
        cfg = self.cfg
        phi = np.asarray(phi, dtype=float)
        l2, l3, l4, l5, l6 = cfg.robot.lengths
        c = np.array([cfg.pipe.distance, cfg.pipe.centre_height])
        base = np.array([0.0, cfg.pipe.centre_height])
        rw = cfg.seam_radius + l6
        p4 = c + self.a * _u(phi)
        ang23, d23, dd23 = _two_link(p4 - base, self.a * _n(phi), -self.a * _u(phi), l2, l3,
                                     np.zeros_like(phi), 1.0)
        ang45, d45, dd45 = _two_link((rw - self.a) * _u(phi), (rw - self.a) * _n(phi),
                                     -(rw - self.a) * _u(phi), l4, l5, phi, -1.0)
        n = len(phi)
        abs_ = np.column_stack([ang23, ang45, phi + np.pi])
        dabs = np.column_stack([d23, d45, np.ones(n)])
        ddabs = np.column_stack([dd23, dd45, np.zeros(n)])

        def rel(x, q1):
            out = np.empty((n, 6))
            out[:, 0] = q1
            out[:, 1] = x[:, 0]
            out[:, 2:] = np.diff(x, axis=1)
            return out

        return StandInSample(rel(abs_, cfg.pipe.centre_height), rel(dabs, 0.0), rel(ddabs, 0.0))

    def clearance(self, phi):
        return np.full(np.shape(phi), 0.1)


@pytest.fixture(scope="module")
def fast_cfg() -> Config:
    return load_config(None, {"weld.travel_speed": 0.05, "weld.ramp_time": 3.0})


# --------------------------------------------------------------------------- stand-in sanity
def test_stand_in_path_is_exact_and_its_derivatives_are_right(fast_cfg):
    path = StandInPath(fast_cfg)
    phi = np.linspace(path.phi_start, path.phi_end, 721)
    s = path.evaluate(phi)
    pose = forward_kinematics(s.q, fast_cfg.robot.lengths)
    target = np.array([3.0, 3.45]) + fast_cfg.seam_radius * _u(phi)
    np.testing.assert_allclose(pose.tip_position_in_world, target, atol=1e-12)
    np.testing.assert_allclose(pose.tool_angle, phi + np.pi, atol=1e-12)
    h = 1e-5
    sp, sm = path.evaluate(phi + h), path.evaluate(phi - h)
    np.testing.assert_allclose((sp.q - sm.q) / (2 * h), s.dq_dphi, atol=1e-7)
    np.testing.assert_allclose((sp.dq_dphi - sm.dq_dphi) / (2 * h), s.d2q_dphi2, atol=1e-6)
    assert np.max(np.abs(np.diff(s.q, axis=0))) < 0.1  # continuous, no 2 pi jumps


# --------------------------------------------------------------------------- chain rule
@pytest.fixture(scope="module")
def fast_joints(fast_cfg):
    law = time_law_from_config(fast_cfg)
    t = law.sample_times(fast_cfg.weld.dt)
    return law, joint_trajectory(StandInPath(fast_cfg), law, t)


def test_chain_rule_matches_central_differences(fast_cfg, fast_joints):
    law, tr = fast_joints
    path = StandInPath(fast_cfg)
    rng = np.random.default_rng(5)
    t = np.concatenate([rng.uniform(0.0, law.duration, 300), rng.uniform(0, law.ramp_time, 50)])
    h = 1e-3  # [s]
    a, p, m = (joint_trajectory(path, law, x) for x in (t, t + h, t - h))
    scale_v = np.max(np.abs(tr.dq))
    scale_a = np.max(np.abs(tr.ddq))
    np.testing.assert_allclose((p.q - m.q) / (2 * h), a.dq, rtol=0, atol=1e-6 * scale_v)
    np.testing.assert_allclose((p.dq - m.dq) / (2 * h), a.ddq, rtol=0, atol=1e-6 * scale_a)
    # Second differences of q itself (not of dq) agree too, to the O(h^2) truncation.
    np.testing.assert_allclose((p.q - 2 * a.q + m.q) / h**2, a.ddq, rtol=0, atol=1e-4 * scale_a)


def test_jacobian_times_dq_is_commanded_tip_velocity(fast_cfg, fast_joints):
    law, tr = fast_joints
    jac = task_jacobian(tr.q, fast_cfg.robot.lengths)
    twist = np.einsum("nij,nj->ni", jac, tr.dq)
    rho = fast_cfg.seam_radius
    commanded = rho * tr.dphi[:, None] * _n(tr.phi)
    np.testing.assert_allclose(twist[:, :2], commanded, rtol=0, atol=1e-9)
    np.testing.assert_allclose(twist[:, 2], tr.dphi, rtol=0, atol=1e-9)
    cruise = (tr.t >= law.ramp_time) & (tr.t <= law.duration - law.ramp_time)
    assert cruise.sum() > 100
    speed = np.linalg.norm(twist[cruise, :2], axis=1)
    np.testing.assert_allclose(speed, fast_cfg.weld.travel_speed, rtol=0, atol=1e-9)


def test_plinth_is_held_and_ends_are_at_rest(fast_cfg, fast_joints):
    _, tr = fast_joints
    np.testing.assert_array_equal(tr.q[:, 0], fast_cfg.pipe.centre_height)
    np.testing.assert_array_equal(tr.dq[:, 0], 0.0)
    np.testing.assert_array_equal(tr.ddq[:, 0], 0.0)
    np.testing.assert_allclose(tr.dq[[0, -1]], 0.0, atol=1e-15)
    np.testing.assert_allclose(tr.ddq[[0, -1]], 0.0, atol=1e-15)
    assert tr.t[-1] == time_law_from_config(fast_cfg).duration


def test_trajectory_columns_are_the_issues():
    expected = ["t", "phi", "tip_x", "tip_z", "tool_angle"]
    for name in ("q", "dq", "ddq", "tau", "fx", "fz"):
        expected += [f"{name}{i}" for i in range(1, 7)]
    expected.append("clearance")
    assert list(TRAJECTORY_COLUMNS) == expected
    assert len(TRAJECTORY_COLUMNS) == 42
