"""Tests of pipeweld.structure against hand formulas, Pinocchio RNEA and brute-force sums."""

from __future__ import annotations

import json
import math
from types import SimpleNamespace

import numpy as np
import pytest

from pipeweld.exceptions import ConfigError
from pipeweld.structure import (
    STANDARD_GRAVITY,
    cantilever_end_deflection,
    check_structure,
    get_material,
    link_loads,
    load_materials,
    outstretched_q,
    section_stress,
)


def _static(q):
    q = np.atleast_2d(q)
    return q, np.zeros_like(q), np.zeros_like(q)


def _ei(cfg):
    r = cfg.robot
    return get_material(cfg.structure.material).youngs_modulus * r.thickness * r.width**3 / 12


def test_materials_table():
    table = load_materials()
    assert set(table) >= {"pmma", "al6061_t6"}
    pmma = table["pmma"]
    assert pmma.density == pytest.approx(1190.0)
    assert pmma.youngs_modulus == pytest.approx(3.2e9)
    assert pmma.strength == pytest.approx(70e6)
    assert table["al6061_t6"].strength == pytest.approx(276e6)
    assert all(m.source for m in table.values())
    with pytest.raises(ConfigError, match="structure.material"):
        get_material("balsa")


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
        sigma = section_stress(loads, r.thickness)[0, 4, 0]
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
    sigma = section_stress(loads, paper_cfg.robot.thickness)[0, 0, 0]
    assert sigma == pytest.approx(222e6, rel=0.01)


def test_cantilever_formulas_against_numerical_integration():
    """Closed-form end deflection/slope vs integrating M(s)/EI of the same loads."""
    rng = np.random.default_rng(6)
    for _ in range(5):
        L, ei = rng.uniform(0.5, 3.0), rng.uniform(10.0, 500.0)
        q0, k, m, p, m0 = rng.normal(size=5)
        s = np.linspace(0.0, L, 20001)
        u = L - s
        # moment about s of the loads outboard of s
        moment = q0 * u**2 / 2 + k * (u**3 / 3 + s * u**2 / 2) + m * u + p * u + m0
        slope = np.trapezoid(moment, s) / ei
        defl = np.trapezoid((L - s) * moment, s) / ei
        got = cantilever_end_deflection(L, ei, q0, k, m, p, m0)
        np.testing.assert_allclose(got.slope, slope, rtol=1e-7, atol=1e-12)
        np.testing.assert_allclose(got.deflection, defl, rtol=1e-7, atol=1e-12)


@pytest.mark.parametrize("which", ["paper", "other"])
def test_joint_efforts_match_pinocchio_rnea(which, paper_cfg, other_cfg):
    import pinocchio as pin

    from pipeweld.model import load_model

    cfg = paper_cfg if which == "paper" else other_cfg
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


def _trajectory(cfg, n=300, seed=9):
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 30.0, n)
    base = rng.uniform(-2.0, 2.0, size=5)
    q = np.zeros((n, 6))
    q[:, 0] = cfg.pipe.centre_height
    q[:, 1:] = base + 0.3 * np.sin(0.2 * t[:, None] + rng.uniform(0, 6, size=5))
    dq = np.gradient(q, t, axis=0)
    ddq = np.gradient(dq, t, axis=0)
    return SimpleNamespace(t=t, q=q, dq=dq, ddq=ddq)


def test_check_paper_links_fail_and_width_scales_as_one_over_w(paper_cfg):
    """No torch: every load grows as w (up to the w^2 rotary inertia), I as w^3: sigma ~ 1/w."""
    traj = _trajectory(paper_cfg)
    res = check_structure(traj, paper_cfg)
    assert res.outstretched_root_stress == pytest.approx(222e6, rel=0.01)
    # each link alone under its own weight: hundreds of mm (link 6: 170 mm, link 2: 654 mm)
    np.testing.assert_allclose(res.self_weight_deflection[[0, 4]], [0.654, 0.170], rtol=5e-3)
    worst = float(np.max(res.peak_stress))
    # bending dominates: sigma ~ 1/w up to the axial stress N/A, which does not change with w
    expected_w = paper_cfg.robot.width * worst * res.target_factor / res.material.strength
    assert res.width_for_target_factor == pytest.approx(expected_w, rel=1e-2)
    # deflection ~ load / EI ~ w / w^3
    expected_d = paper_cfg.robot.width * math.sqrt(res.peak_tip_deflection / res.deflection_limit)
    assert res.width_for_deflection_limit == pytest.approx(expected_d, rel=1e-3)
    wider = check_structure(traj, paper_cfg.replace(**{"robot.width": res.width_for_target_factor}))
    assert float(np.min(wider.safety_factor)) == pytest.approx(res.target_factor, rel=1e-3)
    # the peak reported is the max over the whole history
    assert np.max(res.stress_history) == pytest.approx(worst)
    assert res.deflection_limit == paper_cfg.weld.standoff
    text = res.report_markdown()
    if res.fails_strength:
        assert "FAILS" in text and "would break" in text
    assert "FAILS: the tip deflection" in text  # hundreds of mm against a 5 mm standoff
    json.dumps(res.to_dict())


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


