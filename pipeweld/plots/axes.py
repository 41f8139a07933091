"""Axis helpers of the weld diagrams: ramps shaded, steady-part scaling, units, round-off.

The start and stop ramps of the time law (``weld.ramp_time`` seconds at each end)
carry the only accelerations of a weld at constant travel speed, so their peaks can
be many times the steady values; drawn to scale, they would flatten the steady weld
into a line. :func:`scale_to_steady_part` scales an axis to the samples between the
ramps and marks each clipped extreme with its value; :func:`shade_ramps` shades the
ramps. Tick labels are plain numbers: no offset, no ×10ⁿ multiplier.

Ticks cost most of a diagram's drawing time (a tick object is two lines, a grid line
and two labels): :func:`fix_ticks_in_view` builds only the ticks matplotlib draws, and
:func:`bare_x_ticks` draws the label-less ticks of a shared x axis as two lines.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

#: SI prefixes for forces and torques, largest first: (factor, prefix).
SI_PREFIXES = ((1e3, "k"), (1.0, ""), (1e-3, "m"), (1e-6, "µ"))
#: Matplotlib gid of the ramp shading (tests find the spans by it).
RAMP_GID = "ramp"
#: Multiple of the float64 epsilon below which a value is round-off of a coordinate.
ROUND_OFF_ULPS = 1000.0


def round_off_level(scale: float) -> float:
    """Largest value that is floating-point round-off on quantities of size ``scale``.

    ``ROUND_OFF_ULPS`` machine epsilons of ``scale`` (e.g. 8.9e-13 m on a 4 m
    coordinate): a few hundred float64 operations (a forward-kinematics chain and a
    hypot) cannot be trusted beyond that.
    """
    return ROUND_OFF_ULPS * float(np.finfo(np.float64).eps) * abs(scale)


def value_text(value: float) -> str:
    """A value with four significant digits, e.g. ``0.1083`` or ``6.217e-09``."""
    return f"{value:.4g}"


def steady_mask(t: Array, ramp_time: float) -> NDArray[np.bool_]:
    """The samples between the start and the stop ramp (all, if fewer than 2 are)."""
    t = np.asarray(t, dtype=float)
    mask = (t >= t[0] + ramp_time) & (t <= t[-1] - ramp_time)
    return mask if np.count_nonzero(mask) >= 2 else np.ones(t.shape, dtype=bool)


def si_unit(values: Array, unit: str, t: Array, ramp_time: float) -> tuple[float, str]:
    """Factor and prefixed unit for ``values`` so the steady peak reads 1..1000.

    Args:
        values: (N,) values in ``unit`` (SI, e.g. N or N·m).
        unit: the SI unit.
        t: (N,) time [s].
        ramp_time: ramp length [s] (the steady part sets the prefix).

    Returns:
        ``(factor, unit)``: plot ``values / factor`` in the returned unit, e.g. ``(1e-6, "µN")``.
    """
    peak = float(np.max(np.abs(np.asarray(values)[steady_mask(t, ramp_time)])))
    if peak == 0.0:
        return 1.0, unit
    factor, prefix = next(((f, p) for f, p in SI_PREFIXES if peak >= f), SI_PREFIXES[-1])
    return factor, prefix + unit


def shade_ramps(ax: Any, t_start: float, t_end: float, ramp_time: float) -> None:
    """Shade [t_start, t_start + ramp_time] and [t_end - ramp_time, t_end] (grey, behind)."""
    # Here, not at the top: matplotlib ~0.4 s more on `pipeweld --help`.
    from matplotlib.collections import PolyCollection

    if ramp_time <= 0.0:
        return
    spans = [[(lo, 0.0), (lo, 1.0), (hi, 1.0), (hi, 0.0)]
             for lo, hi in ((t_start, t_start + ramp_time), (t_end - ramp_time, t_end))]
    ax.add_collection(PolyCollection(spans, facecolors="0.85", edgecolors="none", linewidths=0,
                                     zorder=0, gid=RAMP_GID, transform=ax.get_xaxis_transform()),
                      autolim=False)


def plain_ticks(ax: Any) -> None:
    """Plain y tick labels: no offset text, no scientific multiplier."""
    # Here, not at the top: matplotlib ~0.4 s more on `pipeweld --help`.
    from matplotlib.ticker import ScalarFormatter

    formatter = ScalarFormatter(useOffset=False)
    formatter.set_scientific(False)
    ax.yaxis.set_major_formatter(formatter)


def fix_ticks_in_view(axis: Any, nbins: int | Literal["auto"] = "auto") -> Array:
    """Fix an axis's major ticks to the ones matplotlib's default locator draws in its view.

    The default locator (``MaxNLocator`` with the ``AutoLocator`` steps) also returns
    one location beyond each end of the view, which matplotlib turns into a tick object
    with its lines and labels and then leaves undrawn; on a diagram of six panels those
    are a fifth of the ticks. This computes the locations once, keeps those inside the
    view (with matplotlib's tolerance of 1e-10 of its width) and fixes them, so the same
    ticks are drawn and only they are built. On shared axes the one call fixes the ticks
    of all of them. Call it when the view is final (after the data and the limits are
    set, without an aspect still to apply).

    Args:
        axis: a matplotlib ``XAxis`` or ``YAxis`` on a linear scale.
        nbins: the locator's ``nbins`` (``"auto"``: from the axis length, as the default).

    Returns:
        The tick locations, in data units, ascending.
    """
    # Here, not at the top: matplotlib ~0.4 s more on `pipeweld --help`.
    from matplotlib.ticker import FixedLocator, MaxNLocator

    locator = MaxNLocator(nbins, steps=[1, 2, 2.5, 5, 10])
    locator.set_axis(axis)
    lo, hi = sorted(axis.get_view_interval())
    locs = np.asarray(locator.tick_values(lo, hi), dtype=float)
    tol = 1e-10 * (hi - lo)
    locs = locs[(locs >= lo - tol) & (locs <= hi + tol)]
    axis.set_major_locator(FixedLocator(locs))
    return locs


def bare_x_ticks(ax: Any, locs: Array, grid_alpha: float) -> None:
    """Tick marks and grid lines at ``locs`` on an x axis whose labels are hidden, as two artists.

    The upper panels of a ``sharex`` column hide their x tick labels; matplotlib would
    still build a tick object (two lines, a grid line and two labels) per location. This
    turns the axis's own ticks off, which builds none of them (matplotlib >= 3.11; older
    versions still build them, tried with 3.8.4-3.10.0), and draws the same marks
    (``xtick.major.*`` and ``xtick.direction`` of the rc) and grid lines (``grid.*``)
    with one line each: the same pixels.

    Args:
        ax: a matplotlib Axes on a linear x scale.
        locs: (N,) tick locations in data units, e.g. from :func:`fix_ticks_in_view`.
        grid_alpha: opacity of the grid lines (as given to ``Axes.grid``).
    """
    # Here, not at the top: matplotlib ~0.4 s more on `pipeweld --help`.
    import matplotlib as mpl
    from matplotlib.lines import Line2D
    from matplotlib.markers import TICKDOWN, TICKUP

    ax.tick_params(axis="x", which="major", bottom=False, top=False, labelbottom=False,
                   labeltop=False, gridOn=False)
    x = np.asarray(locs, dtype=float)
    rc = mpl.rcParams
    gx = np.column_stack([x, x, np.full_like(x, np.nan)]).ravel()
    gy = np.tile([0.0, 1.0, np.nan], len(x))
    ax.add_line(Line2D(gx, gy, color=rc["grid.color"], alpha=grid_alpha, lw=rc["grid.linewidth"],
                       ls=rc["grid.linestyle"], transform=ax.get_xaxis_transform(), zorder=1.5))
    marker: Any = TICKDOWN if rc["xtick.direction"] == "out" else TICKUP  # "out" or "in"
    ax.add_line(Line2D(x, np.zeros_like(x), ls="none", marker=marker, color=rc["xtick.color"],
                       ms=rc["xtick.major.size"], mew=rc["xtick.major.width"], clip_on=False,
                       transform=ax.get_xaxis_transform(), zorder=1.5))


def fix_equal_aspect_ticks(ax: Any) -> None:
    """:func:`fix_ticks_in_view` on both axes of an equal-aspect Axes, its box applied first.

    ``apply_aspect`` shrinks the box as the draw would (the automatic number of ticks
    depends on the box); call it when the limits are final.
    """
    ax.apply_aspect()
    fix_ticks_in_view(ax.xaxis)
    fix_ticks_in_view(ax.yaxis)


def scale_to_steady_part(ax: Any, t: Array, values: Array, ramp_time: float, unit: str) -> None:
    """Scale the y axis to the steady part and mark the extremes the ramps push beyond it.

    The limits are the steady part's range plus 6 % (5 % of the value, or of the whole
    series' peak, when the steady part is constant). An extreme outside them gets a
    triangle on the axis edge and its value and time.

    Args:
        ax: the matplotlib Axes, with ``values`` already drawn against ``t``.
        t: (N,) time [s].
        values: (N,) the plotted values, in ``unit``.
        ramp_time: ramp length [s].
        unit: unit of the values, for the marks.
    """
    t = np.asarray(t, dtype=float)
    values = np.asarray(values, dtype=float)
    steady = values[steady_mask(t, ramp_time)]
    lo, hi = float(np.min(steady)), float(np.max(steady))
    if hi > lo:
        pad = 0.06 * (hi - lo)
    else:
        peak = float(np.max(np.abs(values)))
        pad = 0.05 * abs(hi) if hi != 0.0 else (0.05 * peak if peak > 0.0 else 1.0)
    bottom, top = lo - pad, hi + pad
    ax.set_ylim(bottom, top)
    plain_ticks(ax)
    mid = 0.5 * (t[0] + t[-1])
    if np.any(values > top):
        i = int(np.argmax(values))
        _mark_clipped(ax, float(t[i]), float(values[i]), top, True, t[i] < mid, unit)
    if np.any(values < bottom):
        i = int(np.argmin(values))
        _mark_clipped(ax, float(t[i]), float(values[i]), bottom, False, t[i] < mid, unit)


def _mark_clipped(ax: Any, t: float, value: float, edge: float, up: bool, left: bool,
                  unit: str) -> None:
    """A triangle on the axis edge at ``t`` and the clipped value beside it."""
    ax.plot([t], [edge], marker="^" if up else "v", color="k", ms=7, clip_on=False, zorder=5)
    ax.annotate(
        f"ramp peak {value_text(value)} {unit} at t = {t:.3g} s",
        xy=(t, edge), xytext=(10 if left else -10, -6 if up else 6), textcoords="offset points",
        ha="left" if left else "right", va="top" if up else "bottom", fontsize=8,
        bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.6", alpha=0.9),
    )
