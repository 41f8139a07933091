"""Tests of sizing.out_of_plane: loads of the stacked links against Pinocchio and hand sums.

The recursion is held to Pinocchio twice: to the robot description's own model
(the xacro puts each link in its layer), and to a model built here, independent
of the xacro: the Pinocchio model with joints 3..6 placed along their axes
(``model.jointPlacements``) at given layer offsets; each link frame, its COM and
the torch point mass on link 6 move with its joint (offsets 0 give a coplanar arm).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.motion.loaded_motion import LoadedMotion
from pipeweld.parts.materials import get_material
from pipeweld.parts.profiles import rectangle_torsion
from pipeweld.robot.model import STANDARD_GRAVITY
from pipeweld.sizing.beams import torsion_constant
from pipeweld.sizing.link_loads import link_loads, outstretched_q
from pipeweld.sizing.out_of_plane import (
    bearing_loads,
    combined_stress,
    joint_wrench_local,
    out_of_plane_tip_deflection,
)


def layered_model(cfg, layer_y):
    """The cfg's Pinocchio model with link k's joint on link k's mid-plane, y = layer_y[k-2]."""
    import pinocchio as pin

    from pipeweld.robot.model import load_model

    model = pin.Model(load_model(cfg).model)
    for k in range(3, 7):
        jid = model.getJointId(f"joint{k}")
        # at L_{k-1} along the parent's x; the parent frame's z axis is world -y
        offset = [cfg.robot.lengths[k - 3], 0.0, -(layer_y[k - 2] - layer_y[k - 3])]
        model.jointPlacements[jid].translation = np.array(offset)
    return model


def _states(cfg, n, seed):
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, size=(n, 6))
    q[:, 0] = cfg.pipe.centre_height
    return q, rng.normal(size=(n, 6)), rng.normal(size=(n, 6))


@pytest.mark.parametrize("which, side", [("paper", "+y"), ("paper", "-y"), ("other", "+y")])
def test_joint_wrenches_equal_pinocchio_data_f(which, side, paper_cfg, other_cfg):
    """All six components at joints 2..6, moving states, against rnea's data.f per sample."""
    from pipeweld.dynamics.rigid_body import trajectory_dynamics

    cfg = (paper_cfg if which == "paper" else other_cfg).replace(**{"construction.side": side})
    q, dq, ddq = _states(cfg, 12, seed=5)
    loads = link_loads(q, dq, ddq, cfg)
    pitch = cfg.robot.thickness + cfg.construction.gap
    sign = 1.0 if side == "+y" else -1.0
    np.testing.assert_allclose(loads.layer_y, sign * pitch * np.arange(5), atol=1e-15)
    dyn = trajectory_dynamics(layered_model(cfg, loads.layer_y), q, dq, ddq, wrenches="rnea")
    ref = dyn.spatial_force_local[:, 1:6]
    scale = np.abs(ref).max()
    np.testing.assert_allclose(joint_wrench_local(loads), ref, rtol=0, atol=1e-10 * scale)
    assert np.abs(ref[..., 3:5]).max() > 1e-3 * scale  # the out-of-plane moments are there
    bearing = bearing_loads(loads)
    np.testing.assert_allclose(bearing.radial_force, np.linalg.norm(ref[..., :2], axis=-1),
                               rtol=1e-10)
    np.testing.assert_allclose(bearing.tilting_moment, np.linalg.norm(ref[..., 3:5], axis=-1),
                               rtol=0, atol=1e-10 * scale)
    np.testing.assert_allclose(bearing.axial_force, ref[..., 2], atol=1e-10 * scale)


@pytest.mark.parametrize("side", ["+y", "-y"])
def test_the_urdf_puts_the_links_in_the_construction_layers(side, paper_cfg, other_cfg):
    """The robot description's joint wrenches (data.f) are this construction's, 6 components."""
    from pipeweld.dynamics.rigid_body import trajectory_dynamics
    from pipeweld.robot.model import load_model

    for cfg in (paper_cfg, other_cfg):
        cfg = cfg.replace(**{"construction.side": side})
        q, dq, ddq = _states(cfg, 8, seed=21)
        ref = trajectory_dynamics(load_model(cfg).model, q, dq, ddq,
                                  wrenches="rnea").spatial_force_local[:, 1:6]
        scale = np.abs(ref).max()
        loads = link_loads(q, dq, ddq, cfg)
        np.testing.assert_allclose(joint_wrench_local(loads), ref, rtol=0, atol=1e-10 * scale)
        assert np.abs(ref[..., 3:5]).max() > 1e-3 * scale