def test_check_strong_links_pass(paper_cfg):
    cfg = paper_cfg.replace(**{"structure.material": "al6061_t6", "robot.density": 2700.0,
                               "robot.width": 0.3, "robot.thickness": 0.05,
                               "robot.link_lengths": [0.8, 0.7, 0.6, 0.5, 0.4],
                               "structure.deflection_limit": 0.01})
    res = check_structure(_trajectory(cfg, n=50), cfg)
    assert not res.fails_strength and not res.fails_deflection and res.linear_theory_valid
    text = res.report_markdown()
    assert "FAILS" not in text and "Strength OK" in text


def test_peak_can_sit_inside_a_link(paper_cfg):
    """Among seeded random moving states some have the peak |M| well inside a link: found."""
    rng = np.random.default_rng(11)
    q = rng.uniform(-np.pi, np.pi, size=(400, 6))
    q[:, 0] = 3.45
    dq, ddq = 0.5 * rng.normal(size=(400, 6)), 0.5 * rng.normal(size=(400, 6))
    dense = link_loads(q, dq, ddq, paper_cfg, stations=401)
    where = np.abs(dense.bending_moment).argmax(axis=2)
    interior = np.argwhere((where > 40) & (where < 360))
    assert len(interior) > 0
    n, j = interior[0]
    one = SimpleNamespace(t=np.zeros(1), q=q[n:n + 1], dq=dq[n:n + 1], ddq=ddq[n:n + 1])
    res = check_structure(one, paper_cfg.replace(**{"structure.stations": 401}))
    L = paper_cfg.robot.lengths[j]
    assert 0.1 * L < res.peak_moment_station[j] < 0.9 * L
    assert res.peak_moment[j] == pytest.approx(np.abs(dense.bending_moment[n, j]).max())


def test_section_loads_match_the_joint_wrenches_of_the_dynamics(other_cfg):
    """At s = 0 and s = L the section loads are the joint wrenches of pipeweld.dynamics."""
    from pipeweld.dynamics import trajectory_dynamics
    from pipeweld.model import load_model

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


def test_tip_deflection_range_is_the_point_set_diameter():
    from pipeweld.structure import _diameter

    rng = np.random.default_rng(13)
    for n in (2, 7, 300):
        p = rng.normal(size=(n, 2))
        brute = np.linalg.norm(p[:, None] - p[None], axis=-1).max()
        assert _diameter(p) == pytest.approx(brute, rel=1e-12)
    line = np.outer(np.linspace(0.0, 1.0, 5000), [1.0, 2.0])  # collinear: no hull
    assert _diameter(line) == pytest.approx(math.sqrt(5.0), rel=1e-12)
    ring = 0.3 * np.stack([np.cos(np.linspace(0, 7, 5000)), np.sin(np.linspace(0, 7, 5000))], 1)
    assert _diameter(ring) == pytest.approx(0.6, rel=3e-6)  # 5000 hull vertices


def test_buckling_formulas_against_hand_values():
    from pipeweld.structure import (
        euler_buckling_load,
        lateral_buckling_moment,
        torsion_constant,
    )

    # Saint-Venant J = beta a b^3, tabulated beta: 0.141 (a/b = 1), 0.229 (2), 0.291 (4)
    for ratio, beta in ((1.0, 0.141), (2.0, 0.229), (4.0, 0.281)):
        assert torsion_constant(ratio * 0.01, 0.01) == pytest.approx(beta * ratio * 1e-8, rel=1e-2)
    pmma = get_material("pmma")
    w, t, L = 0.03, 0.004, 3.22
    ei_y = pmma.youngs_modulus * w * t**3 / 12
    assert euler_buckling_load(L, w, t, pmma) == pytest.approx(math.pi**2 * ei_y / (4 * L**2))
    gj = pmma.youngs_modulus / (2 * 1.37) * torsion_constant(w, t)
    assert lateral_buckling_moment(L, w, t, pmma) == pytest.approx(4.013 * math.sqrt(ei_y * gj) / L)


def test_paper_links_buckle_and_the_section_scale_is_sqrt_of_the_factor(paper_cfg):
    """Static, no torch: loads ~ k^2 (w t), M_cr ~ k^4 and P_cr ~ k^4: factors ~ k^2."""
    q = np.tile(outstretched_q(paper_cfg), (3, 1))
    q[1, 1:] = [np.pi / 2, 0, 0, 0, 0]  # straight up: compression
    q[2, 1:] = [np.pi / 2, -np.pi / 2, 0.3, -0.4, 0.2]
    traj = SimpleNamespace(t=np.arange(3.0), q=q, dq=0 * q, ddq=0 * q)
    res = check_structure(traj, paper_cfg)
    assert res.fails_stability
    low = min(res.lateral_buckling_factor.min(), res.euler_buckling_factor.min())
    assert res.section_scale_for_stability == pytest.approx(math.sqrt(2.0 / low), rel=1e-4)
    assert "buckle sideways" in res.report_markdown()
