"""Maps of a parameter sweep over two of its axes: feasibility by reason, and heatmaps.

Each function takes plain arrays, one entry per map cell (the sweep collapses the other
axes first, see :mod:`pipeweld.sweep.atlas`), and returns a figure for
:func:`pipeweld.plots.rendering.figure_bytes`. Cells are drawn as squares at their
(x, y), so a grid and a Latin hypercube draw alike. Nothing here writes files.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from pipeweld.plots.rendering import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: Figure size of every map [inch].
MAP_SIZE = (7.0, 5.0)
#: Colours of the feasibility map: feasible first, then the reasons in a fixed order.
REASON_COLOURS = {
    "feasible": "tab:green",
    "pipe_clearance": "tab:red",
    "floor_clearance": "tab:brown",
    "plinth_clearance": "tab:orange",
    "position_limit": "tab:purple",
    "velocity_limit": "tab:pink",
    "effort_limit": "tab:olive",
    "planner": "tab:blue",
    "config": "tab:gray",
    "error": "black",
}
_OTHER_COLOURS = ("tab:cyan", "gold", "navy", "maroon", "teal")


def _marker_size(x: np.ndarray, y: np.ndarray) -> float:
    """Marker area [pt^2] so that neighbouring cells of a grid about touch."""
    cells = max(len(np.unique(x)), len(np.unique(y)), 1)
    return float(np.clip((300.0 / cells) ** 2, 4.0, 900.0))


def _axes(fig: Figure, title: str, x_label: str, y_label: str):
    ax = fig.add_subplot(1, 1, 1)
    ax.set_title(title)
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.grid(True, lw=0.3, alpha=0.5)
    return ax


def feasibility_figure(x: ArrayLike, y: ArrayLike, reasons: Sequence[str], x_label: str,
                       y_label: str, title: str = "Feasibility") -> Figure:
    """Feasibility map: one square per cell, coloured by ``feasible`` or the reason it is not.

    Args:
        x: (N,) cell abscissae (the first atlas axis's values).
        y: (N,) cell ordinates (the second atlas axis's values).
        reasons: (N,) ``"feasible"`` or a reason (``pipe_clearance``, ``planner``, ...).
        x_label: the x axis label with its unit.
        y_label: the y axis label with its unit.
        title: the figure title.
    """
    xs, ys = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    fig = new_figure(MAP_SIZE)
    ax = _axes(fig, title, x_label, y_label)
    names = sorted(set(reasons), key=lambda r: (r not in REASON_COLOURS,
                                                list(REASON_COLOURS).index(r)
                                                if r in REASON_COLOURS else 0, r))
    size = _marker_size(xs, ys)
    others = iter(_OTHER_COLOURS * (1 + len(names) // len(_OTHER_COLOURS)))
    for name in names:
        mask = np.array([r == name for r in reasons], dtype=bool)
        colour = REASON_COLOURS.get(name) or next(others)
        ax.scatter(xs[mask], ys[mask], s=size, marker="s", color=colour,
                   label=f"{name} ({int(mask.sum())})", edgecolors="none")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8,
              markerscale=min(1.0, (40.0 / size) ** 0.5))
    fig.tight_layout()
    return fig


def heatmap_figure(x: ArrayLike, y: ArrayLike, values: ArrayLike, x_label: str, y_label: str,
                   value_label: str, title: str, cmap: str = "viridis") -> Figure:
    """Heatmap of one value per cell; a cell without a value (NaN) is drawn hollow.

    Args:
        x: (N,) cell abscissae.
        y: (N,) cell ordinates.
        values: (N,) the value of each cell, NaN where none (e.g. the planner refused it).
        x_label: the x axis label with its unit.
        y_label: the y axis label with its unit.
        value_label: the colour bar's label with the unit.
        title: the figure title.
        cmap: matplotlib colour map name.
    """
    xs, ys = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    vs = np.asarray(values, dtype=float)
    fig = new_figure(MAP_SIZE)
    ax = _axes(fig, title, x_label, y_label)
    size = _marker_size(xs, ys)
    known = np.isfinite(vs)
    if (~known).any():
        ax.scatter(xs[~known], ys[~known], s=size, marker="s", facecolors="none",
                   edgecolors="0.6", label="no value")
        ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.06), fontsize=8,
                  markerscale=min(1.0, (40.0 / size) ** 0.5))
    if known.any():
        points = ax.scatter(xs[known], ys[known], c=vs[known], s=size, marker="s", cmap=cmap,
                            edgecolors="none")
        fig.colorbar(points, ax=ax, label=value_label)
    fig.tight_layout()
    return fig
