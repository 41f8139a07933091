"""Tests of the seam verification (simulation.verification): the paper weld closed and open loop,
what-ifs, the weld job's stage.

The seam errors are in tests/test_seam_errors.py, the outputs in
tests/test_verification_report.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.motion.time_law import time_law_from_config
from pipeweld.reports.verification_report import (
    VERIFICATION_COLUMNS,
    verification_report,
    verification_summary,
)
from pipeweld.simulation.seam_errors import STANDOFF_TOLERANCE, SeamCircle, seam_errors
from pipeweld.simulation.verification import VerificationRun, verify_weld


@pytest.fixture(scope="module")
def model(paper_robot):
    return paper_robot.model


def test_paper_weld_with_computed_torque_stays_on_the_seam(paper_cfg, paper_run):
    """The whole paper weld (300 mm/min, about 637 s) through ABA, closed loop."""
    law = time_law_from_config(paper_cfg)
    ver = paper_run.closed_loop
    sim = ver.simulation
    assert sim.completed and sim.law == "computed_torque"
    assert sim.dt == pytest.approx(paper_cfg.verify.dt, rel=1e-4)
    assert sim.t[-1] == law.duration
    assert ver.peak_standoff_error <= 1e-4  # [m]
    assert ver.peak_tool_angle_error <= math.radians(0.1)
    # The tip swept the whole seam circle (the check is not vacuous).
    rel = ver.tip_position_in_world - ver.seam.centre_in_world
    sweep = np.unwrap(np.arctan2(rel[:, 1], rel[:, 0]))
    assert abs(sweep[-1] - sweep[0]) == pytest.approx(abs(law.phi_end - law.phi_start), abs=1e-6)


def test_paper_weld_with_noise_stays_within_tolerance(paper_cfg, model, paper_plan):
    """Encoder-class noise (1e-5 rad, 1e-4 rad/s) at a coarser step: the standoff error stays
    within what the noise can cause through the arm's radial Jacobian.

    The controller tracks the measured joints, so a joint error of about the noise reaches
    the tip through J_r, the radial row of the tip Jacobian: peak <= 4 sigma max |J_r| (four
    standard deviations over ~30,000 samples). The least-torque path holds the arm where
    |J_r| reaches 8.8 m/rad (the clearance path: 5.0), so this is 0.35 mm, not the 0.1 mm
    the noiseless weld keeps.
    """
    from pipeweld.geometry.kinematics import task_jacobian

    sigma = 1e-5
    cfg = paper_cfg.replace(**{"verify.noise_std": sigma, "verify.noise_rate_std": 1e-4})
    ver = verify_weld(cfg, model, paper_plan.joint_path, time_law_from_config(cfg), dt=0.02)
    assert ver.simulation.completed
    jac = task_jacobian(paper_plan.q, paper_cfg.robot.lengths)[:, :2, 1:]
    radial = np.column_stack([np.cos(paper_plan.phi), np.sin(paper_plan.phi)])
    j_r = np.linalg.norm(np.einsum("ni,nij->nj", radial, jac), axis=1).max()
    assert 1e-7 < ver.peak_standoff_error <= 4.0 * sigma * j_r
    assert ver.peak_tool_angle_error <= math.radians(0.1)


def test_paper_weld_open_loop_drifts_within_seconds(paper_run):
    ver = paper_run.open_loop
    assert ver.simulation.law == "open_loop" and not ver.simulation.completed
    first = ver.first_time_exceeding(1e-4)
    assert first is not None and first < 30.0
    assert ver.peak_standoff_error > 1e-2


@pytest.mark.parametrize("enabled", [True, False])
def test_weld_job_runs_the_verification_unless_disabled(
    paper_cfg, paper_plan, enabled, monkeypatch
):
    import pipeweld.plots.diagrams
    from pipeweld.cli import build_parser
    from pipeweld.weld.weld_job import run_weld
    from pipeweld.weld.weld_outputs import output_files

    # The other diagrams are not under test here (and cost seconds): render none.
    monkeypatch.setattr(pipeweld.plots.diagrams, "render_diagrams", lambda *a, **k: {})

    args = build_parser().parse_args(["weld"] + ([] if enabled else ["--no-verify"]))
    assert args.no_verify is (not enabled)
    cfg = paper_cfg.replace(**{"verify.enabled": enabled, "verify.open_loop": False})
    result = run_weld(cfg, plan=lambda _cfg: paper_plan, plot_format="png")
    files = output_files(result)
    assert ("verification.csv" in files) is enabled
    assert ("plots/verification_xy.png" in files) is enabled
    assert ("verification" in result.summary) is enabled
    assert ("## Forward-dynamics verification" in result.report) is enabled
    if enabled:
        s = result.summary["verification"]
        assert s["on_seam"] and s["open_loop"] is None
        assert s["peak_standoff_error"] <= STANDOFF_TOLERANCE
        assert files["verification.csv"].splitlines()[0] == ",".join(VERIFICATION_COLUMNS)
        # One row every whole number of RK4 steps nearest weld.dt (the steps divide the
        # weld evenly, so slightly under 0.01 s each), and the last step.
        t = [float(line.split(",", 1)[0]) for line in files["verification.csv"].splitlines()[1:]]
        assert t[0] == 0.0 and t[-1] == pytest.approx(s["simulated_time"], abs=1e-12)
        step = s["simulated_time"] / s["steps"]  # [s]
        period = round(cfg.weld.dt / step) * step
        np.testing.assert_allclose(np.diff(t[:-1]), period, rtol=0, atol=1e-9)
        assert 0.0 < t[-1] - t[-2] <= period + 1e-9
        assert "verification" in result.timings


def test_an_unmodelled_payload_gives_a_proportional_standoff_error(paper_cfg, model, paper_plan):
    """Computed torque without integral action: the steady error scales with the payload."""
    peaks = []
    for grams in (1.0, 4.0):
        cfg = paper_cfg.replace(
            **{"verify.payload_error": grams / 1000.0, "weld.travel_speed": 0.05,
               "verify.dt": 0.02}
        )  # fmt: skip
        ver = verify_weld(cfg, model, paper_plan.joint_path, time_law_from_config(cfg))
        assert ver.simulation.completed
        peaks.append(ver.peak_standoff_error)
    assert peaks[0] > 1e-5  # a gram at the tip is already visible (1e-5 m)
    assert peaks[1] / peaks[0] == pytest.approx(4.0, rel=0.05)
    s = verification_summary(VerificationRun(ver), cfg)
    assert s["payload_error"] == 0.004
    assert "unmodelled tip payload of 4 g" in verification_report(s)


def test_plan_torques_drive_the_arm_along_the_seam_open_loop_at_4th_order(
    paper_cfg, model, paper_plan
):
    """The first 3 s of the paper weld under its own RNEA torques, no feedback: the tip
    leaves the seam only by the integration error, which shrinks at RK4's order."""
    from pipeweld.simulation.desired_trajectory import desired_from_plan
    from pipeweld.simulation.simulator import simulate

    law = time_law_from_config(paper_cfg)
    desired = desired_from_plan(paper_plan.joint_path, law)
    seam = SeamCircle.from_config(paper_cfg)
    steps = np.array([0.04, 0.02, 0.01])  # [s]
    peaks = []
    for h in steps:
        sim = simulate(model, desired, 0.0, 3.0, dt=h, law="open_loop")
        assert sim.completed
        peaks.append(seam_errors(sim, seam, paper_cfg.robot.lengths).peak_tracking_error)
    peaks = np.array(peaks)
    assert peaks[0] < 1e-6  # [m]
    order = np.polyfit(np.log(steps), np.log(peaks), 1)[0]
    assert 3.5 < order < 4.6, (order, peaks)


