"""plots/phase_timeline.png of ``pipeweld cycle``: when each phase runs, and how fast.

Top: one bar per phase from its start to its end, labelled with its duration; the
weld's bar dwarfs the rest, so the time axis is split at the weld (left: up to the
weld's start, right: from its end). Bottom: each joint's speed over those two windows.

A multi-pass cycle (more than one weld phase, :func:`procedure_timeline_figure`) has
some eighty phases: one row per kind of phase instead (park, rewind, weld, transfer,
interpass, ...), each phase a bar on its row at its times, the welds labelled with their
arc (``1A`` is pass 1, half A), over the whole cycle.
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
    names: Sequence[str], starts: Sequence[float], ends: Sequence[float], t: Array, dq: Array,
    labels: Sequence[str] | None = None,
) -> Figure:
    """The phase bars and the joint speeds [m/s, rad/s] over the cycle time ``t`` [s].

    ``labels``: each phase's arc label, for a multi-pass cycle's welds.
    """
    if list(names).count("weld") > 1:
        return procedure_timeline_figure(names, starts, ends, t, dq, labels)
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


def arc_tag(label: str) -> str:
    """``1A`` for ``pass 1 root half A``, ``3`` for a whole pass ``pass 3 cap``; else ``label``."""
    words = label.split()
    if len(words) < 2 or words[0] != "pass":
        return label
    half = words[-1] if len(words) >= 4 and words[-2] == "half" else ""
    return words[1] + half


def procedure_timeline_figure(
    names: Sequence[str], starts: Sequence[float], ends: Sequence[float], t: Array, dq: Array,
    labels: Sequence[str] | None = None,
) -> Figure:
    """A multi-pass cycle's timeline: a row per kind of phase, and the joint speeds.

    Args:
        names: each phase's kind (``weld``, ``transfer``, ...), in cycle order.
        starts: each phase's start [s].
        ends: each phase's end [s].
        t: (N,) sample times [s].
        dq: (N, 6) joint speeds [m/s, rad/s].
        labels: each phase's arc label (``pass 1 root half A``; "" off the arcs), or None.
    """
    kinds = list(dict.fromkeys(names))
    colour = {kind: f"C{k % 10}" for k, kind in enumerate(kinds)}
    fig = new_figure((11.0, 6.5))
    fig.set_layout_engine("constrained")
    bars, speed = fig.subplots(2, 1, sharex=True, height_ratios=(1.0, 1.0))
    for k, (name, a, b) in enumerate(zip(names, starts, ends, strict=True)):
        row = kinds.index(name)
        # the edge keeps a 0.5 s dwell visible on a one-hour axis
        bars.barh(row, b - a, left=a, color=colour[name], edgecolor=colour[name], lw=0.8)
        speed.axvspan(a, b, color=colour[name], alpha=0.08, lw=0)
        if name == "weld" and labels is not None and labels[k]:
            bars.text(0.5 * (a + b), row - 0.45, arc_tag(labels[k]), ha="center",
                      va="bottom", fontsize=7)
    for j in range(dq.shape[1]):
        speed.plot(t, np.abs(dq[:, j]), lw=0.8, label=f"|dq{j + 1}|")
    bars.set_yticks(range(len(kinds)), kinds)
    bars.invert_yaxis()
    bars.set_xlim(0.0, float(ends[-1]))
    bars.grid(axis="x", alpha=0.3)
    speed.set_xlabel("cycle time [s]")
    speed.set_ylabel("joint speed [m/s, rad/s]")
    speed.grid(alpha=0.3)
    speed.legend(fontsize=7, ncols=6)
    welds = list(names).count("weld")
    fig.suptitle(f"weld cycle: {welds} arcs, phases by kind and joint speeds")
    return fig