def test_static_moment_is_the_sum_of_weights_times_offsets(paper_cfg, other_cfg):
    """At rest the moment at joint k about world x is g sum m_i (y_i - y_k), outboard masses.

    The masses: links i >= k (rho w t L_i) and the torch payload in link 6's plane.
    Its components along link k's axis (torsion) and in-plane normal (bending) follow.
    """
    from pipeweld.dynamics.rigid_body import static_dynamics

    for cfg in (paper_cfg, other_cfg):
        r = cfg.robot
        q = _states(cfg, 6, seed=2)[0]
        z = np.zeros_like(q)
        loads = link_loads(q, z, z, cfg)
        y = loads.layer_y
        mass = r.density * r.width * r.thickness * np.asarray(r.lengths)
        mass[4] += r.torch_mass
        closed = np.array([STANDARD_GRAVITY * np.sum(mass[k:] * (y[k:] - y[k])) for k in range(5)])
        assert closed[0] > 0.1  # N m: link 2 carries the four outer layers
        moment = static_dynamics(layered_model(cfg, y), q).moment_in_world[:, 1:6]
        np.testing.assert_allclose(moment[..., 0], np.broadcast_to(closed, (6, 5)), rtol=1e-10)
        np.testing.assert_allclose(moment[..., 2], 0.0, atol=1e-10 * closed[0])
        # the reaction is minus the outboard loads' moment
        theta = loads.link_angle
        np.testing.assert_allclose(loads.torsion, -closed * np.cos(theta), rtol=1e-10,
                                   atol=1e-12)
        np.testing.assert_allclose(loads.out_of_plane_bending, closed * np.sin(theta),
                                   rtol=1e-10, atol=1e-12)


def test_coplanar_links_have_no_out_of_plane_loads(paper_cfg):
    cfg = paper_cfg.replace(**{"construction.kind": "coplanar", "robot.torch_mass": 2.0})
    loads = link_loads(*_states(cfg, 5, seed=4), cfg)
    np.testing.assert_array_equal(loads.layer_y, 0.0)
    np.testing.assert_array_equal(loads.out_of_plane_moment, 0.0)


def _series_coefficients(a, b, terms=200):
    """Exact Saint-Venant alpha, beta of an a x b rectangle, a >= b (Timoshenko & Goodier)."""
    n = np.arange(1, 2 * terms, 2, dtype=float)
    x = n * math.pi * a / (2.0 * b)
    beta = (1.0 - 192.0 / math.pi**5 * (b / a) * np.sum(np.tanh(x) / n**5)) / 3.0
    k = 1.0 - 8.0 / math.pi**2 * np.sum(1.0 / (n**2 * np.cosh(np.minimum(x, 300.0))))
    return beta / k, beta


def test_torsion_coefficients_against_the_exact_series_and_the_table():
    # Timoshenko & Goodier's table: a/b -> (alpha, beta)
    table = {1.0: (0.208, 0.141), 1.5: (0.231, 0.196), 2.0: (0.246, 0.229),
             3.0: (0.267, 0.263), 5.0: (0.291, 0.291), 10.0: (0.312, 0.312)}
    for ratio, (alpha, beta) in table.items():
        got = rectangle_torsion(ratio, 1.0)
        np.testing.assert_allclose(got, (alpha, beta), atol=1.5e-3)
        assert rectangle_torsion(1.0, ratio) == got  # either order of the sides
    for ratio in np.geomspace(1.0, 1000.0, 40):
        np.testing.assert_allclose(rectangle_torsion(ratio, 1.0),
                                   _series_coefficients(ratio, 1.0), rtol=6e-3)
    assert rectangle_torsion(1e6, 1.0) == pytest.approx((1 / 3, 1 / 3), rel=1e-5)
    assert torsion_constant(0.03, 0.004) == pytest.approx(
        rectangle_torsion(0.03, 0.004)[1] * 0.03 * 0.004**3)


