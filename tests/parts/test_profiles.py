"""The profile catalogue: section properties against closed forms and a numerical integral."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.exceptions import ConfigError
from pipeweld.parts.materials import load_materials
from pipeweld.parts.profiles import (
    catalogue_data,
    get_profile,
    load_profiles,
    slender_wall_limit,
    solid_rectangle,
)


def _grid_section(h, b, t, n=1200):
    """Midpoint-rule cells of the h x b section (minus the hole for t > 0): y, z, dA."""
    y = (np.arange(n) + 0.5) / n * h - h / 2
    z = (np.arange(n) + 0.5) / n * b - b / 2
    yy, zz = np.meshgrid(y, z, indexing="ij")
    solid = np.ones_like(yy, dtype=bool)
    if t > 0:
        solid = ~((np.abs(yy) < h / 2 - t) & (np.abs(zz) < b / 2 - t))
    return yy[solid], zz[solid], (h / n) * (b / n)


@pytest.mark.parametrize("name", ["al6061_t6_rect_100x50x4", "al6063_t6_sq_20x20x2",
                                  "al6063_t6_rect_120x60x5", "pmma_bar_30x4"])
def test_area_and_second_moments_equal_a_numerical_integral(name):
    p = get_profile(name)
    y, z, da = _grid_section(p.depth, p.breadth, p.wall)
    # cell size h/1200: the wall is resolved to within a cell, ~1/60 of a 2 mm wall in 100 mm
    assert p.area == pytest.approx(y.size * da, rel=2e-3)
    assert p.i_strong == pytest.approx(np.sum(y**2) * da, rel=2e-3)
    assert p.i_weak == pytest.approx(np.sum(z**2) * da, rel=2e-3)
    # the first moment of half the section above the joint axis (shear coefficient)
    upper = y > 0
    q = np.sum(y[upper]) * da
    cut = 2 * p.wall if p.closed else p.breadth
    assert p.shear_coefficient == pytest.approx(q / (p.i_strong * cut), rel=3e-3)


def test_tube_properties_by_hand():
    """50 x 25 x 2 mm: A = 50*25 - 46*21 = 284 mm^2; Bredt with the median line 48 x 23."""
    p = get_profile("al6063_t6_rect_50x25x2")
    assert p.area == pytest.approx(284e-6, rel=1e-12)
    assert p.mass_per_metre == pytest.approx(2700 * 284e-6, rel=1e-12)  # 0.767 kg/m
    assert p.i_strong == pytest.approx((25 * 50**3 - 21 * 46**3) / 12 * 1e-12, rel=1e-12)
    assert p.i_weak == pytest.approx((50 * 25**3 - 46 * 21**3) / 12 * 1e-12, rel=1e-12)
    am, pm = 48 * 23e-6, 2 * (48 + 23) * 1e-3
    assert p.torsion_constant == pytest.approx(4 * am**2 * 2e-3 / pm, rel=1e-12)
    assert p.torsion_modulus == pytest.approx(2 * am * 2e-3, rel=1e-12)
    assert p.z_strong == pytest.approx(p.i_strong / 0.025, rel=1e-12)
    assert p.wall_slenderness == pytest.approx(46 / 2, rel=1e-12)
    assert p.thin_wall_ratio == pytest.approx(2 / 25, rel=1e-12)


def test_bredt_is_close_to_the_exact_thin_square_tube():
    """A thin square tube, a x a x t: J -> a_m^3 t as t/a -> 0 (exact thin-walled value)."""
    p = solid_rectangle(0.1, 0.1, "al6061_t6", 2700.0)
    assert p.torsion_constant == pytest.approx(0.1406 * 0.1**4, rel=2e-3)  # Roark beta(1)
    tube = get_profile("al6061_t6_sq_100x100x3")
    am = 0.097
    assert tube.torsion_constant == pytest.approx(am**3 * 0.003, rel=1e-12)


def test_solid_bar_is_the_paper_section():
    p = get_profile("pmma_bar_30x4")
    w, t = 0.030, 0.004
    assert p.area == pytest.approx(w * t, rel=1e-12)
    assert p.i_strong == pytest.approx(t * w**3 / 12, rel=1e-12)
    assert p.i_weak == pytest.approx(w * t**3 / 12, rel=1e-12)
    assert p.shear_coefficient == pytest.approx(1.5 / (w * t), rel=1e-12)
    assert p.mass_per_metre == pytest.approx(1190 * w * t, rel=1e-12)


def test_catalogue_entries_name_their_source_material_and_estimated_price():
    data = catalogue_data()
    table = load_materials()
    for key, m in data["materials"].items():
        assert m["density"] == table[key].density  # the xacro's copy equals the source
    names = [e["name"] for e in data["profiles"]]
    assert len(names) == len(set(names)) == len(load_profiles())
    for p in load_profiles().values():
        assert p.material in table and p.source
        assert p.price_per_metre is not None and p.price_per_metre > 0
        assert p.depth >= p.breadth  # the strong axis in the arm plane
        assert p.thin_wall_ratio <= 0.15  # Bredt's range
    kinds = {p.kind for p in load_profiles().values()}
    assert kinds == {"bar", "tube"}


def test_slender_wall_limit_follows_en1999():
    assert slender_wall_limit(250e6) == pytest.approx(22.0)
    assert slender_wall_limit(214e6) == pytest.approx(22 * math.sqrt(250 / 214))
    assert get_profile("al6063_t6_rect_100x50x3").wall_slenderness > slender_wall_limit(214e6)
    assert get_profile("al6061_t6_sq_40x40x4").wall_slenderness < slender_wall_limit(276e6)


def test_unknown_profile_names_the_field():
    with pytest.raises(ConfigError, match=r"robot.profiles\[2\].*'no_such'"):
        get_profile("no_such", "robot.profiles[2]")
