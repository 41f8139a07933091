"""The mounted motors' pull-out curves as the moves' speed-dependent effort limits."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.cycle.motor_limits import pullout_effort_limit
from pipeweld.cycle.plan import plan_cycle
from pipeweld.dynamics.rigid_body import rnea_effort
from pipeweld.motion.time_law import time_law_from_config
from pipeweld.parts.motors import motors_by_name
from pipeweld.robot.model import load_model

MOTORS = ["NEMA17-0.59Nm", "NEMA34-12Nm-CL", "NEMA34-12Nm-CL", "NEMA34-9.0Nm-CL",
          "NEMA23-3.0Nm", "NEMA23-1.26Nm"]


def _by_hand(cfg, speed):
    """Pull-out torque at G w, times G eta, over the safety factor (q1: through the screw)."""
    m = cfg.motors
    out = np.empty_like(speed)
    for j, name in enumerate(MOTORS):
        motor = motors_by_name()[name]
        g, eta = m.gear_ratios[j], m.efficiencies[j]
        if j == 0:
            per_rate, per_torque = 2 * math.pi * g / m.screw_lead, 2 * math.pi * g * eta * (
                m.screw_efficiency) / m.screw_lead
        else:
            per_rate, per_torque = g, g * eta
        out[:, j] = motor.pullout_torque_at(per_rate * speed[:, j]) * per_torque
    return out / m.safety_factor


def test_no_mounted_motor_no_limit_and_the_curve_through_the_gearing(paper_cfg):
    assert pullout_effort_limit(paper_cfg) is None
    cfg = paper_cfg.replace(**{"robot.actuators": MOTORS})
    speed = np.abs(np.random.default_rng(3).normal(scale=0.3, size=(50, 6)))
    np.testing.assert_allclose(pullout_effort_limit(cfg)(speed), _by_hand(cfg, speed),
                               rtol=1e-12)
    some = paper_cfg.replace(**{"robot.actuators": ["", *MOTORS[1:]]})
    assert np.isinf(pullout_effort_limit(some)(speed)[:, 0]).all()


@pytest.mark.slow
def test_the_unwind_slows_to_keep_the_mounted_motors_pull_out_torque(paper_cfg):
    from pipeweld.planning.planner import plan_weld_path

    cfg = paper_cfg.replace(**{"robot.actuators": MOTORS})
    model = load_model(cfg).model
    path = plan_weld_path(cfg)
    law = time_law_from_config(cfg)
    plan = plan_cycle(cfg, path.joint_path, law, model)
    free = plan_cycle(cfg.replace(**{"robot.actuators": []}), path.joint_path, law, model)
    move = plan.phase("unwind").motion
    s = move.states(np.linspace(0.0, move.duration, 20001))
    tau = np.abs(rnea_effort(model, s.q, s.dq, s.ddq))
    assert (tau <= 1.005 * _by_hand(cfg, np.abs(s.dq))).all()
    assert move.duration > 1.5 * free.phase("unwind").motion.duration  # the curve binds
