"""The smooth joint path and its refinement, on the small arm."""

import numpy as np
import pytest

from pipeweld.dynamics.planar_effort import planar_arm
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.geometry.seam import seam_points
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.planning.smoothing import (
    RefineSettings,
    _residual_terms,
    fit_free_angles,
    refine_free_angles,
    violated_coefficients,
)
from tests.planning.path_support import free_angles, small_path
from tests.planning.requirements.small_arm import small_cfg


def test_the_spline_reproduces_a_cubic_exactly():
    phi = np.linspace(0.0, 3.0, 200)
    cubic = np.column_stack([1 + phi - 0.5 * phi**2 + 0.1 * phi**3, -2 + 0.3 * phi**3])
    spline = fit_free_angles(phi[::-1], cubic[::-1], 0.5)  # any monotonic order
    x = np.linspace(0.0, 3.0, 77)
    exact = np.column_stack([1 + x - 0.5 * x**2 + 0.1 * x**3, -2 + 0.3 * x**3])
    np.testing.assert_allclose(spline(x), exact, atol=1e-10)


def test_the_path_is_on_the_seam_and_its_derivatives_are_the_finite_differences():
    path = small_path()
    phi = np.linspace(0.7, 2.3, 40)
    s = path.evaluate(phi)
    pose = forward_kinematics(s.q, path.link_lengths)
    target = seam_points(path.seam, phi)
    np.testing.assert_allclose(pose.tip_position_in_world, target.tip_position_in_world,
                               atol=1e-12)
    np.testing.assert_allclose(np.cumsum(s.q[:, 1:3], axis=1), free_angles(phi), atol=2e-3)
    h = 1e-5
    up, down = path.evaluate(phi + h), path.evaluate(phi - h)
    np.testing.assert_allclose(s.dq_dphi, (up.q - down.q) / (2 * h), atol=1e-6)
    np.testing.assert_allclose(s.d2q_dphi2, (up.q - 2 * s.q + down.q) / h**2, atol=2e-4)
    with pytest.raises(ValueError, match="seam angles must lie"):
        path.evaluate([7.0])


def _settings(cfg, **kw) -> RefineSettings:
    base = dict(sigma=-1.0, requirements=requirement_set(cfg), column_height=1.2,
                clearance_target=None, sample_spacing=np.radians(2.0), arm=planar_arm(cfg),
                effort_caps=(), seam_rate=0.1)
    return RefineSettings(**{**base, **kw})


def test_a_sample_depends_on_its_four_coefficients_only():
    cfg = small_cfg()
    path = small_path(cfg)
    spline, s = path.free_angles, _settings(cfg)
    phi = np.linspace(spline.t[3], spline.t[-4], 60)
    lengths = cfg.robot.lengths
    base = _residual_terms(spline.c, spline.t, phi, path.seam, lengths, s)
    span = np.clip(np.searchsorted(spline.t, phi, side="right") - 1, 3, len(spline.c) - 1)
    for i in (0, 4, len(spline.c) - 1):
        coef = spline.c.copy()
        coef[i, 0] += 1e-4
        moved = _residual_terms(coef, spline.t, phi, path.seam, lengths, s)
        changed = np.any(moved != base, axis=1)
        supported = (span - 3 <= i) & (i <= span)
        assert not np.any(changed & ~supported)  # the Jacobian's sparsity holds
        assert np.any(changed)


def test_the_hinge_gradient_is_its_finite_difference():
    # The pipe hinge acts (margin above the path's clearance): its residual's derivative
    # along a coefficient is -10 w times the clearance's, by finite differences of both.
    cfg = small_cfg()
    path = small_path(cfg)
    spline = path.free_angles
    phi = np.linspace(spline.t[3], spline.t[-4], 60)
    margin = float(path.clearances(phi).pipe_min.max()) + 0.5
    cfg = small_cfg(**{"planner.clearance_margin": margin})
    s = _settings(cfg, headroom=0.0)
    lengths, h, col = cfg.robot.lengths, 1e-6, 5 + 5 + 1  # rates, fast, the zero soft column
    coef = spline.c.copy()
    coef[6, 1] += h
    hinge = (_residual_terms(coef, spline.t, phi, path.seam, lengths, s)[:, col]
             - _residual_terms(spline.c, spline.t, phi, path.seam, lengths, s)[:, col]) / h
    moved = small_path(cfg)
    moved_clear = _clear(moved, coef, phi)
    base_clear = _clear(moved, spline.c, phi)
    np.testing.assert_allclose(hinge, -10.0 * s.stiffness * (moved_clear - base_clear) / h,
                               rtol=1e-6, atol=1e-6)
    assert np.abs(hinge).max() > 0.0


def _clear(path, coef, phi):
    from dataclasses import replace

    from scipy.interpolate import BSpline

    spline = BSpline(path.free_angles.t, coef, 3)
    return replace(path, free_angles=spline).clearances(phi).pipe_min


def test_refinement_moves_the_path_off_a_violated_margin():
    cfg0 = small_cfg()
    path = small_path(cfg0)
    phi = np.linspace(path.phi_start, path.phi_end, 400)
    low = float(path.clearances(phi).pipe_min.min())
    cfg = small_cfg(**{"planner.clearance_margin": low + 0.02})
    s = _settings(cfg, headroom=0.0)
    free = violated_coefficients(path.free_angles, path.seam, cfg.robot.lengths, s)
    assert 0 < free.sum() < free.size  # only the coefficients near the violation
    refined = refine_free_angles(path.free_angles, path.seam, cfg.robot.lengths, s, 20, free)
    after = _clear(path, refined.c, phi)
    assert after.min() > low + 0.01
    np.testing.assert_array_equal(refined.c[~free], path.free_angles.c[~free])
