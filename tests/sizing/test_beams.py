"""Tests of sizing.beams: cantilever closed forms vs integration, buckling vs hand values."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.parts.materials import get_material
from pipeweld.sizing.beams import (
    cantilever_end_deflection,
    euler_buckling_load,
    lateral_buckling_moment,
    torsion_constant,
)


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


def test_buckling_formulas_against_hand_values():
    # Saint-Venant J = beta a b^3, tabulated beta: 0.141 (a/b = 1), 0.229 (2), 0.281 (4)
    for ratio, beta in ((1.0, 0.141), (2.0, 0.229), (4.0, 0.281)):
        assert torsion_constant(ratio * 0.01, 0.01) == pytest.approx(beta * ratio * 1e-8, rel=1e-2)
    pmma = get_material("pmma")
    w, t, L = 0.03, 0.004, 3.22
    ei_y = pmma.youngs_modulus * w * t**3 / 12
    assert euler_buckling_load(L, w, t, pmma) == pytest.approx(math.pi**2 * ei_y / (4 * L**2))
    gj = pmma.youngs_modulus / (2 * 1.37) * torsion_constant(w, t)
    assert lateral_buckling_moment(L, w, t, pmma) == pytest.approx(4.013 * math.sqrt(ei_y * gj) / L)