def test_integral_action_removes_the_payload_error(paper_cfg, model, paper_plan):
    """The same 4 g unknown payload: PD keeps a steady standoff error, PID integrates it out."""
    overrides = {"verify.payload_error": 0.004, "weld.travel_speed": 0.05, "verify.dt": 0.02}
    peaks = {}
    for law in ("computed_torque", "computed_torque_pid"):
        cfg = paper_cfg.replace(**overrides, **{"verify.law": law})
        ver = verify_weld(cfg, model, paper_plan.joint_path, time_law_from_config(cfg))
        assert ver.simulation.completed
        late = ver.t > 10.0  # [s], after the integrator has settled (poles at -10 rad/s)
        peaks[law] = np.max(np.abs(ver.standoff_error[late]))
    assert peaks["computed_torque"] > 5e-4  # [m]
    assert peaks["computed_torque_pid"] < 0.05 * peaks["computed_torque"]
    assert peaks["computed_torque_pid"] < STANDOFF_TOLERANCE
    s = verification_summary(VerificationRun(ver), cfg)
    assert s["gains"]["ki"] == 1000.0 and s["control_law"] == "computed_torque_pid"


def test_a_robot_model_gives_the_verification_of_its_pin_model(paper_cfg, paper_robot, paper_plan):
    """verify_weld takes the RobotModel; a 3 s piece of the weld keeps the run short."""
    from pipeweld.motion.time_law import TimeLaw

    full = time_law_from_config(paper_cfg)
    law = TimeLaw(full.phi_start, full.phi_start + full.sign * 0.02, full.seam_radius,
                  full.travel_speed, ramp_time=0.5)
    path = paper_plan.joint_path
    by_model = verify_weld(paper_cfg, paper_robot.model, path, law, dt=0.01)
    by_robot = verify_weld(paper_cfg, paper_robot, path, law, dt=0.01, plant_model=paper_robot)
    assert by_robot.simulation.completed and by_robot.t[-1] == law.duration
    np.testing.assert_array_equal(by_robot.q, by_model.q)
    np.testing.assert_array_equal(by_robot.standoff_error, by_model.standoff_error)
    assert by_robot.peak_standoff_error <= STANDOFF_TOLERANCE
