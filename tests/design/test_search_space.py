"""The search space: derived and configured ranges, and bad ranges refused with exit 2."""

from __future__ import annotations

import pytest

from pipeweld.cli import main
from pipeweld.config.loading import load_config
from pipeweld.design.search_space import SearchSpace, Variables, candidate_config


def test_derived_ranges_follow_the_configured_arm():
    cfg = load_config(None, {})
    space = SearchSpace.of(cfg)
    assert space.distance == pytest.approx((0.3 * cfg.pipe.distance, cfg.pipe.distance))
    lo, hi = cfg.design.length_scale_range
    for (a, b), v in zip(space.lengths[:4], cfg.robot.link_lengths[:4], strict=True):
        assert (a, b) == pytest.approx((lo * v, hi * v))
    assert space.lengths[4][0] >= cfg.torch.length + cfg.torch.stickout


def test_configured_ranges_and_a_candidate():
    ranges = [[0.3, 0.6]] * 5
    cfg = load_config(None, {"design.distance_range": [0.5, 0.9],
                             "design.link_length_ranges": ranges})
    space = SearchSpace.of(cfg)
    assert space.free() == {"distance": (0.5, 0.9), **{f"L{i}": (0.3, 0.6) for i in range(2, 7)}}
    v = space.variables({"distance": 0.75, "L2": 0.5, "L3": 0.4, "L4": 0.35, "L5": 0.3,
                         "L6": 0.32})
    c = candidate_config(cfg, v)
    assert c.pipe.distance == 0.75 and c.robot.link_lengths == (0.5, 0.4, 0.35, 0.3, 0.32)
    assert v == Variables(0.75, (0.5, 0.4, 0.35, 0.3, 0.32))


@pytest.mark.parametrize(("override", "field"), [
    ("design.distance_range=[2.0,1.0]", "design.distance_range"),
    ("design.distance_range=[1.0]", "design.distance_range"),
    ("design.link_length_ranges=[[0.3,0.6],[0.3,0.6],[0.6,0.3],[0.3,0.6],[0.3,0.6]]",
     "design.link_length_ranges[2]"),
    ("design.link_length_ranges=[[0.3,0.6]]", "design.link_length_ranges"),
    ("design.trials=0", "design.trials"),
    # link 6's whole range no longer than the torch (0.25 m) and its stickout (0.015 m):
    # every candidate would be an invalid configuration
    ("design.link_length_ranges=[[0.3,0.6],[0.3,0.6],[0.3,0.6],[0.3,0.6],[0.1,0.26]]",
     "design.link_length_ranges[4]"),
    ("design.length_scale_range=[0.05,0.1]", "design.length_scale_range"),  # L6 <= 0.23 m
])
def test_bad_ranges_are_exit_2_naming_the_field(override, field, tmp_path, capsys):
    status = main(["design", "--optimize", "--quiet", "--set", override,
                   "-o", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1 and field + ":" in err[0], err
    assert not (tmp_path / "out").exists()


def test_an_l6_range_that_reaches_beyond_the_torch_is_kept():
    torch = 0.25 + 0.015  # the paper's torch.length + torch.stickout [m]
    cfg = load_config(None, {"design.link_length_ranges": [[0.3, 0.6]] * 4 + [[0.1, 0.27]]})
    assert cfg.torch.length + cfg.torch.stickout == pytest.approx(torch)
    assert SearchSpace.of(cfg).lengths[4] == (0.1, 0.27)


def test_dask_options_need_optimize(tmp_path, capsys):
    assert main(["design", "--workers", "2", "-o", str(tmp_path / "o")]) == 2
    assert "--optimize" in capsys.readouterr().err


def test_the_side_is_a_categorical_of_a_stacked_arm_fixed_for_a_coplanar_one():
    from optuna.distributions import CategoricalDistribution

    stacked = SearchSpace.of(load_config(None, {"construction.side": "-y"}))
    assert stacked.sides == ("+y", "-y")
    assert stacked.distributions()["side"] == CategoricalDistribution(("+y", "-y"))
    # the configured arm first, with its own side
    assert stacked.start(load_config(None, {"construction.side": "-y"}))["side"] == "-y"
    coplanar = load_config(None, {"construction.kind": "coplanar", "construction.side": "-y"})
    space = SearchSpace.of(coplanar)
    assert space.sides == ("-y",) and "side" not in space.distributions()
    assert "side" not in space.start(coplanar)
    assert space.variables({}).side == "-y"


def test_the_candidates_side_goes_into_its_configuration():
    cfg = load_config(None, {})
    v = Variables(0.75, (0.5, 0.4, 0.35, 0.3, 0.32), "-y")
    assert candidate_config(cfg, v).construction.side == "-y"
    assert candidate_config(cfg, Variables(0.75, v.lengths, "+y")).construction.side == "+y"
    assert SearchSpace.of(cfg).variables({"side": "-y"}).side == "-y"
