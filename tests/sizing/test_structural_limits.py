"""StructuralLimits: each criterion against its closed form, and the margins and shortfalls.

The loads are set by hand (one sample, every link along +x: a root bending moment
falling linearly to the tip, a torque about the link axis, an axial compression) so
that each criterion has a textbook value: the von Mises stress of bending plus
Saint-Venant torsion of a solid rectangle (Roark, Table 10.7 case 4), the Euler load
pi^2 E I / (K L)^2 of a fixed-free column (K = 2), the lateral-torsional buckling moment
4.013 sqrt(E I_y G J) / L (Timoshenko & Gere). The deflection criterion is checked on
the recursion's loads of a horizontal arm, against P L^3 / (3 E I) + q L^4 / (8 E I).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.parts.materials import get_material
from pipeweld.robot.link_sections import link_sections
from pipeweld.robot.model import STANDARD_GRAVITY
from pipeweld.sizing.link_loads import LinkLoads, link_loads, outstretched_q
from pipeweld.sizing.out_of_plane import combined_stress
from pipeweld.sizing.structural_limits import (
    BUCKLING,
    CRITERIA,
    STRENGTH,
    VARYING_DEFLECTION,
    Shortfall,
    StructuralLimits,
    link_factors,
)
from pipeweld.sizing.structure import tip_normal_deflection

MOMENT = np.array([3.0, 2.5, 2.0, 1.5, 1.0])  # root bending moments [N m]


def _loads(cfg, moment, torque, compression):
    """One sample, links along +x: M(s) = M (1 - s / L), torque T, axial force -P."""
    L = np.asarray(cfg.robot.lengths)
    s = np.linspace(0.0, 1.0, 3)[None, :] * L[:, None]
    zeros = np.zeros((1, 5, 3))
    oop = np.zeros((1, 5, 2))
    oop[0, :, 0] = torque  # along the link axis e = +x: all torsion, no weak-axis bending
    return LinkLoads(
        stations=s, bending_moment=(moment[:, None] * (1.0 - s / L[:, None]))[None],
        axial_force=zeros - compression[None, :, None], shear_force=zeros,
        end_deflection=np.zeros((1, 5)), end_slope=np.zeros((1, 5)),
        tip_deflection_in_world=np.zeros((1, 2)), joint_effort=np.zeros((1, 6)),
        width=cfg.robot.width, link_angle=np.zeros((1, 5)), joint_force=np.zeros((1, 5, 2)),
        out_of_plane_moment=oop, layer_y=np.zeros(5), sections=link_sections(cfg))


def _factors(cfg, loads, normal=(0.0,)):
    L = np.asarray(cfg.robot.lengths)
    return link_factors(loads, combined_stress(loads), L, np.asarray(normal))


def test_von_mises_factor_is_strength_over_bending_plus_torsion(paper_cfg):
    """sigma = 6 M / (t w^2), tau = 3 T / (8 (a/2)(b/2)^2) (1 + 0.6095 r + ...)."""
    torque = np.array([0.5, 1.0, 0.2, 0.0, 0.8])
    f = _factors(paper_cfg, _loads(paper_cfg, MOMENT, torque, np.zeros(5)))
    w, t = paper_cfg.robot.width, paper_cfg.robot.thickness
    a, b = max(w, t), min(w, t)
    r = b / a
    sigma = 6.0 * MOMENT / (t * w**2)
    tau = (3.0 * torque / (8.0 * (a / 2) * (b / 2) ** 2)
           * (1 + 0.6095 * r + 0.8865 * r**2 - 1.8023 * r**3 + 0.91 * r**4))
    strength = get_material(paper_cfg.structure.material).strength
    expected = strength / np.sqrt(sigma**2 + 3.0 * tau**2)
    np.testing.assert_allclose(f.von_mises, expected, rtol=1e-12)
    assert f.least_von_mises == pytest.approx(expected.min(), rel=1e-12)
    assert math.isinf(f.euler_buckling.min())  # never compressed


def test_buckling_factors_are_euler_and_lateral_torsional_closed_forms(paper_cfg):
    """P_cr = pi^2 E I_min / (2 L)^2 (fixed-free); M_cr = 4.013 sqrt(E I_y G J) / L."""
    compression = np.array([1.0, 3.0, 0.5, 2.0, 4.0])
    f = _factors(paper_cfg, _loads(paper_cfg, MOMENT, np.zeros(5), compression))
    w, t = paper_cfg.robot.width, paper_cfg.robot.thickness
    L = np.asarray(paper_cfg.robot.lengths)
    mat = get_material(paper_cfg.structure.material)
    e = mat.youngs_modulus
    i_min = w * t**3 / 12.0  # t < w: the weak axis
    np.testing.assert_allclose(f.euler_buckling,
                               math.pi**2 * e * i_min / (2.0 * L) ** 2 / compression, rtol=1e-12)
    a, b = max(w, t), min(w, t)
    r = b / a
    j = (a / 2) * (b / 2) ** 3 * (16.0 / 3.0 - 3.36 * r * (1.0 - r**4 / 12.0))  # Roark K
    g = e / (2.0 * (1.0 + mat.poisson_ratio))
    lateral = 4.013 * np.sqrt(e * i_min * g * j) / L / MOMENT
    np.testing.assert_allclose(f.lateral_buckling, lateral, rtol=1e-9)
    np.testing.assert_array_equal(f.buckling, np.minimum(f.lateral_buckling, f.euler_buckling))
    assert f.least_buckling == min(f.lateral_buckling.min(), f.euler_buckling.min())


def test_varying_deflection_of_a_horizontal_arm_is_the_cantilever_closed_form(paper_cfg):
    """Arm straight out, a torch of 10 kg: delta = P L^3 / (3 E I) + q L^4 / (8 E I) down.

    Straight up the same arm only shortens (no deflection), so the range of the deflection
    normal to the pipe is delta times the normal's vertical component.
    """
    cfg = paper_cfg.replace(**{"structure.material": "al6061_t6", "robot.density": 2700.0,
                               "robot.width": 0.3, "robot.thickness": 0.05,
                               "robot.torch_mass": 10.0})
    r = cfg.robot
    q = np.tile(outstretched_q(cfg), (2, 1))
    q[:, 0] += 1.0  # the tip 1 m above the pipe axis
    q[1, 1] = math.pi / 2  # straight up
    loads = link_loads(q, 0 * q, 0 * q, cfg)
    normal = tip_normal_deflection(loads, q, cfg)
    length = sum(r.lengths)
    ei = get_material("al6061_t6").youngs_modulus * r.thickness * r.width**3 / 12.0
    mu_g = r.density * r.width * r.thickness * STANDARD_GRAVITY
    delta = (r.torch_mass * STANDARD_GRAVITY * length**3 / 3.0 + mu_g * length**4 / 8.0) / ei
    radial = np.array([length - cfg.pipe.distance, 1.0])
    n_z = radial[1] / np.linalg.norm(radial)
    np.testing.assert_allclose(normal, [-delta * n_z, 0.0], rtol=1e-9, atol=1e-15)
    f = link_factors(loads, combined_stress(loads), np.asarray(r.lengths), normal)
    assert f.varying_deflection == pytest.approx(delta * n_z, rel=1e-9)
    # held to half of it (the standoff is the range), the arm misses by a factor 2
    half = cfg.replace(**{"weld.standoff": delta * n_z, "structure.deflection_fraction": 0.5})
    limits = StructuralLimits.from_config(half)
    assert limits.varying_deflection == pytest.approx(0.5 * delta * n_z, rel=1e-12)
    assert not limits.holds_deflection(f.varying_deflection)
    short = limits.deflection_shortfall(f.varying_deflection)
    assert short == Shortfall(VARYING_DEFLECTION, f.varying_deflection, limits.varying_deflection)
    assert short.unit == "m" and not short.at_least
    twice = half.replace(**{"weld.standoff": 4.0 * delta * n_z})  # the limit: 2 x the range
    assert StructuralLimits.from_config(twice).deflection_shortfall(f.varying_deflection) is None


def test_limits_come_from_the_config_once(paper_cfg):
    cfg = paper_cfg.replace(**{"structure.target_factor": 3.0, "structure.buckling_factor": 4.0,
                               "structure.deflection_fraction": 0.5, "weld.standoff": 0.004})
    limits = StructuralLimits.from_config(cfg)
    assert limits == StructuralLimits(strength_factor=3.0, buckling_factor=4.0,
                                      varying_deflection=0.5 * 0.004, tip_deflection=0.004)
    assert tuple(limits.thresholds()) == CRITERIA
    assert limits.thresholds() == {STRENGTH: 3.0, BUCKLING: 4.0, VARYING_DEFLECTION: 0.002}
    own = StructuralLimits.from_config(cfg.replace(**{"structure.deflection_limit": 0.02}))
    assert own.tip_deflection == 0.02  # 0 means the standoff


def test_margins_and_shortfalls_name_the_criterion_that_misses_most(paper_cfg):
    """Margins are factor / threshold; a link's shortfall is its smaller margin's criterion."""
    torque = np.array([0.0, 0.0, 0.0, 0.0, 0.4])
    compression = np.array([0.0, 0.0, 0.0, 2.0, 0.0])
    f = _factors(paper_cfg, _loads(paper_cfg, MOMENT, torque, compression), (0.0, 0.003))
    limits = StructuralLimits(strength_factor=float(f.von_mises[4]) / 0.8,
                              buckling_factor=float(f.buckling[3]) / 0.5,
                              varying_deflection=0.001, tip_deflection=0.005)
    margins = limits.link_margins(f)
    expected = np.minimum(f.von_mises / limits.strength_factor,
                          f.buckling / limits.buckling_factor)
    np.testing.assert_array_equal(margins, expected)
    assert margins[4] == pytest.approx(min(0.8, f.buckling[4] / limits.buckling_factor))
    assert margins[3] == pytest.approx(0.5, rel=1e-12)
    for j in range(5):
        short = limits.link_shortfall(f, j)
        if margins[j] >= 1.0:
            assert short is None
            continue
        strength = f.von_mises[j] / limits.strength_factor
        stability = f.buckling[j] / limits.buckling_factor
        criterion = STRENGTH if strength <= stability else BUCKLING
        assert short is not None and (short.criterion, short.link) == (criterion, j + 2)
        assert short.achieved == (f.von_mises[j] if criterion == STRENGTH else f.buckling[j])
    assert limits.link_shortfall(f, 3).constraint == "link5 buckling factor"
    whole = limits.shortfalls(f)
    assert [s.criterion for s in whole] == list(CRITERIA)  # link 6 and link 5 miss
    assert whole[-1] == Shortfall(VARYING_DEFLECTION, 0.003, 0.001)
    assert whole[-1].constraint == "varying tip deflection normal to the pipe"
    assert all(s.link is None for s in whole)
