"""Tests of the seam verification (pipeweld.verification): errors, the paper weld, outputs."""

from __future__ import annotations

import json
import math
import warnings

import numpy as np
import pytest

from pipeweld.simulate import ControlGains, SimulationResult
from pipeweld.timing import time_law_from_config
from pipeweld.verification import (
    STANDOFF_TOLERANCE,
    TOOL_ANGLE_TOLERANCE,
    VERIFICATION_COLUMNS,
    SeamCircle,
    VerificationRun,
    run_verification,
    seam_errors,
    verification_report,
    verification_summary,
    verification_table,
    verification_xy_png,
    verify_weld,
)


@pytest.fixture(scope="module")
def model(paper_robot):
    return paper_robot.model


# --------------------------------------------------------------------------- seam errors
def test_seam_errors_of_a_plinth_offset_match_hand_geometry(paper_cfg):
    """Raise the plinth by d on an exact seam pose: the tip moves up by d, the tool keeps
    its angle; the standoff and tool-angle errors follow from plane geometry."""
    seam = SeamCircle.from_config(paper_cfg)
    rho = seam.radius
    phi = np.linspace(0.0, 2 * np.pi, 13)
    tip = seam.centre_in_world + rho * np.column_stack([np.cos(phi), np.sin(phi)])
    lengths = np.array(paper_cfg.robot.lengths)
    # An exact pose for each phi: a fixed wrist (links 4..6) and a 2R solve for links 2, 3.
    q = np.empty((phi.size, 6))
    for k, (p, ph) in enumerate(zip(tip, phi, strict=True)):
        ang6 = ph + np.pi
        w = p - lengths[4] * np.array([np.cos(ang6), np.sin(ang6)])
        w = w - lengths[3] * np.array([np.cos(ph), np.sin(ph)]) - lengths[2] * np.array([0, 1.0])
        d = w - np.array([0.0, paper_cfg.pipe.centre_height])
        r = np.hypot(*d)
        a2 = np.arctan2(d[1], d[0]) + np.arccos((lengths[0] ** 2 + r**2 - lengths[1] ** 2)
                                                / (2 * lengths[0] * r))  # fmt: skip
        v = d - lengths[0] * np.array([np.cos(a2), np.sin(a2)])
        a3 = np.arctan2(v[1], v[0])
        absolute = np.array([a2, a3, np.pi / 2, ph, ang6])
        q[k] = [paper_cfg.pipe.centre_height, *np.diff(absolute, prepend=0.0)]
    offset = 0.002  # [m]
    q_sim = q.copy()
    q_sim[:, 0] += offset
    sim = SimulationResult(
        t=np.arange(phi.size, dtype=float), q=q_sim, dq=np.zeros_like(q), tau=np.zeros_like(q),
        q_desired=q, dq_desired=np.zeros_like(q), tau_feedforward=np.zeros_like(q),
        law="computed_torque", gains=ControlGains(), integrator="rk4", dt=1.0, completed=True,
    )  # fmt: skip
    ver = seam_errors(sim, seam, lengths)
    np.testing.assert_allclose(ver.tracking_error, offset, rtol=1e-9)
    moved = rho * np.column_stack([np.cos(phi), np.sin(phi) + offset / rho])
    np.testing.assert_allclose(ver.standoff_error, np.hypot(*moved.T) - rho, atol=1e-12)
    # Tool axis (cos, sin)(phi + pi) against the unit vector from the tip to the centre.
    to_centre = -moved / np.hypot(*moved.T)[:, None]
    axis = -np.column_stack([np.cos(phi), np.sin(phi)])
    sin_err = axis[:, 1] * to_centre[:, 0] - axis[:, 0] * to_centre[:, 1]
    np.testing.assert_allclose(ver.tool_angle_error, np.arcsin(sin_err), atol=1e-12)
    assert ver.peak_standoff_error == pytest.approx(np.max(np.abs(ver.standoff_error)))
    assert ver.first_time_exceeding(0.9 * offset) is not None
    assert ver.first_time_exceeding(2 * offset) is None


# --------------------------------------------------------------------------- the weld
@pytest.fixture(scope="module")
def paper_plan(paper_cfg):
    from pipeweld.planner import plan_weld_path

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return plan_weld_path(paper_cfg)


@pytest.fixture(scope="module")
def paper_run(paper_cfg, model, paper_plan):
    """The weld job's verification of the paper weld: closed loop and open loop."""
    law = time_law_from_config(paper_cfg)
    return run_verification(paper_cfg, model, paper_plan.joint_path, law)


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
    """Encoder-class noise (1e-5 rad, 1e-4 rad/s) at a coarser step still meets the tolerance."""
    cfg = paper_cfg.replace(**{"verify.noise_std": 1e-5, "verify.noise_rate_std": 1e-4})
    ver = verify_weld(cfg, model, paper_plan.joint_path, time_law_from_config(cfg), dt=0.02)
    assert ver.simulation.completed
    assert 1e-7 < ver.peak_standoff_error <= 1e-4
    assert ver.peak_tool_angle_error <= math.radians(0.1)


