"""Tests of sizing.section_sizing: bisection against closed forms, sample selection."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.parts.materials import get_material
from pipeweld.sizing.beams import euler_buckling_load, lateral_buckling_moment
from pipeweld.sizing.link_loads import link_loads, outstretched_q
from pipeweld.sizing.out_of_plane import combined_stress
from pipeweld.sizing.section_sizing import (
    buckling_factors,
    section_scale_for_stability,
    solve_width,
    width_for_deflection,
    width_for_stress,
    worst_samples,
)


def test_solve_width_against_a_closed_form_metric():
    """metric(w) = c / w^2 reaches the limit at w = sqrt(c / limit); out of bracket: lo, inf."""
    calls = []

    def metric(w):
        calls.append(w)
        return 3.0 / w**2

    w = solve_width(metric, 12.0, 0.4, rel_tol=1e-9)
    assert w == pytest.approx(0.5, rel=1e-9) and 3.0 / w**2 <= 12.0
    assert len(calls) < 60
    assert solve_width(metric, 1e12, 0.4) == pytest.approx(0.4e-3)  # already the smallest
    assert solve_width(metric, 1e-12, 0.4) == math.inf  # not even at 1000 x


def test_worst_samples_keep_the_worst_of_every_criterion():
    rng = np.random.default_rng(21)
    stress = rng.uniform(size=(500, 5, 4))
    tip = rng.uniform(size=500)
    sel = worst_samples(stress, tip, keep=3)
    per_link = stress.max(axis=2)
    expected = set(np.argsort(tip)[-3:])
    for j in range(5):
        expected |= set(np.argsort(per_link[:, j])[-3:])
    assert set(sel.tolist()) == expected
    assert np.all(np.diff(sel) > 0)


def test_buckling_factors_by_hand(paper_cfg):
    r = paper_cfg.robot
    mat = get_material("pmma")
    rng = np.random.default_rng(22)
    q = rng.uniform(-np.pi, np.pi, size=(5, 6))
    q[:, 0] = paper_cfg.pipe.centre_height
    loads = link_loads(q, 0 * q, 0 * q, paper_cfg, stations=6)
    L = np.asarray(r.lengths)
    lateral, euler = buckling_factors(loads, L)
    for j in range(5):
        m_peak = np.abs(loads.bending_moment[:, j]).max()
        assert lateral[j] == pytest.approx(
            float(lateral_buckling_moment(L[j], r.width, r.thickness, mat)) / m_peak, rel=1e-12)
        comp = max(0.0, -loads.axial_force[:, j].min())
        p_cr = float(euler_buckling_load(L[j], r.width, r.thickness, mat))
        assert euler[j] == (pytest.approx(p_cr / comp, rel=1e-12) if comp > 0 else math.inf)


def test_widths_meet_their_limits_exactly(paper_cfg):
    """At the width found the metric sits at the limit: just above it fails, at it passes."""
    cfg = paper_cfg.replace(**{"robot.torch_mass": 0.8})
    q = np.stack([outstretched_q(cfg)] * 2)
    q[1, 1:] = [0.6, -0.4, 0.3, 0.2, -0.5]
    z = np.zeros_like(q)
    e_mod = get_material("pmma").youngs_modulus
    w = width_for_stress(q, z, z, cfg, e_mod, 10e6)
    loads = link_loads(q, z, z, cfg, w, e_mod)
    stress = combined_stress(loads).von_mises.max()
    assert stress <= 10e6
    assert stress == pytest.approx(10e6, rel=1e-5)
    w = width_for_deflection(q, z, z, cfg, e_mod, 0.005)
    tip = link_loads(q, z, z, cfg, w, e_mod, stations=3).tip_deflection_in_world
    assert np.linalg.norm(tip, axis=-1).max() == pytest.approx(0.005, rel=1e-5)
    k = section_scale_for_stability(q, z, z, cfg, get_material("pmma"), 2.0)
    r = cfg.robot
    loads = link_loads(q, z, z, cfg, k * r.width, e_mod, None, k * r.thickness)
    lat, eul = buckling_factors(loads, np.asarray(r.lengths))
    assert min(lat.min(), eul.min()) == pytest.approx(2.0, rel=1e-5)
