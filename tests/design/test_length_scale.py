"""The length search against a fine brute-force grid of a known working interval."""

import numpy as np
import pytest

from pipeweld.config.job_config import Config
from pipeweld.design.evaluation import Binding, RoundEvaluation
from pipeweld.design.fixed_point import DesignOutcome, DesignRound
from pipeweld.design.length_scale import reach_scale, scaled_config, search_lengths
from pipeweld.design.parts_choice import PartsChoice


def fake_design(edge: float, top: float = 10.0):
    """Works for edge <= s <= top; the binding says how far below the edge."""
    def run(cfg: Config) -> DesignOutcome:
        s = cfg.robot.link_lengths[0] / 3.22
        ok = edge <= s <= top
        binding = None if ok else Binding("reach", s, edge, "-", True)
        picked = PartsChoice(("",) * 6, ("",) * 5)
        evaluation = RoundEvaluation(picked, ok, binding, (0.0,) * 6, 0.0, {})
        return DesignOutcome((DesignRound(1, cfg, picked, evaluation, None, 0.0),), True, binding)
    return run


@pytest.mark.parametrize("edge", [0.31, 0.452, 0.77, 0.999])
def test_search_finds_the_lower_edge_within_tolerance(edge):
    cfg = Config().replace(**{"design.scale_tolerance": 0.005})
    found = search_lengths(cfg, fake_design(edge))
    grid = np.arange(0.1, 1.0 + 1e-9, 1e-4)
    brute = grid[grid >= edge][0]  # the smallest working factor on a fine grid
    assert found.best is not None
    assert found.best.scale >= edge
    assert found.best.scale - brute <= 0.005 + 1e-4
    assert all(t.outcome.feasible == (t.scale >= edge) for t in found.trials)
    assert found.reach_scale == pytest.approx(reach_scale(cfg), rel=1e-15)


def test_reach_bound_is_the_far_side_of_the_seam():
    cfg = Config()
    s = reach_scale(cfg)
    assert s * sum(cfg.robot.link_lengths) == pytest.approx(
        cfg.pipe.distance + cfg.pipe.diameter / 2 + cfg.weld.standoff, rel=1e-12)
    scaled = scaled_config(cfg, 0.5)
    np.testing.assert_allclose(scaled.robot.link_lengths,
                               0.5 * np.array(cfg.robot.link_lengths), rtol=1e-15)


def test_no_working_factor_reports_the_nearest_trial():
    cfg = Config()
    found = search_lengths(cfg, fake_design(edge=5.0))  # beyond the range's 1.0
    assert found.best is None
    assert found.nearest.scale == pytest.approx(1.0, rel=1e-12)  # least off
    assert [t.scale for t in found.trials] == sorted(t.scale for t in found.trials)
