import numpy as np

from pipeweld.planning.requirements.joint_rate import KEY, JointRate
from pipeweld.planning.requirements.requirement import FAST
from pipeweld.planning.requirements.requirement_set import requirement_set
from tests.planning.requirements.small_arm import clearance, hinge_sample, path_sample, small_cfg


def test_reads_its_key():
    assert requirement_set(small_cfg(**{KEY: 1.5})).of(JointRate).limit == 1.5


def test_the_hinge_acts_from_the_headroom_inside_the_limit():
    rate = JointRate(2.0)
    clear = clearance(small_cfg(), np.zeros((2, 6, 2)) + [[0.0, 1.0]])
    r = np.array([[1.7, -1.9, 0.0, 2.5, 1.8], [0.0, 0.0, 0.0, 0.0, -3.0]])
    (h,) = rate.hinges(hinge_sample(clear, 2, joint_rate=r, headroom=0.1, stiffness=10.0))
    assert h.group == FAST
    np.testing.assert_allclose(h.values, np.maximum(np.abs(r) - 1.8, 0.0) * 10.0)
    assert h.values[0, 0] == 0.0 and h.values[0, 3] > 0.0


def test_the_check():
    clear = clearance(small_cfg(), np.zeros((3, 6, 2)) + [[0.0, 1.0]])
    (check,) = JointRate(2.0).path_checks(
        path_sample(clear, np.zeros((3, 6)), joint_rate=np.array([1.0, 2.0, 2.01])))
    assert list(check.ok) == [True, True, False]
    assert check.valid == "|dq/dphi| <= planner.max_joint_rate 2"
