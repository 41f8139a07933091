"""Tests of the verification outputs (reports.verification_report): summary, CSV, report, plot."""

from __future__ import annotations

import json

import numpy as np
import pytest

from pipeweld.motion.time_law import time_law_from_config
from pipeweld.plots.verification_plot import verification_xy_png
from pipeweld.reports.verification_report import (
    VERIFICATION_COLUMNS,
    verification_report,
    verification_summary,
    verification_table,
)
from pipeweld.simulation.seam_errors import STANDOFF_TOLERANCE, TOOL_ANGLE_TOLERANCE
from pipeweld.simulation.verification import VerificationRun, run_verification


@pytest.fixture(scope="module")
def model(paper_robot):
    return paper_robot.model


def test_summary_table_report_and_plot_of_the_paper_weld(paper_cfg, paper_run):
    from pipeweld.outputs.text_formats import csv_text, json_text, read_csv_columns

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
    # thinned to one row per 10 steps, keeping the last step
    _, thin = verification_table(ver, period=10 * (ver.t[1] - ver.t[0]))
    rows = np.arange(ver.t.size)[::10]
    rows = rows if rows[-1] == ver.t.size - 1 else np.append(rows, ver.t.size - 1)
    np.testing.assert_array_equal(thin[0], ver.t[rows])
    np.testing.assert_array_equal(thin[9], ver.standoff_error[rows])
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
