import numpy as np
import pytest

from pipeweld.geometry.ik import solve_two_link
from pipeweld.planning.requirements.requirement import SINGULAR
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.planning.requirements.singularity import KEY, ElbowSingularity
from tests.planning.requirements.small_arm import (
    clearance,
    hinge_sample,
    node_measures,
    path_sample,
    small_cfg,
)


def test_the_thresholds_are_named_multiples_of_one_key():
    s = requirement_set(small_cfg(**{"planner.min_elbow_sine": 0.1})).of(ElbowSingularity)
    assert s.keys == (KEY,)
    assert (s.search_sine, s.penalty_sine, s.smoothing_sine, s.check_sine) == (
        0.1, 0.2, 0.2, 0.05)
    assert (s.SEARCH, s.PENALTY, s.SMOOTHING, s.CHECK) == (1.0, 2.0, 2.0, 0.5)


def test_the_node_margin_is_the_elbow_sine_of_the_two_link_closed_form():
    # Joint 6 at distance d from joint 4: cos theta5 = (d^2 - l4^2 - l5^2) / (2 l4 l5).
    l4, l5 = 1.0, 0.8
    d = np.linspace(0.25, 1.79, 300)
    sol = solve_two_link(np.column_stack([d, np.zeros_like(d)]), l4, l5, 1.0)
    sine = np.sqrt(1.0 - ((d**2 - l4**2 - l5**2) / (2 * l4 * l5)) ** 2)
    np.testing.assert_allclose(np.abs(sol.elbow_sine), sine, atol=1e-9)
    s = ElbowSingularity(0.3)
    m = node_measures(n=len(d), elbow_sine=sol.elbow_sine)
    np.testing.assert_array_equal(s.node_pass(m), sine >= 0.3)
    assert 0 < s.node_pass(m).sum() < len(d)


def test_the_hinge_and_the_check():
    s = ElbowSingularity(0.1)
    clear = clearance(small_cfg(), np.zeros((3, 6, 2)) + [[0.0, 1.0]])
    sine = np.array([0.05, 0.15, -0.3])
    (h,) = s.hinges(hinge_sample(clear, 3, elbow_sine=sine, reach=np.array([True, True, False])))
    assert h.group == SINGULAR
    np.testing.assert_allclose(h.values[:, 0], [0.15 * 100.0, 0.05 * 100.0, 100.0])
    (check,) = s.path_checks(path_sample(clear, np.zeros((3, 6)), elbow_sine=sine))
    np.testing.assert_array_equal(check.ok, [True, True, True])  # the check's 0.05
    assert check.valid == "|sin theta5| >= 0.05"
    (fails,) = s.path_checks(path_sample(clear, np.zeros((3, 6)),
                                         elbow_sine=np.array([0.049, 0.2, 0.3])))
    assert list(fails.ok) == [False, True, True]
    assert fails.value[0] == pytest.approx(0.049)
