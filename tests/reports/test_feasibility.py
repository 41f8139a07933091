"""Tests of reports.feasibility: the position-limit reasons on a closed-form path, the URDF's
position limits, and the order of the reasons."""

from __future__ import annotations

import numpy as np
import pytest


def test_position_limit_reasons_closed_form_on_a_path_without_time():
    """q3 = 2 sin(phi) against +-1.5 rad: above at phi = pi/2, below at 3 pi/2, both at
    their extreme sample; q1 = 3.45 m within [0.5, 5]; no time on a path."""
    from pipeweld.reports.feasibility import position_limit_reasons

    phi = np.linspace(0.0, 2 * np.pi, 361)
    q = np.zeros((361, 6))
    q[:, 0] = 3.45
    q[:, 2] = 2.0 * np.sin(phi)
    limits = [(0.5, 5.0)] + [(-1.5, 1.5)] * 5
    above, below = position_limit_reasons(q, None, phi, limits)
    assert (above["subject"], above["limit"], above["time"]) == ("q3", 1.5, None)
    assert above["value"] == pytest.approx(2.0) and above["phi"] == pytest.approx(np.pi / 2)
    assert (below["limit"], below["value"]) == (-1.5, pytest.approx(-2.0))
    assert below["phi"] == pytest.approx(1.5 * np.pi)
    assert above["message"] == "q3 position 2 rad above its URDF limit 1.5 rad at phi = 1.571 rad"
    assert position_limit_reasons(q, phi, phi, [(0.5, 5.0)] + [(-2.5, 2.5)] * 5) == []


def test_joint_position_limits_are_the_urdfs(paper_cfg, paper_urdf):
    """The limits the verdict uses are those the URDF declares (parsed independently)."""
    import xml.etree.ElementTree as ET

    from pipeweld.reports.feasibility import joint_position_limits

    root = ET.fromstring(paper_urdf)
    urdf = [(float(j.find("limit").get("lower")), float(j.find("limit").get("upper")))
            for j in root.iter("joint") if j.get("type") in ("prismatic", "revolute")]
    np.testing.assert_allclose(joint_position_limits(paper_cfg), urdf, rtol=1e-12)


def test_a_nan_breaks_a_limit_it_does_not_pass_it():
    """A NaN position is a reason (argmax finds it; NaN <= limit is false)."""
    from pipeweld.reports.feasibility import position_limit_reasons

    phi = np.linspace(0.0, 1.0, 11)
    q = np.zeros((11, 6))
    q[4, 3] = np.nan
    reasons = position_limit_reasons(q, phi, phi, [(-1.0, 1.0)] * 6)
    assert [r["subject"] for r in reasons] == ["q4", "q4"]
    assert all(np.isnan(r["value"]) and r["time"] == 0.4 for r in reasons)
