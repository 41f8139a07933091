import numpy as np

from pipeweld.geometry.clearance import chain_winding
from pipeweld.planning.requirements.requirement import WINDING
from pipeweld.planning.requirements.winding import Winding
from tests.planning.requirements.small_arm import clearance, hinge_sample, path_sample, small_cfg


def test_a_chain_around_the_pipe_winds_by_the_angles_it_subtends():
    # Round a square about the centre (1.5, 1.2) counter-clockwise: joint 2 at -3 pi / 4,
    # joint 6 at pi, the chain sweeps 7 pi / 4 (not the -pi / 4 between their angles).
    c = np.array([1.5, 1.2])
    corners = c + np.array([[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, 0], [-2, 0]])
    assert abs(chain_winding(corners, c) - 1.75 * np.pi) < 1e-12


def test_the_hinge_and_the_check_on_the_winding_error():
    clear = clearance(small_cfg(), np.zeros((3, 6, 2)) + [[0.0, 1.0]])
    err = np.array([0.0, -2.0 * np.pi, 5e-7])
    (h,) = Winding().hinges(hinge_sample(clear, 3, winding_error=err, stiffness=10.0))
    assert h.group == WINDING
    np.testing.assert_allclose(h.values[:, 0], np.abs(err) * 10.0)
    (check,) = Winding().path_checks(path_sample(clear, np.zeros((3, 6)), winding_error=err))
    assert list(check.ok) == [True, False, True]
