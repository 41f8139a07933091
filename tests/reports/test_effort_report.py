"""The least-effort section: summary numbers and the report's sentence."""

import dataclasses

import numpy as np
import pytest

from pipeweld.dynamics.planar_effort import effort_weights
from pipeweld.planning.torque_bound import TorqueBound
from pipeweld.reports.effort_report import effort_report, effort_summary


def test_summary_and_sentence_carry_the_bounds(paper_cfg, paper_plan):
    bound = TorqueBound(
        pointwise=np.array([30.0, 1.0, 0.5, 2.0, 3.7]),
        continuous=np.array([32.0, 5.0, 1.0, 2.5, 3.7]),
        weighted_pointwise=40.0,
        weighted_continuous=50.0,
        pointwise_angle=np.zeros(5),
        grid_step=np.radians(4.0),
    )
    peaks = np.array([33.6, 60.0, 30.0, 16.0, 3.7])
    s = effort_summary(paper_cfg, paper_plan, bound, peaks)
    assert s["peak"] == list(peaks) and s["continuous"][0] == 32.0
    np.testing.assert_allclose(s["ratio_to_continuous"][0], 33.6 / 32.0)
    assert s["consistent"] is True and s["objective"] == "torque"
    # the weights the planner's search used, the configuration's own
    assert s["weights"] == [float(w) for w in effort_weights(paper_cfg)]
    text = effort_report(s)
    assert ("peak \\|τ2\\| 33.6 N·m; the best continuous path needs 32.0 N·m; "
            "no pose sequence needs less than 30.0 N·m.") in text  # fmt: skip
    assert "| joint3 | 60.0 | 5.0 | 1.0 | 12.00 |" in text
    # A bound that found no path is reported as missing, not as a number.
    none = TorqueBound(bound.pointwise, np.full(5, np.inf), 40.0, np.inf, np.zeros(5), 0.07)
    s2 = effort_summary(paper_cfg, paper_plan, none, peaks)
    assert s2["continuous"] == [None] * 5 and s2["ratio_to_continuous"] == [None] * 5
    assert "| joint2 | 33.6 | - | 30.0 | - |" in effort_report(s2)


def test_a_path_without_its_search_ladder_has_no_effort_summary(paper_cfg, paper_plan):
    bound = TorqueBound(np.ones(5), np.ones(5), 1.0, 1.0, np.zeros(5), 0.07)
    stand_in = dataclasses.replace(paper_plan, ladder=None)
    with pytest.raises(ValueError, match="no search ladder"):
        effort_summary(paper_cfg, stand_in, bound, np.ones(5))
