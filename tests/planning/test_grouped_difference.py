import numpy as np
import pytest
from scipy.interpolate import BSpline
from scipy.optimize._numdiff import approx_derivative, group_columns
from scipy.sparse import lil_matrix

from pipeweld.planning.grouped_difference import GroupedDifference

TERMS = 3


def _problem(seed=3, ncoef=9):
    """A cubic B-spline of two components and pointwise residuals of its values."""
    rng = np.random.default_rng(seed)
    knots = np.concatenate([[0.0] * 4, np.linspace(0.0, 2.0, ncoef - 2)[1:-1], [2.0] * 4])
    coef = rng.normal(size=(ncoef, 2))
    phi = np.linspace(0.0, 2.0, 37)
    spans = np.clip(np.searchsorted(knots, phi, side="right") - 1, 3, ncoef - 1)
    index = np.arange(ncoef)
    acts = (index[None, :] >= spans[:, None] - 3) & (index[None, :] <= spans[:, None])
    band = np.repeat(acts, 2, axis=1)
    sparsity = lil_matrix(np.repeat(band, TERMS, axis=0).astype(int))
    return knots, coef, phi, sparsity


def _terms(t, d):
    """(N, 3) residuals of the values t (N, 2) and first derivatives d (N, 2)."""
    return np.column_stack(
        [np.sin(t[:, 0]) * d[:, 1], t[:, 1] ** 2 + d[:, 0], np.exp(0.3 * t[:, 0])]
    )


def _fun(knots, coef, phi):
    def fun(x):
        spline = BSpline(knots, x.reshape(coef.shape), 3, extrapolate=False)
        return _terms(spline(phi), spline(phi, 1)).ravel()

    return fun


def _batch(knots, coef, phi):
    def batch(points, samples):
        out = []
        for point, at in zip(points, samples, strict=True):
            spline = BSpline(knots, point.reshape(coef.shape), 3, extrapolate=False)
            out.append(_terms(spline(phi[at]), spline(phi[at], 1)))
        return out

    return batch


def test_equals_scipys_sparse_finite_differences():
    knots, coef, phi, sparsity = _problem()
    x = coef.ravel()
    fun = _fun(knots, coef, phi)
    f0 = fun(x)
    ours = GroupedDifference.of(sparsity, TERMS).jacobian(x, f0, _batch(knots, coef, phi), 1e-6)
    scipys = approx_derivative(
        fun, x, method="2-point", rel_step=1e-6, f0=f0,
        sparsity=(sparsity, group_columns(sparsity)),
    )  # fmt: skip
    diff = abs(ours - scipys).max()
    scale = abs(scipys).max()
    assert diff <= 1e-13 * scale
    assert ours.nnz == scipys.nnz


def test_matches_the_analytic_jacobian():
    knots, coef, phi, sparsity = _problem(seed=5)
    x = coef.ravel()
    fun = _fun(knots, coef, phi)
    jac = GroupedDifference.of(sparsity, TERMS).jacobian(
        x, fun(x), _batch(knots, coef, phi), 1e-6
    ).toarray()
    # Analytic: d(residual)/d(coef) by the chain rule through the B-spline basis.
    ncoef = coef.shape[0]
    basis = BSpline(knots, np.eye(ncoef), 3, extrapolate=False)
    b0, b1 = basis(phi), basis(phi, 1)  # (N, ncoef)
    spline = BSpline(knots, coef, 3, extrapolate=False)
    t, d = spline(phi), spline(phi, 1)
    expect = np.zeros((len(phi), TERMS, ncoef, 2))
    expect[:, 0, :, 0] = (np.cos(t[:, 0]) * d[:, 1])[:, None] * b0
    expect[:, 0, :, 1] = np.sin(t[:, 0])[:, None] * b1
    expect[:, 1, :, 1] = (2 * t[:, 1])[:, None] * b0
    expect[:, 1, :, 0] = b1
    expect[:, 2, :, 0] = (0.3 * np.exp(0.3 * t[:, 0]))[:, None] * b0
    expect = expect.reshape(len(phi) * TERMS, 2 * ncoef)
    assert jac == pytest.approx(expect, abs=1e-4 * abs(expect).max())
    # The structure holds every entry that is not zero.
    assert np.all((np.abs(expect) > 0) <= (sparsity.toarray() > 0))