def test_combined_stress_of_the_straight_arm_by_hand(paper_cfg):
    """Arm straight out: link 2 only twists; straight up: it only bends about its weak axis."""
    cfg = paper_cfg.replace(**{"robot.torch_mass": 0.5})
    r = cfg.robot
    w, t = r.width, r.thickness
    mass = r.density * w * t * np.asarray(r.lengths)
    mass[4] += r.torch_mass
    y = link_loads(*[outstretched_q(cfg)[None]] * 3, cfg).layer_y
    m_x = STANDARD_GRAVITY * np.sum(mass * y)  # about world x at joint 2
    q = np.stack([outstretched_q(cfg)] * 2)
    q[1, 1] = np.pi / 2
    z = np.zeros_like(q)
    loads = link_loads(q, z, z, cfg)
    s = combined_stress(loads)
    alpha = rectangle_torsion(w, t)[0]
    # out: T = -m_x, M_n = 0, in-plane moment and shear at the root
    m_in, v = abs(loads.bending_moment[0, 0, 0]), abs(loads.shear_force[0, 0, 0])
    normal = 6 * m_in / (t * w**2) + abs(loads.axial_force[0, 0, 0]) / (w * t)
    shear = m_x / (alpha * w * t**2) + 1.5 * v / (w * t)
    assert loads.torsion[0, 0] == pytest.approx(-m_x, rel=1e-12)
    assert loads.out_of_plane_bending[0, 0] == pytest.approx(0.0, abs=1e-12)
    assert s.von_mises[0, 0, 0] == pytest.approx(math.sqrt(normal**2 + 3 * shear**2), rel=1e-12)
    # up: M_n = +m_x about n = -x, no torsion, no in-plane moment: the weight is axial
    assert loads.out_of_plane_bending[1, 0] == pytest.approx(m_x, rel=1e-12)
    assert abs(loads.torsion[1, 0]) < 1e-12
    weight = STANDARD_GRAVITY * mass.sum()
    sigma = weight / (w * t) + 6 * m_x / (w * t**2)
    assert s.normal[1, 0, 0] == pytest.approx(sigma, rel=1e-9)
    assert s.out_of_plane_bending[1, 0] == pytest.approx(6 * m_x / (w * t**2), rel=1e-12)
    assert s.von_mises[1, 0, 0] == pytest.approx(sigma, rel=1e-6)  # V ~ 0: no shear


def test_out_of_plane_bending_stress_does_not_fall_with_the_width(paper_cfg):
    """M_n grows as w (the link masses), w t^2 / 6 too: the stress has a floor set by t."""
    q, dq, ddq = _states(paper_cfg, 4, seed=8)
    stresses = [combined_stress(link_loads(q, dq, ddq, paper_cfg, w))
                for w in (0.03, 0.3)]
    np.testing.assert_allclose(stresses[0].out_of_plane_bending,
                               stresses[1].out_of_plane_bending, rtol=1e-12, atol=1e-6)
    assert stresses[1].normal.max() < 0.5 * stresses[0].normal.max()


def test_tip_deflection_along_y_equals_the_unit_load_integral(paper_cfg, other_cfg):
    """Virtual work: delta_y = sum over links of int (M_n m_n / EI_y + T m_t / GJ) ds.

    m_n, m_t: components along n_k, e_k of the moment of a unit force along +y at the
    tip, r x y = (-r_z, r_x) (world x, z) with r from the section to the tip.
    """
    for cfg in (paper_cfg, other_cfg):
        r = cfg.robot
        mat = get_material(cfg.structure.material)
        loads = link_loads(*_states(cfg, 7, seed=12), cfg)
        got = out_of_plane_tip_deflection(loads, np.asarray(r.lengths))
        ei = mat.youngs_modulus * r.width * r.thickness**3 / 12
        gj = mat.youngs_modulus / (2 * (1 + mat.poisson_ratio)) * torsion_constant(
            r.width, r.thickness)
        th = loads.link_angle
        expected = np.zeros(len(th))
        for n in range(len(th)):
            e = np.stack([np.cos(th[n]), np.sin(th[n])], axis=-1)
            nrm = np.stack([-np.sin(th[n]), np.cos(th[n])], axis=-1)
            joints = np.vstack([[0.0, 0.0], np.cumsum(np.asarray(r.lengths)[:, None] * e, 0)])
            for k in range(5):
                s = np.linspace(0.0, r.lengths[k], 2001)
                lever = joints[-1] - (joints[k] + s[:, None] * e[k])
                unit = np.stack([-lever[:, 1], lever[:, 0]], axis=-1)
                f = (loads.out_of_plane_bending[n, k] * (unit @ nrm[k]) / ei
                     + loads.torsion[n, k] * (unit @ e[k]) / gj)
                expected[n] += np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(s))
        np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-12 * np.abs(expected).max())
        assert np.abs(got).max() > 0.0


