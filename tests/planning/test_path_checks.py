"""The pre-check's geometric limits by hand, and the path check on hand-made paths."""

import math

import numpy as np
import pytest

from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.seam import seam_angles, seam_from_config
from pipeweld.planning.path_checks import check_geometry, check_joint_path
from tests.planning.path_support import small_path
from tests.planning.requirements.small_arm import small_cfg

PHI = np.linspace(0.7, 2.3, 801)


def _precheck(**overrides):
    cfg = small_cfg(**overrides)
    seam = seam_from_config(cfg)
    check_geometry(cfg, seam, seam_angles(seam, math.radians(1.0)))


def test_the_small_arm_passes_the_pre_check():
    _precheck()


def test_joint_2_within_the_pipe_margin():
    # Joint 2 at 0.32 m from a 0.3 m pipe: a gap of 0.02 m, below the 0.05 m margin.
    with pytest.raises(InfeasiblePath, match="joint 2") as info:
        _precheck(**{"pipe.distance": 0.32, "robot.plinth_travel": (0.0, 10.0)})
    assert info.value.valid == "pipe.distance >= 0.35 m"


def test_the_wrist_circle_below_the_floor_margin():
    # The wrist circle's bottom is h - 0.905 m; less half a link it must keep 0.05 m.
    h = 0.9
    with pytest.raises(InfeasiblePath, match="below the floor margin") as info:
        _precheck(**{"pipe.centre_height": h})
    assert info.value.value == pytest.approx(h - 0.905 - 0.05)
    assert info.value.valid == "pipe.centre_height >= 1.005 m"
    assert info.value.phi == pytest.approx(1.5 * math.pi)


def test_link_6_through_an_in_plane_column():
    # In plane, link 6 needs d - 0.905 >= plinth_margin + width = 0.15 m.
    with pytest.raises(InfeasiblePath, match="plinth column") as info:
        _precheck(**{"construction.kind": "coplanar", "pipe.distance": 1.0})
    assert "plinth_margin + robot.width" in str(info.value)
    assert info.value.valid == "pipe.distance >= 1.055 m"


def test_out_of_reach():
    with pytest.raises(InfeasiblePath, match="out of reach"):
        _precheck(**{"pipe.distance": 3.5})


def test_the_hand_made_path_passes_and_its_numbers_are_its_own():
    cfg = small_cfg()
    path = small_path(cfg)
    check = check_joint_path(cfg, path, 0, PHI)
    assert check.failure is None
    q = path.evaluate(PHI).q
    rate = np.abs(np.diff(q[:, 1:], axis=0) / np.diff(PHI)[:, None]).max()
    assert check.max_joint_rate == pytest.approx(rate, rel=1e-12)
    assert check.min_clearance == pytest.approx(path.clearances(PHI).pipe_min.min(), rel=1e-12)
    assert check.max_tip_error < 1e-12


def test_a_path_within_the_pipe_margin_fails_where_it_first_breaks_it():
    path = small_path()
    clear = path.clearances(PHI).pipe_min
    margin = float(np.quantile(clear, 0.3))
    cfg = small_cfg(**{"planner.clearance_margin": margin})
    failure = check_joint_path(cfg, path, 0, PHI).failure
    first = int(np.argmax(clear < margin))
    assert failure is not None and failure.reason == "link 2..5 too close to the pipe"
    assert failure.phi == PHI[first] and failure.value == clear[first]


def test_a_path_too_fast_or_wound_otherwise_fails():
    path = small_path()
    cfg = small_cfg(**{"planner.max_joint_rate": 0.5})
    failure = check_joint_path(cfg, path, 0, PHI).failure
    assert failure is not None and "too fast" in failure.reason
    wound = check_joint_path(small_cfg(), path, 1, PHI).failure
    assert wound is not None and "wound" in wound.reason
    assert wound.value == pytest.approx(-2.0 * math.pi) and wound.phi == PHI[0]


def test_the_first_requirement_in_order_is_reported():
    # Both the singularity (0.5 x 0.9 > 0.331) and the pipe margin fail: the singularity first.
    path = small_path()
    cfg = small_cfg(**{"planner.min_elbow_sine": 0.9, "planner.clearance_margin": 5.0})
    failure = check_joint_path(cfg, path, 0, PHI).failure
    assert failure is not None and "singularity" in failure.reason
    assert failure.valid == "|sin theta5| >= 0.45"
