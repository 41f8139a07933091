"""Tests of sizing.link_loads against hand formulas, Pinocchio RNEA and brute-force sums."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.parts.materials import get_material
from pipeweld.robot.model import STANDARD_GRAVITY
from pipeweld.sizing.link_loads import arm_motion, link_loads, outstretched_q, section_stress


def _static(q):
    q = np.atleast_2d(q)
    return q, np.zeros_like(q), np.zeros_like(q)


def _ei(cfg):
    r = cfg.robot
    return get_material(cfg.structure.material).youngs_modulus * r.thickness * r.width**3 / 12


def test_outstretched_link6_is_a_horizontal_cantilever(paper_cfg):
    """Link 6 straight out: M = qL^2/2 + PL at the root, delta = qL^4/8EI + PL^3/3EI."""
    for torch in (0.0, 1.5):
        cfg = paper_cfg.replace(**{"robot.torch_mass": torch})
        r = cfg.robot
        w_per_m = r.density * r.width * r.thickness * STANDARD_GRAVITY  # [N/m]
        P = torch * STANDARD_GRAVITY
        L = r.lengths[4]
        loads = link_loads(*_static(outstretched_q(cfg)), cfg)
        # the loads act downward = -n, so M and the deflection are negative
        np.testing.assert_allclose(loads.bending_moment[0, 4, 0], -(w_per_m * L**2 / 2 + P * L),
                                   rtol=1e-12)
        np.testing.assert_allclose(loads.end_deflection[0, 4],
                                   -(w_per_m * L**4 / 8 + P * L**3 / 3) / _ei(cfg), rtol=1e-12)
        np.testing.assert_allclose(loads.end_slope[0, 4],
                                   -(w_per_m * L**3 / 6 + P * L**2 / 2) / _ei(cfg), rtol=1e-12)
        # stress at the root: sigma = M c / I with c = w/2, I = t w^3/12
        sigma = section_stress(loads)[0, 4, 0]
        assert sigma == pytest.approx(6 * (w_per_m * L**2 / 2 + P * L) / (r.thickness * r.width**2))


def test_outstretched_arm_is_one_long_cantilever(paper_cfg):
    """Rigid joints, all links in line: the whole arm is one beam of length sum(L)."""
    cfg = paper_cfg.replace(**{"robot.torch_mass": 0.7})
    r = cfg.robot
    w_per_m = r.density * r.width * r.thickness * STANDARD_GRAVITY
    P = r.torch_mass * STANDARD_GRAVITY
    total = sum(r.lengths)
    loads = link_loads(*_static(outstretched_q(cfg)), cfg, stations=9)
    # bending moment along link 2 against the closed form of the whole beam
    x = loads.stations[0]
    np.testing.assert_allclose(loads.bending_moment[0, 0],
                               -(w_per_m * (total - x) ** 2 / 2 + P * (total - x)), rtol=1e-12)
    expected = -(w_per_m * total**4 / 8 + P * total**3 / 3) / _ei(cfg)
    np.testing.assert_allclose(loads.tip_deflection_in_world[0], [0.0, expected],
                               rtol=1e-12, atol=1e-12 * abs(expected))


def test_paper_prototype_root_stress_about_222_mpa(paper_cfg):
    loads = link_loads(*_static(outstretched_q(paper_cfg)), paper_cfg)
    sigma = section_stress(loads)[0, 0, 0]
    assert sigma == pytest.approx(222e6, rel=0.01)


MOUNTED = ["NEMA23-3.0Nm", "NEMA34-9.0Nm-CL+CSG-32-100", "NEMA23-3.0Nm+CSG-25-100",
           "NEMA23-1.9Nm+PLE60-100", "", "NEMA17-0.59Nm+CSG-14-50"]


@pytest.mark.parametrize("which", ["paper", "other", "mounted"])
def test_joint_efforts_match_pinocchio_rnea(which, paper_cfg, other_cfg):
    """Also with actuators mounted: their housings and armature in both."""
    import pinocchio as pin

    from pipeweld.robot.model import load_model

    cfg = paper_cfg if which == "paper" else other_cfg
    if which == "mounted":
        cfg = other_cfg.replace(**{"robot.actuators": MOUNTED})
    robot = load_model(cfg)
    rng = np.random.default_rng(7)
    q = rng.uniform(-np.pi, np.pi, size=(8, 6))
    q[:, 0] = cfg.pipe.centre_height
    dq, ddq = rng.normal(size=(8, 6)), rng.normal(size=(8, 6))
    loads = link_loads(q, dq, ddq, cfg)
    data = robot.model.createData()
    tau = np.array([pin.rnea(robot.model, data, q[i], dq[i], ddq[i]) for i in range(8)])
    np.testing.assert_allclose(loads.joint_effort, tau, rtol=1e-10, atol=1e-9)


def test_section_moment_against_a_segment_sum(other_cfg):
    """M(s) vs summing d'Alembert loads of 4000 small segments, a moving arm."""
    cfg = other_cfg
    r = cfg.robot
    rng = np.random.default_rng(8)
    q = rng.uniform(-np.pi, np.pi, size=(1, 6))
    dq, ddq = rng.normal(size=(1, 6)), rng.normal(size=(1, 6))
    loads = link_loads(q, dq, ddq, cfg, stations=5)
    L = np.asarray(r.lengths)
    mu = r.density * r.width * r.thickness
    theta, omega, alpha = (np.cumsum(v[0, 1:]) for v in (q, dq, ddq))
    a0 = np.array([0.0, ddq[0, 0]])
    g = np.array([0.0, -STANDARD_GRAVITY])
    for j in range(5):
        e = np.array([math.cos(theta[j]), math.sin(theta[j])])
        n = np.array([-e[1], e[0]])
        for i, s in enumerate(loads.stations[j]):
            edges = np.linspace(s, L[j], 4001)
            mid = 0.5 * (edges[1:] + edges[:-1])
            ds = np.diff(edges)
            acc = a0 + mid[:, None] * (alpha[j] * n - omega[j] ** 2 * e)
            f = mu * ds[:, None] * (g - acc)
            lever = (mid - s)[:, None] * e
            m_seg = np.sum(lever[:, 0] * f[:, 1] - lever[:, 1] * f[:, 0])
            m_seg -= mu * r.width**2 / 12 * alpha[j] * (L[j] - s)
            # outboard links: the moment they pass on at joint j+1, from the recursion
            m_out = loads.bending_moment[0, j + 1, 0] if j < 4 else 0.0
            f_out = _outboard_force(cfg, q, dq, ddq, j)
            arm = (L[j] - s) * e
            expected = m_seg + m_out + arm[0] * f_out[1] - arm[1] * f_out[0]
            assert loads.bending_moment[0, j, i] == pytest.approx(expected, rel=1e-6, abs=1e-6)
        a0 = a0 + L[j] * (alpha[j] * n - omega[j] ** 2 * e)


