"""plots/pareto.png of ``pipeweld design --optimize``: the working designs' mass and price.

One grey dot per working candidate with a price (those without one are counted in the
legend), at its moving mass [kg] and its parts'
list price [USD]; the Pareto front's members drawn over them as large markers coloured
by their least safety margin [-] (a colour bar; a member without one is drawn hollow),
each labelled with that margin, and joined by the front's staircase. The design the
search returns is ringed when it is drawn (``design.objective: pareto``: the member with
the largest least margin; otherwise the lightest working design).

Takes plain arrays (no candidate objects), built without pyplot;
:func:`pipeweld.plots.rendering.figure_bytes` turns it into bytes. Nothing here writes
files.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.plots.rendering import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "CHOSEN_GID",
    "DESIGNS_GID",
    "FRONT_GID",
    "PARETO_SIZE",
    "STAIRS_GID",
    "pareto_figure",
]

Array = NDArray[np.float64]

#: Figure size [inch].
PARETO_SIZE = (8.0, 5.5)
#: The artists' ids (``get_gid``): every priced working design, the front's markers, its
#: staircase, the chosen member's ring.
DESIGNS_GID = "designs"
FRONT_GID = "front"
STAIRS_GID = "front staircase"
CHOSEN_GID = "chosen"


def _arrays(mass: ArrayLike, price: ArrayLike, on_front: ArrayLike, margin: ArrayLike
            ) -> tuple[Array, Array, NDArray[np.bool_], Array]:
    m, p = np.asarray(mass, dtype=float), np.asarray(price, dtype=float)
    f, g = np.asarray(on_front, dtype=bool), np.asarray(margin, dtype=float)
    if not m.shape == p.shape == f.shape == g.shape or m.ndim != 1:
        raise ValueError(f"mass, price, on_front and margin must be (N,) alike, got "
                         f"{m.shape}, {p.shape}, {f.shape} and {g.shape}")
    if not (np.isfinite(m).all() and np.isfinite(p).all()):
        raise ValueError("mass and price must be finite (only priced designs are drawn)")
    return m, p, f, g


def pareto_figure(mass: ArrayLike, price: ArrayLike, on_front: ArrayLike, margin: ArrayLike,
                  chosen: int | None = None, unpriced: int = 0,
                  title: str = "design --optimize: moving mass and price") -> Figure:
    """Every priced working design, the front highlighted and coloured by its least margin.

    Args:
        mass: (N,) moving mass of each priced working design [kg].
        price: (N,) its parts' list price [USD].
        on_front: (N,) whether it is on the Pareto front.
        margin: (N,) its least safety margin [-] (NaN: none).
        chosen: the index of the returned design, ringed (None: none).
        unpriced: the working designs without a price (not drawn, counted in the legend).
        title: the figure title.

    Raises:
        ValueError: when the four are not (N,) arrays of one length, or a mass or a
            price is not finite.
    """
    m, p, f, g = _arrays(mass, price, on_front, margin)
    fig = new_figure(PARETO_SIZE)
    ax = fig.add_subplot(1, 1, 1)
    ax.plot(m, p, ls="none", marker="o", ms=4, color="0.7",
            label=f"working designs with a price ({len(m)})", gid=DESIGNS_GID)
    k = np.flatnonzero(f)
    k = k[np.lexsort((p[k], m[k]))]
    if len(k):
        ax.plot(m[k], p[k], drawstyle="steps-post", lw=1.0, color="0.3", gid=STAIRS_GID)
        has = np.isfinite(g[k])
        lo, hi = (float(g[k][has].min()), float(g[k][has].max())) if has.any() else (1, 2)
        from matplotlib import colormaps

        cmap = colormaps["viridis"].with_extremes(bad="white")
        sc = ax.scatter(m[k], p[k], c=g[k], cmap=cmap, vmin=lo,
                        vmax=hi if hi > lo else lo + 1.0, s=60, edgecolors="k", zorder=3,
                        plotnonfinite=True, label=f"Pareto front ({len(k)})", gid=FRONT_GID)
        fig.colorbar(sc, ax=ax, label="least safety margin [-]")
        for i in k:
            text = "-" if not np.isfinite(g[i]) else f"{g[i]:.3g}"
            ax.annotate(text, (m[i], p[i]), textcoords="offset points", xytext=(5, 5),
                        fontsize=7)
    if chosen is not None:
        ax.plot([m[chosen]], [p[chosen]], ls="none", marker="o", ms=14, mfc="none",
                mec="tab:red", mew=1.5, label="returned design", gid=CHOSEN_GID)
    if unpriced:
        ax.plot([], [], ls="none", label=f"working without a price, not drawn ({unpriced})")
    ax.set_title(title)
    ax.set_xlabel("moving mass [kg]")
    ax.set_ylabel("list price of the parts [USD]")
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    return fig
