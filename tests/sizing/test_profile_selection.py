"""select_profiles: feasible, lightest per link for strength, greedy for the deflection."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from pipeweld.motion.loaded_motion import LoadedMotion
from pipeweld.parts.materials import load_materials
from pipeweld.parts.profiles import load_profiles, slender_wall_limit
from pipeweld.sizing.link_loads import link_loads
from pipeweld.sizing.profile_selection import select_profiles, selection_overrides
from pipeweld.sizing.structural_limits import VARYING_DEFLECTION
from pipeweld.sizing.structure import check_structure


def _trajectory(cfg, n=200, seed=3):
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 20.0, n)
    base = rng.uniform(-1.5, 1.5, size=5)
    q = np.zeros((n, 6))
    q[:, 0] = cfg.pipe.centre_height
    q[:, 1:] = base + 0.4 * np.sin(0.3 * t[:, None] + rng.uniform(0, 6, size=5))
    dq = np.gradient(q, t, axis=0)
    ddq = np.gradient(dq, t, axis=0)
    return LoadedMotion(t=t, q=q, dq=dq, ddq=ddq,
                        effort=link_loads(q, dq, ddq, cfg, stations=3).joint_effort)


def _short_arm(paper_cfg, **more):
    return paper_cfg.replace(**{"robot.link_lengths": [1.2, 1.1, 1.0, 0.9, 0.8],
                                "robot.torch_mass": 3.0, **more})


def _checked(traj, cfg, sel):
    return check_structure(traj, cfg.replace(**selection_overrides(sel)))


def test_strength_choice_holds_and_no_single_lighter_profile_does(paper_cfg):
    """Deflection left loose: each link gets the lightest profile that holds."""
    cfg = _short_arm(paper_cfg, **{"weld.standoff": 1.0, "structure.deflection_fraction": 1.0})
    traj = _trajectory(cfg)
    sel = select_profiles(traj, cfg)
    assert sel.ok and sel.binding is None and not any(sel.slender_walls)
    res = _checked(traj, cfg, sel)
    np.testing.assert_allclose(res.out_of_plane.von_mises_safety_factor, sel.factors.von_mises,
                               rtol=1e-9)
    np.testing.assert_allclose(res.lateral_buckling_factor, sel.factors.lateral_buckling,
                               rtol=1e-9)
    assert np.all(sel.factors.von_mises >= cfg.structure.target_factor)
    assert np.all(np.minimum(sel.factors.lateral_buckling, sel.factors.euler_buckling)
                  >= cfg.structure.buckling_factor)
    assert res.tip_normal_deflection_range == pytest.approx(sel.factors.varying_deflection,
                                                            rel=1e-9)
    L = np.asarray(cfg.robot.lengths)
    table = load_profiles()
    mats = load_materials()  # slender tube walls are left out of the choice
    assert sel.total_mass == pytest.approx(
        sum(table[n].mass_per_metre * length for n, length in zip(sel.names, L, strict=True)),
        rel=1e-12)
    # every lighter profile in place of one chosen link breaks that link (the outboard
    # links' masses are all the link sees), checked by the full structural check
    for j in range(5):
        chosen = table[sel.names[j]].mass_per_metre
        lighter = sorted((p for p in table.values() if p.mass_per_metre < chosen
                          and not (p.closed and p.wall_slenderness
                                   > slender_wall_limit(mats[p.material].strength))),
                         key=lambda p: -p.mass_per_metre)[:2]
        for p in lighter:
            names = list(sel.names)
            names[j] = p.name
            env = max(table[n].depth for n in names), max(table[n].breadth for n in names)
            other = check_structure(traj, cfg.replace(**{
                "robot.profiles": names, "robot.width": env[0], "robot.thickness": env[1]}))
            vm = other.out_of_plane.von_mises_safety_factor[j]
            buckle = min(other.lateral_buckling_factor[j], other.euler_buckling_factor[j])
            assert vm < 2.0 or buckle < 2.0, (j, p.name)


def test_deflection_limit_is_met_by_stiffening(paper_cfg):
    loose = _short_arm(paper_cfg, **{"weld.standoff": 1.0, "structure.deflection_fraction": 1.0})
    traj = _trajectory(loose)
    first = select_profiles(traj, loose)
    limit = 0.5 * first.factors.varying_deflection  # weld.standoff x deflection_fraction
    cfg = _short_arm(paper_cfg, **{"weld.standoff": 1.0, "structure.deflection_fraction": limit})
    sel = select_profiles(traj, cfg)
    assert sel.limits.varying_deflection == pytest.approx(limit, rel=1e-12)
    assert sel.ok, sel.binding
    assert sel.factors.varying_deflection <= limit
    assert sel.total_mass > first.total_mass
    assert _checked(traj, cfg, sel).tip_normal_deflection_range <= limit


def test_paper_lengths_cannot_meet_the_deflection_and_say_by_how_much(paper_cfg):
    traj = _trajectory(paper_cfg, n=120)
    sel = select_profiles(traj, paper_cfg)
    assert not sel.ok
    b = sel.binding
    assert b.criterion == VARYING_DEFLECTION and b.link is None and not b.at_least
    assert b.required == pytest.approx(0.2 * paper_cfg.weld.standoff, rel=1e-12)
    assert b.achieved == pytest.approx(sel.factors.varying_deflection, rel=1e-12)
    assert b.achieved > b.required
    # strength and buckling hold all the same
    assert np.all(sel.factors.von_mises >= 2.0)
    with pytest.raises(ValueError):
        select_profiles(traj, paper_cfg, objective="colour")


def test_effort_mismatch_compares_the_loads_with_the_motion_efforts(paper_cfg):
    cfg = _short_arm(paper_cfg, **{"weld.standoff": 1.0, "structure.deflection_fraction": 1.0})
    same = _trajectory(cfg, n=60)  # its efforts are the recursion's
    assert select_profiles(same, cfg).effort_mismatch < 1e-9
    heavier = same.effort.copy()
    heavier[:, 1] += 12.5  # an actuator the recursion does not carry
    other = dataclasses.replace(same, effort=heavier)
    assert select_profiles(other, cfg).effort_mismatch == pytest.approx(12.5, rel=1e-9)
