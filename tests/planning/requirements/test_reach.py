import numpy as np

from pipeweld.geometry.ik import solve_two_link
from pipeweld.planning.requirements.reach import Reach
from tests.planning.requirements.small_arm import clearance, node_measures, path_sample, small_cfg


def test_the_nodes_in_reach_are_the_two_link_annulus():
    # Joint 6 is reachable from joint 4 exactly when |l4 - l5| <= d <= l4 + l5.
    l4, l5 = 1.0, 0.6
    d = np.linspace(0.0, 2.0, 401)
    sol = solve_two_link(np.column_stack([d * 0.6, d * 0.8]), l4, l5, -1.0)
    inside = (d > 0.4 + 1e-9) & (d < 1.6 - 1e-9)
    outside = (d < 0.4 - 1e-9) | (d > 1.6 + 1e-9)
    assert np.all(sol.valid[inside]) and not np.any(sol.valid[outside])
    assert inside.sum() + outside.sum() >= len(d) - 2  # only the two edges left out
    np.testing.assert_array_equal(Reach().node_pass(node_measures(n=len(d), reach=sol.valid)),
                                  sol.valid)


def test_the_path_checks_the_tip_and_the_tool_by_forward_kinematics():
    clear = clearance(small_cfg(), np.zeros((3, 6, 2)) + [[0.0, 1.0]])
    tip, tool = Reach().path_checks(path_sample(
        clear, np.zeros((3, 6)), tip_error=np.array([0.0, 2e-9, 1e-9]),
        tool_error=np.array([0.0, 0.0, 5e-9])))
    assert list(tip.ok) == [True, False, True] and tip.valid == "<= 1e-9 m"
    assert list(tool.ok) == [True, True, False] and tool.valid == "<= 1e-9 rad"
