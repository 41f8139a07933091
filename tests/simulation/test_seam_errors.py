"""Tests of the seam errors (simulation.seam_errors): a plinth offset against hand geometry."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.geometry.seam import seam_from_config
from pipeweld.simulation.control import ControlGains
from pipeweld.simulation.seam_errors import SeamCircle, seam_errors
from pipeweld.simulation.simulator import SimulationResult


def test_seam_circle_of_the_config_is_the_pipe_plus_standoff(other_cfg):
    seam = SeamCircle.from_config(other_cfg)
    np.testing.assert_array_equal(
        seam.centre_in_world, [other_cfg.pipe.distance, other_cfg.pipe.centre_height]
    )
    assert seam.radius == pytest.approx(0.5 * other_cfg.pipe.diameter + other_cfg.weld.standoff)
    np.testing.assert_array_equal(seam.centre_in_world, seam_from_config(other_cfg).centre_in_world)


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
