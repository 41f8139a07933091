"""Tests of robot.model: pinocchio_model unwraps a RobotModel and passes a pin.Model through."""

from __future__ import annotations

import pinocchio as pin

from pipeweld.robot.description import JOINT_NAMES
from pipeweld.robot.model import pinocchio_model


def test_pinocchio_model_of_a_robot_model_is_the_model_it_holds(paper_robot):
    assert pinocchio_model(paper_robot) is paper_robot.model
    assert isinstance(pinocchio_model(paper_robot), pin.Model)
    assert tuple(pinocchio_model(paper_robot).names[1:]) == JOINT_NAMES


def test_pinocchio_model_of_a_pin_model_is_itself(paper_robot):
    copy = pin.Model(paper_robot.model)
    assert pinocchio_model(copy) is copy
