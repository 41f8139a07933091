"""Tests of reports.weld_report: the time-weighted RMS, per-joint statistics and limits
on a synthetic trajectory, the report's sections."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.motion.timed_arcs import TimedArc


def test_time_weighted_rms_closed_form():
    from pipeweld.motion.time_series import rms_in_time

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
    from pipeweld.config.loading import load_config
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

    from pipeweld.config.loading import load_config
    from pipeweld.motion.time_law import time_law_from_config
    from pipeweld.reports.weld_report import report_sections, weld_report, weld_summary

    cfg = load_config()
    tr = _synthetic(cfg)
    path = SimpleNamespace(feasible=True, max_tip_error=1e-12, max_tool_angle_error=0.0,
                           branch="up", winding=np.int64(1))
    arc = TimedArc(path=path, law=time_law_from_config(cfg), joints=None, trajectory=tr)
    s = weld_summary(cfg, [arc], tr, {"plan weld path": 1.5})
    # feasible = collision-free with the margins AND within the URDF limits: q6 breaks them
    assert s["within_limits"] is False and s["collision_free"] is True
    assert s["feasible"] is False
    w = 2 * np.pi / 10.0
    got = {(r["check"], r["subject"], r["limit"]): (r["value"], r["time"]) for r in s["reasons"]}
    assert got == {
        ("position_limit", "q6", 4 * np.pi): (pytest.approx(13.0), pytest.approx(2.5)),
        ("position_limit", "q6", -4 * np.pi): (pytest.approx(-13.0), pytest.approx(7.5)),
        ("velocity_limit", "q6", 1.0): (pytest.approx(13.0 * w), 0.0),
        ("effort_limit", "q6", 2000.0): (pytest.approx(3000.0), 0.0),
    }
    assert all(r["phi"] == pytest.approx(w * r["time"]) for r in s["reasons"])
    assert s["min_clearance"] == pytest.approx(0.1) and s["min_clearance_time"] == 5.0
    assert s["min_plinth_clearance"] is None and s["min_floor_clearance"] == 1.0
    assert s["winding"] == 1 and isinstance(s["winding"], int)
    headings = [h for h, _ in report_sections(s)]
    assert headings[:3] == ["Configuration", "Feasibility", "Joint peaks"]
    text = weld_report(s)
    assert text.startswith("# Weld report: paper\n")
    assert "**do not stay within**" in text
    assert "The weld is **NOT feasible** (4 reasons below)" in text
    assert "- **q6 peak |effort| 3000 N·m above its URDF limit 2000 N·m at t = 0 s**" in text
    assert "| q6 |" in text and text.count("**no**") == 1  # only q6 breaks a limit
    assert "plan weld path 1.50 s" in text


# --------------------------------------------------------------------------- provenance
def _independent_digest(data):
    import hashlib
    import json

    return hashlib.sha256(json.dumps(data, sort_keys=True, separators=(",", ":"))
                          .encode()).hexdigest()


def test_config_digest_changes_iff_the_config_changes(paper_cfg):
    from pipeweld.config.job_config import config_digest, config_from_dict
    from pipeweld.config.loading import load_config

    digest = config_digest(paper_cfg)
    assert digest == _independent_digest(paper_cfg.to_dict()) and len(digest) == 64
    # the same settings: reloaded, rebuilt from a key-reversed dict, renamed
    data = paper_cfg.to_dict()
    shuffled = {k: dict(reversed(list(v.items()))) for k, v in reversed(list(data.items()))}
    for same in (load_config(), config_from_dict(shuffled, name="other name"),
                 paper_cfg.replace(**{"robot.density": paper_cfg.robot.density})):
        assert config_digest(same) == digest
    # any one setting changed: another digest (and each change its own)
    changes = {"robot.density": 1180.0, "weld.dt": 0.05, "weld.travel_speed": 0.0051,
               "pipe.diameter": 1.2, "verify.seed": 7, "planner.clearance_margin": 0.06}
    digests = {key: config_digest(paper_cfg.replace(**{key: value}))
               for key, value in changes.items()}
    assert digest not in digests.values() and len(set(digests.values())) == len(changes)


def test_provenance_has_version_digest_and_utc_date(paper_cfg):
    from datetime import datetime, timedelta, timezone
    from importlib.metadata import version

    from pipeweld.config.job_config import config_digest
    from pipeweld.reports.weld_report import provenance, provenance_section

    when = datetime(2026, 12, 15, 23, 30, 5, 999_000, tzinfo=timezone(timedelta(hours=2)))
    prov = provenance(paper_cfg, when)
    assert prov == {"pipeweld_version": version("pipeweld"),
                    "config_sha256": config_digest(paper_cfg),
                    "created_utc": "2026-12-15T21:30:05Z"}
    text = provenance_section(prov)
    assert prov["config_sha256"] in text and "2026-12-15T21:30:05Z (UTC)" in text


def test_figures_section_embeds_key_figures_that_exist_and_links_the_rest():
    import re

    from pipeweld.reports.weld_report import KEY_FIGURES, figures_section

    files = ["report.md", "plots/tip_path.png", "plots/joint_q2.png", "plots/joint_q1.png",
             "plots/overview_poses.png", "plots/extra.png"]
    text = figures_section(files)
    images = re.findall(r"!\[[^]]*\]\(([^)]+)\)", text)
    links = re.findall(r"\]\(([^)]+)\)", text)
    assert images == ["plots/overview_poses.png", "plots/tip_path.png"]  # KEY_FIGURES order
    assert set(links) == {n for n in files if n.startswith("plots/")}
    assert "[q1](plots/joint_q1.png), [q2](plots/joint_q2.png)" in text
    pdf = figures_section([f"plots/{n}.pdf" for n in KEY_FIGURES])
    assert "![" not in pdf and pdf.count("](plots/") == len(KEY_FIGURES)  # PDF: links only
    assert "No figures" in figures_section(["report.md"])


def test_report_sections_spell_newton_metre_one_way(paper_run, paper_cfg):
    import re

    from pipeweld.motion.loaded_motion import LoadedMotion
    from pipeweld.reports.motor_report import motor_report_markdown
    from pipeweld.reports.structure_report import structure_report_markdown
    from pipeweld.reports.verification_report import verification_report, verification_summary
    from pipeweld.sizing.motors import size_motors
    from pipeweld.sizing.structure import check_structure

    tr = _synthetic(paper_cfg)
    loaded = LoadedMotion(t=tr.t, q=tr.q, dq=tr.dq, ddq=tr.ddq, effort=tr.dynamics.effort)
    texts = [motor_report_markdown(size_motors(loaded, paper_cfg)),
             structure_report_markdown(check_structure(loaded, paper_cfg)),
             verification_report(verification_summary(paper_run, paper_cfg.replace(
                 **{"verify.torque_limit": 5.0})))]
    for text in texts:
        assert not re.search(r"\bN m\b|\bNm\]", text), text[:60]
    assert all("N·m" in text for text in texts)


def test_clearance_below_a_margin_is_a_reason_and_not_collision_free():
    """A sample 1 mm inside the pipe margin (an independent minimum: at t = 5 s, the
    cosine's trough) makes the weld not collision-free, hence not feasible."""
    import dataclasses
    from types import SimpleNamespace

    from pipeweld.config.loading import load_config
    from pipeweld.motion.time_law import time_law_from_config
    from pipeweld.reports.weld_report import weld_summary

    cfg = load_config()
    tr = _synthetic(cfg)
    q = tr.q.copy()
    q[:, 5] *= 0.5  # 6.5 rad, within +-4 pi; slowed (0.41 rad/s) and at 1500 N m, q6
    slow = dataclasses.replace(tr, q=q, dq=tr.dq * 0.05,  # is then within every limit
                               dynamics=SimpleNamespace(effort=tr.dynamics.effort * 0.5,
                                                        force_in_world=tr.dynamics.force_in_world))
    path = SimpleNamespace(feasible=True, max_tip_error=0.0, max_tool_angle_error=0.0,
                           branch="up", winding=0)
    law = time_law_from_config(cfg)
    ok = weld_summary(cfg, [TimedArc(path, law, None, slow)], slow, {})
    assert ok["feasible"] is True and ok["reasons"] == [] and ok["collision_free"] is True
    margin = cfg.planner.clearance_margin
    near = dataclasses.replace(slow, clearance=margin - 0.001 + 0.1 * (1 + np.cos(
        2 * np.pi * slow.t / 10.0)))
    s = weld_summary(cfg, [TimedArc(path, law, None, near)], near, {})
    assert s["within_limits"] is True and s["collision_free"] is False and s["feasible"] is False
    (r,) = s["reasons"]
    assert r["check"] == "pipe_clearance" and r["limit"] == margin
    assert r["value"] == pytest.approx(margin - 0.001, abs=1e-12) and r["time"] == 5.0