def _outboard_force(cfg, q, dq, ddq, j):
    """Net d'Alembert force of links j+1.. and the torch, by lumping each link at its COM."""
    r = cfg.robot
    L = np.asarray(r.lengths)
    theta, omega, alpha = (np.cumsum(v[0, 1:]) for v in (q, dq, ddq))
    g = np.array([0.0, -STANDARD_GRAVITY])
    a = np.array([0.0, ddq[0, 0]])
    total = np.zeros(2)
    for k in range(5):
        e = np.array([math.cos(theta[k]), math.sin(theta[k])])
        n = np.array([-e[1], e[0]])
        rel = alpha[k] * n - omega[k] ** 2 * e
        if k > j:
            total += r.density * r.width * r.thickness * L[k] * (g - a - 0.5 * L[k] * rel)
        a = a + L[k] * rel
    return total + r.torch_mass * (g - a)


def test_static_loads_scale_exactly_with_width(paper_cfg):
    """Static, no torch: M ~ w, so bending stress ~ 1/w and deflection ~ 1/w^2."""
    rng = np.random.default_rng(10)
    q = rng.uniform(-np.pi, np.pi, size=(6, 6))
    q[:, 0] = 3.45
    a = link_loads(*_static(q), paper_cfg)
    b = link_loads(*_static(q), paper_cfg, width=2 * paper_cfg.robot.width)
    np.testing.assert_allclose(b.bending_moment, 2 * a.bending_moment, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(b.tip_deflection_in_world, a.tip_deflection_in_world / 4,
                               rtol=1e-12, atol=1e-15)


def test_section_loads_match_the_joint_wrenches_of_the_dynamics(other_cfg):
    """At s = 0 and s = L the section loads are the joint wrenches of pipeweld.dynamics."""
    from pipeweld.dynamics.rigid_body import trajectory_dynamics
    from pipeweld.robot.model import load_model

    cfg = other_cfg
    robot = load_model(cfg)
    rng = np.random.default_rng(12)
    q = rng.uniform(-np.pi, np.pi, size=(6, 6))
    q[:, 0] = cfg.pipe.centre_height
    dq, ddq = rng.normal(size=(6, 6)), rng.normal(size=(6, 6))
    dyn = trajectory_dynamics(robot.model, q, dq, ddq)
    loads = link_loads(q, dq, ddq, cfg, stations=7)
    # moment about joint k of everything outboard = world y moment through joint k (axis -y)
    np.testing.assert_allclose(loads.bending_moment[:, :, 0], dyn.moment_in_world[:, 1:, 1],
                               rtol=1e-10, atol=1e-9)
    # what link k passes on at its outer end: the wrench through joint k+1
    np.testing.assert_allclose(loads.bending_moment[:, :4, -1], dyn.moment_in_world[:, 2:, 1],
                               rtol=1e-10, atol=1e-9)
    theta = np.cumsum(q[:, 1:], axis=1)
    e = np.stack([np.cos(theta), np.sin(theta)], axis=-1)
    n = np.stack([-np.sin(theta), np.cos(theta)], axis=-1)
    f_next = dyn.force_in_world[:, 2:, :][..., [0, 2]]  # through joints 3..6, on links 3..6
    np.testing.assert_allclose(loads.shear_force[:, :4, -1], -np.sum(f_next * n[:, :4], -1),
                               rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(loads.axial_force[:, :4, -1], -np.sum(f_next * e[:, :4], -1),
                               rtol=1e-10, atol=1e-9)


def test_a_shared_motion_gives_the_same_loads_bit_for_bit(paper_cfg):
    """A search passes one arm_motion to every trial: the loads equal a fresh call's exactly."""
    cfg = paper_cfg.replace(**{"robot.actuators": ("NEMA17-0.59Nm",) * 6})
    rng = np.random.default_rng(7)
    q, dq, ddq = (rng.uniform(-1.0, 1.0, (40, 6)) for _ in range(3))
    q[:, 0] += cfg.pipe.centre_height
    motion = arm_motion(q, dq, ddq, cfg)
    for width, thickness, stations in ((0.03, None, None), (0.011, 0.007, 3), (0.2, 0.02, 9)):
        fresh = link_loads(q, dq, ddq, cfg, width, 2e9, stations, thickness)
        shared = link_loads(q, dq, ddq, cfg, width, 2e9, stations, thickness, motion=motion)
        for name in ("bending_moment", "axial_force", "shear_force", "end_deflection",
                     "end_slope", "tip_deflection_in_world", "joint_effort", "joint_force",
                     "out_of_plane_moment", "layer_y"):
            a, b = getattr(fresh, name), getattr(shared, name)
            assert a.shape == b.shape and a.tobytes() == b.tobytes(), name
    # and the motion is the arm's: joint 2..6 and tip positions of the forward kinematics
    L = np.asarray(cfg.robot.lengths)
    th = np.cumsum(q[:, 1:], axis=1)
    tip_x = np.sum(L * np.cos(th), axis=1)
    tip_z = q[:, 0] + np.sum(L * np.sin(th), axis=1)
    np.testing.assert_allclose(motion.p_joint[:, 5], np.stack([tip_x, tip_z], axis=-1),
                               rtol=0, atol=1e-12)


def test_arm_motion_refuses_mismatched_shapes(paper_cfg):
    with pytest.raises(ValueError, match="must be"):
        arm_motion(np.zeros((3, 6)), np.zeros((2, 6)), np.zeros((3, 6)), paper_cfg)
