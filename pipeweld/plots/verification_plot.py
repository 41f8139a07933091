"""plots/verification_xy.png: the simulated electrode tip against the seam circle."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from pipeweld.plots.axes import fix_equal_aspect_ticks, fix_ticks_in_view
from pipeweld.plots.rendering import figure_bytes, new_figure
from pipeweld.simulation.seam_errors import STANDOFF_TOLERANCE

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from pipeweld.simulation.seam_errors import SeamErrors
    from pipeweld.simulation.verification import VerificationRun

Array = NDArray[np.float64]

FIGSIZE = (11.0, 5.0)  # [inch]


@dataclass(frozen=True)
class TipTrace:
    """One simulated run as the figure draws it: time [s], tip x, z [m], standoff error [m]."""

    t: Array
    tip_position_in_world: Array
    standoff_error: Array
    label: str


@dataclass(frozen=True)
class VerificationXY:
    """What plots/verification_xy needs of a VerificationRun (small, picklable).

    Attributes:
        centre: seam centre x, z in the world [m].
        seam_radius: R + standoff [m].
        pipe_radius: outer radius R of the pipe [m].
        closed: the closed-loop run.
        peak_standoff_error: its peak |standoff error| over every step [m].
        open_loop: the open-loop run until it stopped, or None.
    """

    centre: tuple[float, float]
    seam_radius: float
    pipe_radius: float
    closed: TipTrace
    peak_standoff_error: float
    open_loop: TipTrace | None


def _trace(ver: SeamErrors, label: str) -> TipTrace:
    return TipTrace(np.asarray(ver.t), np.asarray(ver.tip_position_in_world),
                    np.asarray(ver.standoff_error), label)


def verification_xy_data(run: VerificationRun, pipe_radius: float) -> VerificationXY:
    """The :class:`VerificationXY` of a verification (``pipe_radius`` [m] is drawn)."""
    closed = run.closed_loop
    seam = closed.seam
    o = run.open_loop
    return VerificationXY(
        centre=(float(seam.centre_in_world[0]), float(seam.centre_in_world[1])),
        seam_radius=float(seam.radius), pipe_radius=float(pipe_radius),
        closed=_trace(closed, closed.simulation.law.replace("_", " ")),
        peak_standoff_error=float(closed.peak_standoff_error),
        open_loop=None if o is None else _trace(o, f"open loop (until t = {o.t[-1]:.3g} s)"),
    )  # fmt: skip


def verification_xy_figure(data: VerificationXY) -> Figure:
    """The figure: tip paths in the x-z plane (left), |standoff error| against time (right).

    Left, the pipe, the ideal seam circle, the closed-loop tip path and (dashed) the
    open-loop one until it stopped. Right, the magnitude of the standoff error against
    time [mm], log scale, with the limit dotted.
    """
    cx, cz = data.centre
    rs = data.seam_radius
    fig = new_figure(FIGSIZE)
    ax, ax_err = fig.subplots(1, 2, gridspec_kw=dict(
        width_ratios=[1.0, 1.3], left=0.07, right=0.98, bottom=0.11, top=0.92, wspace=0.22))
    a = np.linspace(0.0, 2.0 * np.pi, 721)
    ax.fill(cx + data.pipe_radius * np.cos(a), cz + data.pipe_radius * np.sin(a), color="0.85",
            label="pipe")  # fmt: skip
    ax.plot(cx + rs * np.cos(a), cz + rs * np.sin(a), color="k", lw=2.5,
            label=f"seam circle R + standoff = {rs:.4g} m")  # fmt: skip
    tip = data.closed.tip_position_in_world
    ax.plot(tip[:, 0], tip[:, 1], color="tab:red", lw=1.0,
            label=f"simulated tip, {data.closed.label}")  # fmt: skip
    if data.open_loop is not None:
        tip_o = data.open_loop.tip_position_in_world
        ax.plot(tip_o[:, 0], tip_o[:, 1], color="tab:blue", lw=1.0, ls="--",
                label=data.open_loop.label)  # fmt: skip
    pad = 0.3 * rs
    ax.set_xlim(cx - rs - pad, cx + rs + pad)
    ax.set_ylim(cz - rs - pad, cz + rs + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title("electrode tip path (forward dynamics)")
    ax.legend(loc="lower left", fontsize=7)
    floor = 1e-12  # [mm], so that an exact zero shows on the log axis

    def magnitude_mm(err: Array) -> Array:
        return np.maximum(np.abs(err) * 1000.0, floor)

    ax_err.semilogy(data.closed.t, magnitude_mm(data.closed.standoff_error), color="tab:red",
                    lw=1.0, label=data.closed.label)  # fmt: skip
    if data.open_loop is not None:
        o = data.open_loop
        ax_err.semilogy(o.t, magnitude_mm(o.standoff_error), color="tab:blue", lw=1.0, ls="--",
                        label="open loop")  # fmt: skip
    ax_err.axhline(STANDOFF_TOLERANCE * 1000.0, color="0.4", lw=0.8, ls=":")
    ax_err.set_xlabel("t [s]")
    ax_err.set_ylabel("|standoff error| [mm]")
    ax_err.set_title(
        f"peak {data.peak_standoff_error * 1000.0:.3g} mm "
        f"(limit {STANDOFF_TOLERANCE * 1000.0:.2g} mm, dotted)"
    )
    ax_err.legend(loc="upper right", fontsize=7)
    ax_err.grid(True, alpha=0.3)
    fix_equal_aspect_ticks(ax)  # build only the ticks that are drawn (see pipeweld.plots.axes)
    fix_ticks_in_view(ax_err.xaxis)
    return fig


def verification_xy_png(run: VerificationRun, pipe_radius: float, fmt: str = "png") -> bytes:
    """plots/verification_xy.<fmt> of ``run``: the figure's file contents.

    Args:
        run: the verification.
        pipe_radius: outer radius R of the pipe [m] (drawn).
        fmt: image format (``png``, ``pdf``, ``svg``).

    Returns:
        The image file's bytes (at :data:`pipeweld.plots.rendering.DPI`).
    """
    return figure_bytes(verification_xy_figure(verification_xy_data(run, pipe_radius)), fmt)
