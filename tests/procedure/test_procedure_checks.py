"""The groove checks: each refusal names its field, the example passes."""

from __future__ import annotations

import dataclasses
import math

import pytest

from pipeweld.config.job_config import config_from_dict
from pipeweld.exceptions import ConfigError
from pipeweld.procedure.procedure_checks import check_pass_radii, check_procedure
from tests.procedure_support import example_config, example_data


def test_the_example_and_the_paper_pass(paper_cfg):
    check_procedure(example_config())
    check_procedure(paper_cfg)  # no procedure, nothing to check


def _scaled_speeds(factor: float, passes: range):
    data = example_data()
    for k in passes:
        for s in data["procedure"]["passes"][k]["sectors"]:
            s["travel_speed"] *= factor
    return config_from_dict(data)


def test_a_groove_the_beads_cannot_fill():
    cfg = _scaled_speeds(2.0, range(5))  # half the bead areas: 22.8 of 43.6 mm^2
    with pytest.raises(ConfigError) as info:
        check_procedure(cfg)
    assert info.value.field == "procedure.passes"
    # the areas by hand: groove g t + (t - f)^2 tan(beta), crown 2/3 w_cap r
    t, f, g, tb = 0.0127, 0.0013, 0.0010, math.tan(0.1745)
    crown = 2 / 3 * (g + 2 * (t - f) * tb + 2 * 0.0015) * 0.0015
    total = g * t + (t - f) ** 2 * tb + crown
    assert f"of its {total * 1e6:.4g} mm^2" in str(info.value)
    assert f"with {crown * 1e6:.4g} mm^2" in str(info.value)
    assert "beads that fill the groove: they deposit " in str(info.value)
    check_procedure(_scaled_speeds(45.51 / (0.91 * 43.63), range(5)))  # 91 %: passes


def test_beads_that_overfill_below_the_cap_are_refused():
    cfg = _scaled_speeds(0.5, range(2, 4))  # the fills twice as large: past the crown
    with pytest.raises(ConfigError) as info:
        check_procedure(cfg)
    assert info.value.field == "procedure.passes[4]"
    assert "above the pass below it" in str(info.value)


@pytest.mark.parametrize(("width", "field", "shown"), [
    (0.006, "procedure.passes[4]", "8.019 mm wide"),  # the cap: 5.02 + 2 x 1.5 mm
    # fill 1's top at 10.64 mm (26.0 mm^2 laid): 1.0 + 2 (10.64 - 1.3) tan(10 deg) mm
    (0.004, "procedure.passes[2]", "4.292 mm wide"),
])
def test_a_layer_wider_than_one_bead_is_refused(width, field, shown):
    cfg = example_config(max_bead_width=width)
    with pytest.raises(ConfigError) as info:
        check_procedure(cfg)
    assert info.value.field == field
    assert shown in str(info.value), str(info.value)
    assert "beads side by side" in str(info.value) and "no weld head" in str(info.value)


def test_a_wall_as_thick_as_the_pipe_radius_is_refused():
    cfg = example_config()
    small = dataclasses.replace(cfg, pipe=dataclasses.replace(cfg.pipe, diameter=0.025))
    with pytest.raises(ConfigError) as info:
        check_procedure(small)
    assert info.value.field == "procedure.joint.wall_thickness"


def test_pass_radii_inside_the_bore_or_not_rising_are_refused():
    check_pass_radii((0.49, 0.50, 0.51), 0.48)
    with pytest.raises(ConfigError) as info:
        check_pass_radii((0.48, 0.50), 0.48)
    assert info.value.field == "procedure.passes[0]" and "outside the bore" in str(info.value)
    with pytest.raises(ConfigError) as info:
        check_pass_radii((0.49, 0.50, 0.50), 0.48)
    assert info.value.field == "procedure.passes[2]"


@pytest.mark.parametrize(("stickout", "refused"), [(0.002, True), (0.0076, False),
                                                   (0.0074, True)])
def test_a_nozzle_that_would_enter_the_groove_is_refused(stickout, refused):
    """The root's tip is 2.49 mm below the surface (pass_radii): with 5 mm of torch margin
    the nozzle needs a stickout of at least 7.49 mm."""
    from pipeweld.procedure.groove import pass_radii

    cfg = example_config().replace(**{"torch.stickout": stickout})
    root = pass_radii(cfg, cfg.procedure)[0]
    needed = cfg.pipe.radius + cfg.planner.torch_margin - root  # the least stickout [m]
    assert (stickout < needed) == refused  # the parameters straddle the limit
    if not refused:
        check_procedure(cfg)
        return
    with pytest.raises(ConfigError) as caught:
        check_procedure(cfg)
    assert caught.value.field == "procedure.passes[0]"
    assert caught.value.value == pytest.approx(root + stickout, abs=1e-15)
