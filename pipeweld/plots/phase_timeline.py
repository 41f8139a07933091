"""plots/phase_timeline.png of ``pipeweld cycle``: when each phase runs, and how fast.

Top: one bar per phase from its start to its end, labelled with its duration; the
weld's bar dwarfs the rest, so the time axis is split at the weld (left: up to the
weld's start, right: from its end). Bottom: each joint's speed over those two windows.
Takes plain arrays (no cycle objects: plots sit below the cycle layer). Built without
pyplot; :func:`pipeweld.plots.rendering.figure_bytes` turns it into bytes.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from pipeweld.plots.rendering import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

Array = NDArray[np.float64]


def phase_timeline_figure(
    names: Sequence[str], starts: Sequence[float], ends: Sequence[float], t: Array, dq: Array
) -> Figure:
    """The phase bars and the joint speeds [m/s, rad/s] over the cycle time ``t`` [s]."""
    fig = new_figure((11.0, 6.5))
    fig.set_layout_engine("constrained")
    axes = fig.subplots(2, 2, sharex="col", width_ratios=(1.0, 1.0))
    weld = list(names).index("weld") if "weld" in names else None
    windows = [(0.0, float(ends[-1]))] if weld is None else [
        (0.0, float(starts[weld]) + 2.0), (float(ends[weld]) - 2.0, float(ends[-1]))]
    colours = [f"C{k % 10}" for k in range(len(names))]
    for col, (lo, hi) in enumerate(windows[:2]):
        bars, speed = axes[0, col], axes[1, col]
        for k, (name, a, b) in enumerate(zip(names, starts, ends, strict=True)):
            bars.barh(k, b - a, left=a, color=colours[k])
            if b > lo and a < hi:
                bars.text(max(a, lo) + 0.01 * (hi - lo), k, f"{name} {b - a:.3g} s",
                          va="center", fontsize=8)
            speed.axvspan(a, b, color=colours[k], alpha=0.08, lw=0)
        inside = (t >= lo) & (t <= hi)
        for j in range(dq.shape[1]):
            speed.plot(t[inside], np.abs(dq[inside, j]), lw=1.0, label=f"|dq{j + 1}|")
        bars.set_yticks(range(len(names)), list(names))
        bars.invert_yaxis()
        bars.set_xlim(lo, hi)
        speed.set_xlabel("cycle time [s]")
        speed.set_ylabel("joint speed [m/s, rad/s]")
        speed.grid(alpha=0.3)
    axes[1, 0].legend(fontsize=7, ncols=2)
    if len(windows) == 1:
        axes[0, 1].set_visible(False)
        axes[1, 1].set_visible(False)
    fig.suptitle("weld cycle: phases and joint speeds (the weld's middle left out)")
    return fig
