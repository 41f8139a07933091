import numpy as np

from pipeweld.planning.requirements.joint_limits import JointLimits
from pipeweld.planning.requirements.requirement_set import requirement_set
from tests.planning.requirements.small_arm import clearance, cycle_sample, path_sample, small_cfg


def test_reads_its_keys():
    lim = requirement_set(small_cfg(**{"robot.joint_limit": 3.0})).of(JointLimits)
    assert (lim.limit, lim.travel) == (3.0, (0.0, 10.0))


def test_the_path_and_cycle_checks_by_hand():
    lim = JointLimits(2.0, (0.5, 1.5))
    q = np.array([[1.0, 0.0, 1.9, -1.0, 0.0, 0.0],
                  [1.0, 0.0, 0.0, -2.1, 0.0, 0.0],
                  [1.6, 0.0, 0.0, 0.0, 0.0, 0.0]])
    clear = clearance(small_cfg(), np.zeros((3, 6, 2)) + [[0.0, 1.0]])
    (path,) = lim.path_checks(path_sample(clear, q))
    assert list(path.ok) == [True, False, True]
    np.testing.assert_allclose(path.value, [1.9, 2.1, 0.0])
    revolute, plinth = lim.cycle_checks(cycle_sample(clear, q, np.ones(3)))
    assert list(revolute.ok) == [True, False, True]
    assert list(plinth.ok) == [True, True, False]
    np.testing.assert_allclose(plinth.value, [0.5, 0.5, -0.1], atol=1e-12)
