"""design/merit: the least safety margin by hand, the price from the catalogue's numbers."""

from __future__ import annotations

import math

import pytest

from pipeweld.config.loading import load_config
from pipeweld.design.merit import (
    USD_PER_EUR,
    DesignPrice,
    LeastMargin,
    design_price,
    least_margin,
)

LIMITS = {"motor_factor": 2.0, "gearbox_factor": 1.0, "inertia_ratio": 10.0,
          "link_factor": 3.0, "buckling_factor": 2.5, "varying_deflection": 1e-3}


def _pair(m: LeastMargin | None) -> tuple[float, str] | None:
    return None if m is None else (m.value, m.check)


def test_least_margin_is_the_smallest_clearance_of_every_criterion():
    checks = {"motor_factor": 2.6, "gearbox_factor": 1.5, "inertia_ratio": 8.0,
              "link_factor": 9.0, "buckling_factor": 4.0, "varying_deflection": 0.9e-3,
              "actuators_mass": 3.0}
    # by hand: 2.6/2 = 1.3, 1.5/1 = 1.5, 10/8 = 1.25, 9/3 = 3, 4/2.5 = 1.6, 1/0.9 = 1.11
    assert _pair(least_margin(checks, LIMITS)) == (pytest.approx(1.0 / 0.9),
                                                   "varying_deflection")
    checks["varying_deflection"] = 0.5e-3  # 2.0: the inertia ratio binds, 1.25
    assert _pair(least_margin(checks, LIMITS)) == (pytest.approx(1.25), "inertia_ratio")
    checks["gearbox_factor"] = 0.8  # a failing check: below 1
    assert _pair(least_margin(checks, LIMITS)) == (pytest.approx(0.8), "gearbox_factor")


def test_a_criterion_without_a_finite_margin_takes_no_part():
    checks = {"motor_factor": 3.0, "gearbox_factor": math.inf, "inertia_ratio": 0.0,
              "varying_deflection": None}
    assert least_margin(checks, LIMITS) == LeastMargin(1.5, "motor_factor")
    assert least_margin({"gearbox_factor": math.inf}, LIMITS) is None
    assert least_margin({}, LIMITS) is None


def test_the_price_is_the_catalogues_list_prices_in_usd():
    acts = ["NEMA23-1.26Nm", *["NEMA23-1.26Nm+EG23-10"] * 5]
    profiles = ["pmma_bar_20x3"] * 5
    cfg = load_config(None, {"robot.actuators": acts, "robot.profiles": profiles,
                             "robot.width": 0.02, "robot.thickness": 0.003})
    # motors.yaml: 19 USD a motor; gearboxes.yaml: EG23-10 60 USD; profiles.yaml: PMMA
    # 10 EUR/kg at 1190 kg/m^3, 20 x 3 mm
    profile_eur = sum(10.0 * 1190.0 * 0.020 * 0.003 * L for L in cfg.robot.link_lengths)
    expected = 6 * 19.0 + 5 * 60.0 + USD_PER_EUR * profile_eur
    got = design_price(cfg)
    assert got is not None and got.estimated
    assert got.usd == pytest.approx(expected, rel=1e-12)


def test_an_unpriced_part_leaves_the_design_unpriced():
    acts = ["NEMA23-1.26Nm", "NEMA17-0.59Nm+CSG-14-50", *["NEMA23-1.26Nm+EG23-10"] * 4]
    assert design_price(load_config(None, {"robot.actuators": acts})) is None


def test_the_results_check_themselves():
    with pytest.raises(ValueError, match="least margin"):
        LeastMargin(math.inf, "motor_factor")
    with pytest.raises(ValueError, match="price"):
        DesignPrice(-1.0, False)
