"""plots/pareto (pipeweld.plots.pareto): the points are the inputs, the front its members."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.plots.pareto import (
    CHOSEN_GID,
    DESIGNS_GID,
    FRONT_GID,
    STAIRS_GID,
    pareto_figure,
)
from pipeweld.plots.rendering import figure_bytes


def _artist(fig, gid):
    ax = fig.axes[0]
    found = [a for a in [*ax.lines, *ax.collections] if a.get_gid() == gid]
    assert len(found) == 1, gid
    return found[0]


@pytest.fixture
def designs():
    rng = np.random.default_rng(7)
    n = 30
    mass = rng.uniform(5.0, 40.0, n)
    price = rng.uniform(500.0, 5000.0, n)
    # the front by a brute-force loop: nothing else is no heavier and no dearer
    front = np.array([not any(mass[j] <= mass[i] and price[j] <= price[i] and j != i
                              and (mass[j], price[j]) != (mass[i], price[i])
                              for j in range(n)) for i in range(n)])
    margin = rng.uniform(1.0, 2.5, n)
    margin[np.flatnonzero(front)[0]] = math.nan  # a member without a margin
    return mass, price, front, margin


def test_every_design_is_drawn_and_the_front_coloured_by_its_margin(designs):
    mass, price, front, margin = designs
    chosen = int(np.flatnonzero(front)[-1])
    fig = pareto_figure(mass, price, front, margin, chosen, unpriced=3)
    dots = _artist(fig, DESIGNS_GID)
    np.testing.assert_array_equal(dots.get_xdata(), mass)
    np.testing.assert_array_equal(dots.get_ydata(), price)
    order = np.flatnonzero(front)[np.argsort(mass[front], kind="stable")]
    sc = _artist(fig, FRONT_GID)
    np.testing.assert_array_equal(sc.get_offsets(), np.column_stack([mass, price])[order])
    np.testing.assert_array_equal(np.ma.filled(sc.get_array(), np.nan), margin[order])
    stairs = _artist(fig, STAIRS_GID)
    np.testing.assert_array_equal(stairs.get_xdata(), mass[order])
    assert np.all(np.diff(stairs.get_ydata()) < 0)  # a front: dearer as it gets lighter
    ring = _artist(fig, CHOSEN_GID)
    assert list(ring.get_xdata()) == [mass[chosen]]
    labels = sorted(t.get_text() for t in fig.axes[0].texts)
    expected = sorted("-" if math.isnan(g) else f"{g:.3g}" for g in margin[order])
    assert labels == expected
    assert len(fig.axes) == 2  # the colour bar
    legend = fig.axes[0].get_legend_handles_labels()[1]
    assert "working without a price, not drawn (3)" in legend
    assert f"working designs with a price ({len(mass)})" in legend
    assert figure_bytes(fig, "png")[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_inputs_are_refused():
    with pytest.raises(ValueError, match="alike"):
        pareto_figure([1.0, 2.0], [1.0], [True, False], [1.0, 1.0])
    with pytest.raises(ValueError, match="finite"):
        pareto_figure([1.0, math.nan], [1.0, 2.0], [True, False], [1.0, 1.0])
