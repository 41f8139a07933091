"""A sparse forward-difference Jacobian whose perturbed evaluations run as one batch.

The refinement of the free-angle splines (:func:`pipeweld.planning.smoothing.refine_free_angles`)
fits B-spline coefficients by least squares; each residual row belongs to one sample of the
seam angle and depends only on the few coefficients whose support holds that sample. SciPy's
finite differences with ``jac_sparsity`` perturb each group of structurally independent
columns in turn and evaluate every residual once per group: one Python call per group,
each paying the overhead of dozens of small array operations. Here the same differences are
formed from one call that evaluates, for every group, only the samples its columns act on.

The arithmetic is SciPy's (``scipy.optimize._numdiff``, 2-point, a relative step): the
absolute step ``h = rel_step * sign(x) * |x|`` (``sqrt(eps) * sign(x) * max(1, |x|)`` where
that step vanishes), the perturbed point ``x + h e_g`` for each group ``g`` of
``group_columns(sparsity)``, the differences ``(f(x + h e_g) - f(x))_i / ((x + h e_g) - x)_j``
over the structure's entries (i, j) in the group's columns, in the same order; so the
Jacobian equals SciPy's to the last bit when each sample's residuals do not depend on the
batch they are evaluated in (the test compares the two).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:  # scipy loads when a path is refined, not at import
    from scipy.sparse import csr_matrix, spmatrix

Array = NDArray[np.float64]
Index = NDArray[np.int64]
#: Evaluates residual blocks: (G, n) perturbed points and each group's sample indices ->
#: each group's (len(samples), T) residuals at those samples.
BatchResiduals = Callable[[Array, list[Index]], list[Array]]


@dataclass(frozen=True)
class GroupedDifference:
    """The column groups and structure entries of a sparse Jacobian, row = sample * T + term.

    Attributes:
        shape: (m, n) of the Jacobian.
        terms: T, residual rows per sample.
        masks: (G, n) the columns each group perturbs.
        rows: each group's structure rows i.
        cols: each group's structure columns j.
        samples: each group's distinct samples (the rows' i // T), increasing.
        local: each group's rows as (position in its samples) * T + term.
    """

    shape: tuple[int, int]
    terms: int
    masks: NDArray[np.bool_]
    rows: list[Index]
    cols: list[Index]
    samples: list[Index]
    local: list[Index]

    @classmethod
    def of(cls, sparsity: spmatrix, terms: int) -> GroupedDifference:
        """The groups of SciPy's ``group_columns`` for a (m, n) structure of 0/1 entries."""
        # Here, not at the top: scipy 0.1-0.5 s more on `pipeweld --help`.
        from scipy.optimize._numdiff import group_columns
        from scipy.sparse import find

        groups = np.atleast_1d(group_columns(sparsity))
        structure = sparsity.tocsc()
        masks = np.array([groups == g for g in range(int(groups.max()) + 1)])
        rows, cols, samples, local = [], [], [], []
        for mask in masks:
            picked = np.flatnonzero(mask)
            i, j, _ = find(structure[:, picked])
            i = i.astype(np.int64)
            sample, term = np.divmod(i, terms)
            distinct, position = np.unique(sample, return_inverse=True)
            rows.append(i)
            cols.append(picked[j].astype(np.int64))
            samples.append(distinct.astype(np.int64))
            local.append(position.astype(np.int64) * terms + term)
        shape = (int(structure.shape[0]), int(structure.shape[1]))
        return cls(shape, terms, masks, rows, cols, samples, local)

    def jacobian(self, x: Array, f0: Array, batch: BatchResiduals, rel_step: float) -> csr_matrix:
        """The forward-difference Jacobian at ``x``, where the residuals are ``f0``.

        Args:
            x: (n,) the point.
            f0: (m,) the residuals there.
            batch: evaluates each group's samples at its perturbed point.
            rel_step: the relative step (SciPy's ``diff_step``).
        """
        from scipy.sparse import csr_matrix

        sign = (x >= 0).astype(float) * 2 - 1
        h = rel_step * sign * np.abs(x)
        dx = (x + h) - x
        h = np.where(dx == 0, np.finfo(float).eps ** 0.5 * sign * np.maximum(1.0, np.abs(x)), h)
        points = x[None, :] + h[None, :] * self.masks
        blocks = batch(points, self.samples)
        fractions = []
        for g, block in enumerate(blocks):
            df = block.ravel()[self.local[g]] - f0[self.rows[g]]
            fractions.append(df / (points[g] - x)[self.cols[g]])
        return csr_matrix(
            (np.hstack(fractions), (np.hstack(self.rows), np.hstack(self.cols))), shape=self.shape
        )
