"""Tests of sizing.motors: drive-train conversions, selection, the ratio search."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from pipeweld.motion.loaded_motion import LoadedMotion
from pipeweld.parts.motors import RAD_S_TO_RPM, StepperMotor
from pipeweld.reports.motor_report import motor_report_markdown
from pipeweld.robot.model import STANDARD_GRAVITY
from pipeweld.sizing.link_loads import link_loads, outstretched_q
from pipeweld.sizing.motors import (
    drive_train,
    motor_margin,
    size_joint,
    size_motors,
)


def _motor(name, holding, curve=(0.9, 0.8, 0.5), rpm=(0.0, 100.0, 500.0)):
    return StepperMotor(name=name, frame="NEMA 23", manufacturer="test", part_number=name,
                        holding_torque=holding, rated_current=1.0, mass=holding,
                        driver_voltage=24.0, pullout_rpm=rpm,
                        pullout_torque=tuple(c * holding for c in curve),
                        pullout_source="estimate", datasheet="none")


def test_drive_train_conserves_power(paper_cfg):
    """Motor power * efficiency = joint power, for the gearboxes and the lead screw."""
    rng = np.random.default_rng(3)
    cfg = paper_cfg.replace(**{"motors.gear_ratios": list(rng.uniform(1, 200, 6)),
                               "motors.efficiencies": list(rng.uniform(0.3, 1.0, 6)),
                               "motors.screw_lead": 0.01, "motors.screw_efficiency": 0.4})
    for j in range(1, 7):
        d = drive_train(cfg, j)
        effort, rate = rng.uniform(1, 50), rng.uniform(0.01, 0.2)
        motor_power = effort * d.torque_per_effort * rate * d.speed_per_rate
        eta = cfg.motors.efficiencies[j - 1] * (0.4 if j == 1 else 1.0)
        assert motor_power * eta == pytest.approx(effort * rate, rel=1e-12)
    # the screw: one carriage lead per screw turn, G motor turns per screw turn
    d1 = drive_train(cfg, 1)
    assert d1.speed_per_rate * 0.01 == pytest.approx(2 * math.pi * cfg.motors.gear_ratios[0])


def test_smallest_fitting_motor_is_chosen(paper_cfg):
    cfg = paper_cfg.replace(**{"motors.gear_ratios": [1.0] * 6, "motors.efficiencies": [1.0] * 6,
                               "motors.safety_factor": 2.0})
    cat = (_motor("a", 1.0), _motor("b", 2.0), _motor("c", 4.0))
    t = np.linspace(0, 10, 101)
    rate = np.full(101, 50.0 / RAD_S_TO_RPM)  # 50 rpm: pull-out 0.85 * holding
    # needs 2 * 0.8 = 1.6 N m running -> b gives 0.85*2 = 1.7; holding 2*0.5 = 1 <= 2
    res = size_joint(3, t, np.full(101, 0.8), rate, 0.5, cfg, cat)
    assert res.motor == "b"
    assert res.margin == pytest.approx(1.7 / 0.8)
    assert res.peak_effort == pytest.approx(0.8) and res.rms_effort == pytest.approx(0.8)
    # holding drives the choice when it is the larger need
    res = size_joint(3, t, np.full(101, 0.1), rate, 1.5, cfg, cat)
    assert res.motor == "c" and res.margin == pytest.approx(4.0 / 1.5)


def test_none_fits_reports_the_ratio_needed(paper_cfg):
    cfg = paper_cfg.replace(**{"motors.gear_ratios": [1.0, 10.0, 1, 1, 1, 1],
                               "motors.efficiencies": [1.0] * 6, "motors.safety_factor": 2.0})
    cat = (_motor("a", 1.0), _motor("b", 2.0))
    t = np.linspace(0, 10, 101)
    effort = 50.0 * np.sin(t)  # joint torque [N m]
    rate = np.full(101, 0.1)  # [rad/s]
    res = size_joint(2, t, effort, rate, 20.0, cfg, cat)
    assert res.motor is None and "none fits, need ratio >=" in res.verdict
    g = res.required_ratio
    motor = {m.name: m for m in cat}[res.required_ratio_motor]
    torque, speed = np.abs(effort) / g, rate * g
    assert motor_margin(motor, torque, speed, 20.0 / g) == pytest.approx(2.0, rel=1e-5)
    assert motor_margin(motor, torque * 1.01, speed / 1.01, 20.0 / g * 1.01) < 2.0
    exact = 50.0 * math.sqrt((5.0 - math.sin(20.0) / 4.0) / 10.0)  # RMS of 50 sin t on [0, 10]
    assert res.rms_effort == pytest.approx(exact, rel=1e-3)


def test_holding_effort_of_the_outstretched_arm(paper_cfg):
    """Static arm straight out: tau2 = mu g (sum L)^2 / 2, q1 carries mu g (L1 + sum L)."""
    cfg = paper_cfg
    r = cfg.robot
    q = np.tile(outstretched_q(cfg), (5, 1))
    static = link_loads(q, 0 * q, 0 * q, cfg, stations=3).joint_effort
    res = size_motors(LoadedMotion(t=np.linspace(0, 1, 5), q=q, dq=0 * q, ddq=0 * q,
                                   effort=static), cfg)
    mu_g = r.density * r.width * r.thickness * STANDARD_GRAVITY
    total = sum(r.lengths)
    assert res.joints[1].holding_effort == pytest.approx(mu_g * total**2 / 2, rel=1e-12)
    assert res.joints[0].holding_effort == pytest.approx(
        mu_g * (cfg.pipe.centre_height + total), rel=1e-12)
    # q1 motor torque through the screw
    d1 = drive_train(cfg, 1)
    assert res.joints[0].motor_holding_torque == pytest.approx(
        res.joints[0].holding_effort * cfg.motors.screw_lead
        / (2 * math.pi * cfg.motors.gear_ratios[0] * d1.efficiency))
    json.dumps(res.to_dict())
    text = motor_report_markdown(res)
    assert "## Motor sizing" in text and "q6" in text


def test_sizes_the_efforts_of_the_motion(paper_cfg):
    q = np.tile(outstretched_q(paper_cfg), (4, 1))
    effort = np.tile(np.arange(1.0, 7.0), (4, 1)) * 3.0
    motion = LoadedMotion(t=np.arange(4.0), q=q, dq=0 * q, ddq=0 * q, effort=effort)
    res = size_motors(motion, paper_cfg)
    np.testing.assert_allclose([j.peak_effort for j in res.joints], effort[0])


def test_too_fast_for_every_motor_says_no_ratio_works(paper_cfg):
    cfg = paper_cfg.replace(**{"motors.gear_ratios": [1.0, 10.0, 1, 1, 1, 1],
                               "motors.efficiencies": [1.0] * 6})
    cat = (_motor("a", 1.0),)  # curve ends at 500 rpm
    t = np.linspace(0, 1, 11)
    rate = np.full(11, 100.0 / RAD_S_TO_RPM)  # 100 rpm at the joint -> 1000 rpm at the motor
    res = size_joint(2, t, np.full(11, 0.1), rate, 0.0, cfg, cat)
    assert res.motor is None and res.required_ratio == math.inf
    assert "none fits at any ratio from 10" in res.verdict
    json.dumps(res.to_dict())  # inf becomes null
    assert res.to_dict()["required_ratio"] is None