def test_paper_weld_open_loop_drifts_within_seconds(paper_run):
    ver = paper_run.open_loop
    assert ver.simulation.law == "open_loop" and not ver.simulation.completed
    first = ver.first_time_exceeding(1e-4)
    assert first is not None and first < 30.0
    assert ver.peak_standoff_error > 1e-2


# --------------------------------------------------------------------------- outputs
def test_summary_table_report_and_plot_of_the_paper_weld(paper_cfg, paper_run):
    from pipeweld.writers import csv_text, json_text, read_csv_columns

    s = verification_summary(paper_run, paper_cfg)
    ver = paper_run.closed_loop
    assert s["peak_standoff_error"] == ver.peak_standoff_error
    assert s["peak_tool_angle_error"] == ver.peak_tool_angle_error
    assert s["integrator"] == "rk4" and s["step"] == ver.simulation.dt
    assert s["control_law"] == "computed_torque"
    assert s["gains"] == {
        "natural_frequency": 10.0, "damping_ratio": 1.0, "kp": 100.0, "kd": 20.0, "ki": 0.0
    }
    assert s["standoff_tolerance"] == STANDOFF_TOLERANCE
    assert s["tool_angle_tolerance"] == TOOL_ANGLE_TOLERANCE
    assert s["on_seam"] is True and s["completed"] is True
    assert s["open_loop"]["completed"] is False
    assert s["open_loop"]["first_time_standoff_error_exceeds_tolerance"] < 30.0
    assert json.loads(json_text(s)) == json.loads(json.dumps(s))

    header, columns = verification_table(ver)
    assert header == VERIFICATION_COLUMNS and len(header) == 17
    assert list(header[:7]) == ["t", "q1", "q2", "q3", "q4", "q5", "q6"]

    report = verification_report(s)
    assert "stays on the seam" in report and "open loop" in report
    assert "verification.csv" in report

    png = verification_xy_png(paper_run, paper_cfg.pipe.radius)
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000

    # A short CSV round trip (repr floats are exact).
    short = [c[:50] for c in columns]
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "verification.csv"
        path.write_text(csv_text(header, short))
        back = read_csv_columns(path)
    np.testing.assert_array_equal(back["standoff_error"], ver.standoff_error[:50])
    np.testing.assert_array_equal(back["tau3"], ver.tau[:50, 2])


def test_a_saturated_arm_leaves_the_seam_and_the_report_says_so(paper_cfg, model, paper_plan):
    cfg = paper_cfg.replace(**{"verify.torque_limit": 5.0, "verify.open_loop": False})
    run = run_verification(cfg, model, paper_plan.joint_path, time_law_from_config(cfg))
    assert isinstance(run, VerificationRun) and run.open_loop is None
    s = verification_summary(run, cfg)
    assert s["on_seam"] is False and s["torque_limit"] == 5.0
    assert np.max(np.abs(run.closed_loop.tau[:, 1:])) <= 5.0
    assert "leaves the seam" in verification_report(s)


# --------------------------------------------------------------------------- the weld job
class _WithClearance:
    """The planner's joint path, with ``clearance(phi)`` if it lacks one (interface drift)."""

    def __init__(self, joint_path):
        self._jp = joint_path

    def __getattr__(self, name):
        return getattr(self._jp, name)

    def clearance(self, phi):
        if hasattr(self._jp, "clearance"):
            return self._jp.clearance(phi)
        return np.full(np.shape(phi), 1.0)  # [m], a stand-in


@pytest.mark.parametrize("enabled", [True, False])
def test_weld_job_runs_the_verification_unless_disabled(
    paper_cfg, paper_plan, enabled, monkeypatch
):
    import dataclasses

    import pipeweld.diagrams
    from pipeweld.cli import build_parser
    from pipeweld.weld import output_files, run_weld

    # The other diagrams are not under test here (and cost seconds): render none.
    monkeypatch.setattr(pipeweld.diagrams, "render_diagrams", lambda *a, **k: {})

    args = build_parser().parse_args(["weld"] + ([] if enabled else ["--no-verify"]))
    assert args.no_verify is (not enabled)
    cfg = paper_cfg.replace(**{"verify.enabled": enabled, "verify.open_loop": False})
    plan = dataclasses.replace(paper_plan, joint_path=_WithClearance(paper_plan.joint_path))
    result = run_weld(cfg, plan=lambda _cfg: plan, plot_format="png")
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
        assert len(files["verification.csv"].splitlines()) == s["steps"] + 2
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
    from pipeweld.simulate import simulate
    from pipeweld.verification import desired_from_plan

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
