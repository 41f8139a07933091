"""Tests of reports.weld_report: the time-weighted RMS, per-joint statistics and limits
on a synthetic trajectory, the report's sections."""

from __future__ import annotations

import numpy as np
import pytest


def test_time_weighted_rms_closed_form():
    from pipeweld.reports.weld_report import rms_in_time

    t = np.concatenate([np.linspace(0.0, 7.0, 2001), [7.05]])  # a short last interval
    values = np.column_stack([np.sin(2 * np.pi * t / 7.05), np.full_like(t, -3.0), t])
    rms = rms_in_time(t, values)
    np.testing.assert_allclose(rms[0], 1 / np.sqrt(2), rtol=1e-5)
    np.testing.assert_allclose(rms[1], 3.0, rtol=1e-12)
    np.testing.assert_allclose(rms[2], 7.05 / np.sqrt(3), rtol=1e-5)  # sqrt(int t^2 dt / T)


def _synthetic(cfg, n=501):
    """A WeldTrajectory with analytic motion and efforts, and a stand-in dynamics."""
    from types import SimpleNamespace

    from pipeweld.motion.trajectory import WeldTrajectory

    t = np.linspace(0.0, 10.0, n)
    w = 2 * np.pi / 10.0
    amp = np.array([0.0, 0.1, 0.2, 0.3, 0.4, 13.0])  # q6 leaves +-4 pi
    q = np.outer(np.sin(w * t), amp)
    q[:, 0] = 3.45
    dq = np.outer(w * np.cos(w * t), amp)
    ddq = np.outer(-(w**2) * np.sin(w * t), amp)
    effort = np.outer(np.cos(w * t), [10.0, 20.0, 30.0, 40.0, 50.0, 3000.0])
    force = np.zeros((n, 6, 3))
    force[:, :, 0] = -2.0 * effort
    force[:, :, 2] = 0.5 * effort
    return WeldTrajectory(
        t=t, phi=w * t, dphi=np.full(n, w), ddphi=np.zeros(n), q=q, dq=dq, ddq=ddq,
        tip_position_in_world=np.zeros((n, 2)), tool_angle=np.zeros(n), tip_error=np.zeros(n),
        tool_angle_error=np.zeros(n), clearance=0.2 + 0.1 * np.cos(w * t),
        dynamics=SimpleNamespace(effort=effort, force_in_world=force),
        floor_clearance=np.full(n, 1.0), plinth_clearance=np.full(n, np.inf),
    )


def test_joint_statistics_closed_form_and_limits():
    from pipeweld.config import load_config
    from pipeweld.reports.weld_report import JOINT_STATISTICS, joint_statistics

    cfg = load_config()
    tr = _synthetic(cfg)
    stats = joint_statistics(tr, cfg)
    w = 2 * np.pi / 10.0
    for j, (amp, peak) in enumerate(zip([0.0, 0.1, 0.2, 0.3, 0.4, 13.0],
                                        [10.0, 20.0, 30.0, 40.0, 50.0, 3000.0], strict=True)):
        s = stats[f"q{j + 1}"]
        assert set(JOINT_STATISTICS) <= set(s)
        assert s["peak_abs_effort"] == pytest.approx(peak, rel=1e-12)
        assert s["rms_effort"] == pytest.approx(peak / np.sqrt(2), rel=1e-4)
        assert s["peak_abs_velocity"] == pytest.approx(w * amp, rel=1e-4)
        assert s["peak_abs_acceleration"] == pytest.approx(w**2 * amp, rel=1e-4)
        # |tau dq| = peak w amp |cos^2|: its peak is at t = 0.
        assert s["peak_abs_power"] == pytest.approx(peak * w * amp, rel=1e-12)
        assert s["peak_abs_force_x"] == pytest.approx(2 * peak) and s["peak_abs_force_z"] == (
            pytest.approx(0.5 * peak))
    assert stats["q1"]["within_position_limits"] is True
    assert stats["q6"]["within_position_limits"] is False  # 13 rad > 4 pi
    assert stats["q6"]["within_effort_limit"] is False  # 3000 > 2000 N m
    assert stats["q5"]["within_effort_limit"] is True
    assert stats["q2"]["within_velocity_limit"] is True


def test_summary_and_report_flag_the_limits():
    from types import SimpleNamespace

    from pipeweld.config import load_config
    from pipeweld.motion.time_law import time_law_from_config
    from pipeweld.reports.weld_report import report_sections, weld_report, weld_summary

    cfg = load_config()
    tr = _synthetic(cfg)
    path = SimpleNamespace(feasible=True, max_tip_error=1e-12, max_tool_angle_error=0.0,
                           branch="up", winding=np.int64(1))
    s = weld_summary(cfg, path, time_law_from_config(cfg), tr, {"plan weld path": 1.5})
    assert s["within_limits"] is False and s["feasible"] is True
    assert s["min_clearance"] == pytest.approx(0.1) and s["min_clearance_time"] == 5.0
    assert s["min_plinth_clearance"] is None and s["min_floor_clearance"] == 1.0
    assert s["winding"] == 1 and isinstance(s["winding"], int)
    headings = [h for h, _ in report_sections(s)]
    assert headings[:3] == ["Configuration", "Feasibility", "Joint peaks"]
    text = weld_report(s)
    assert text.startswith("# Weld report: paper\n")
    assert "**do not stay within**" in text
    assert "| q6 |" in text and text.count("**no**") == 1  # only q6 breaks a limit
    assert "plan weld path 1.50 s" in text