def test_check_structure_reports_the_wrench_mismatch_of_a_coplanar_urdf(paper_cfg):
    """Against the URDF (layered) the wrenches agree; against a coplanar model they do not."""
    from pipeweld.dynamics.rigid_body import trajectory_dynamics
    from pipeweld.reports.structure_report import structure_report_markdown
    from pipeweld.robot.model import load_model
    from pipeweld.sizing.structure import check_structure

    q, dq, ddq = _states(paper_cfg, 20, seed=3)
    t = np.arange(20) * 0.1
    y = link_loads(q, dq, ddq, paper_cfg).layer_y
    for model, agrees in ((load_model(paper_cfg).model, True),
                          (layered_model(paper_cfg, 0.0 * y), False)):
        dyn = trajectory_dynamics(model, q, dq, ddq)
        motion = LoadedMotion(t=t, q=q, dq=dq, ddq=ddq, effort=dyn.effort,
                              wrench_local=dyn.spatial_force_local)
        res = check_structure(motion, paper_cfg)
        mismatch = res.out_of_plane.wrench_mismatch
        text = structure_report_markdown(res)
        tilt = float(res.out_of_plane.peak_tilting_moment.max())
        if agrees:
            assert mismatch < 1e-9
            assert "does not put the links in the layers" not in text
        else:  # the coplanar model has no moment about the in-plane axes at all
            assert mismatch == pytest.approx(
                np.abs(joint_wrench_local(link_loads(q, dq, ddq, paper_cfg))[..., 3:5]).max())
            assert mismatch > 0.1 * tilt
            assert "does not put the links in the layers" in text
        d = res.to_dict()
        assert [b["joint"] for b in d["bearings"]] == [f"joint{k}" for k in range(2, 7)]
        assert d["bearings"][0]["peak_tilting_moment_N_m"] == pytest.approx(
            res.out_of_plane.peak_tilting_moment[0])
        assert d["min_von_mises_safety_factor"] <= d["min_safety_factor"]
        assert "### Out of the arm plane" in text and "| joint2 |" in text


def _paper_weld_trajectory(cfg, plan, model):
    from pipeweld.motion.time_law import time_law_from_config
    from pipeweld.motion.trajectory import joint_trajectory, weld_trajectory

    law = time_law_from_config(cfg)
    joints = joint_trajectory(plan.joint_path, law, law.sample_times(cfg.weld.dt))
    return weld_trajectory(joints, model, cfg)


def test_paper_weld_tilting_moments_are_the_static_closed_form(paper_cfg, paper_plan,
                                                               paper_robot):
    """At rest joint k's moment about world x is g sum m_i (y_i - y_k), in any pose.

    The weld is slow, so its peak tilting moments are that sum (to 1 %). The
    wrenches equal Pinocchio's data.f of the paper's URDF, as the weld job runs it.
    """
    from pipeweld.sizing.structure import check_structure

    r = paper_cfg.robot
    y = link_loads(*[outstretched_q(paper_cfg)[None]] * 3, paper_cfg).layer_y
    traj = _paper_weld_trajectory(paper_cfg, paper_plan, paper_robot.model)
    res = check_structure(LoadedMotion.of_weld(traj), paper_cfg)
    oop = res.out_of_plane
    mass = r.density * r.width * r.thickness * np.asarray(r.lengths)
    closed = np.array([STANDARD_GRAVITY * np.sum(mass[k:] * (y[k:] - y[k])) for k in range(5)])
    np.testing.assert_allclose(closed[:4], [0.354, 0.206, 0.0998, 0.0322], rtol=3e-3)  # N m
    np.testing.assert_allclose(oop.peak_tilting_moment, closed, rtol=1e-2, atol=1e-12)
    assert oop.wrench_mismatch < 1e-9
    # torsion and weak-axis bending share the tilting moment as the link turns
    assert np.all(oop.peak_torsion <= oop.peak_tilting_moment + 1e-12)
    assert np.all(oop.peak_out_of_plane_bending <= oop.peak_tilting_moment + 1e-12)
    # small against the in-plane stress: the verdicts of the PMMA links do not change
    assert np.all(oop.peak_von_mises < 1.05 * res.peak_stress)
    assert np.all(oop.peak_von_mises >= res.peak_stress)
