"""plots/verification_xy.png: the simulated electrode tip against the seam circle."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from pipeweld.simulation.seam_errors import STANDOFF_TOLERANCE

if TYPE_CHECKING:
    from pipeweld.simulation.verification import VerificationRun

Array = NDArray[np.float64]


def verification_xy_png(
    run: VerificationRun, pipe_radius: float, dpi: int = 110, fmt: str = "png"
) -> bytes:
    """plots/verification_xy.png: the simulated tip path against the seam circle.

    Left, the x-z plane: the pipe, the ideal seam circle, the closed-loop tip
    path and (dashed) the open-loop one until it stopped. Right, the magnitude of
    the standoff error against time [mm], log scale, with the limit dotted.
    Rendered with the Agg backend (no display).

    Args:
        run: the verification.
        pipe_radius: outer radius R of the pipe [m] (drawn).
        dpi: resolution.
        fmt: image format for matplotlib (``png``, ``pdf``, ``svg``).

    Returns:
        The image file's bytes.
    """
    import io

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    closed = run.closed_loop
    seam = closed.seam
    cx, cz = seam.centre_in_world
    fig = Figure(figsize=(11.0, 5.0))
    FigureCanvasAgg(fig)
    ax, ax_err = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.0, 1.3]})
    a = np.linspace(0.0, 2.0 * np.pi, 721)
    ax.fill(cx + pipe_radius * np.cos(a), cz + pipe_radius * np.sin(a), color="0.85",
            label="pipe")  # fmt: skip
    ax.plot(cx + seam.radius * np.cos(a), cz + seam.radius * np.sin(a), color="k", lw=2.5,
            label=f"seam circle R + standoff = {seam.radius:.4g} m")  # fmt: skip
    tip = closed.tip_position_in_world
    ax.plot(tip[:, 0], tip[:, 1], color="tab:red", lw=1.0,
            label=f"simulated tip, {closed.simulation.law.replace('_', ' ')}")  # fmt: skip
    if run.open_loop is not None:
        tip_o = run.open_loop.tip_position_in_world
        ax.plot(tip_o[:, 0], tip_o[:, 1], color="tab:blue", lw=1.0, ls="--",
                label=f"open loop (until t = {run.open_loop.t[-1]:.3g} s)")  # fmt: skip
    pad = 0.3 * seam.radius
    ax.set_xlim(cx - seam.radius - pad, cx + seam.radius + pad)
    ax.set_ylim(cz - seam.radius - pad, cz + seam.radius + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title("electrode tip path (forward dynamics)")
    ax.legend(loc="lower left", fontsize=7)
    floor = 1e-12  # [mm], so that an exact zero shows on the log axis

    def magnitude_mm(err: Array) -> Array:
        return np.maximum(np.abs(err) * 1000.0, floor)

    ax_err.semilogy(closed.t, magnitude_mm(closed.standoff_error), color="tab:red", lw=1.0,
                    label=closed.simulation.law.replace("_", " "))  # fmt: skip
    if run.open_loop is not None:
        o = run.open_loop
        ax_err.semilogy(o.t, magnitude_mm(o.standoff_error), color="tab:blue", lw=1.0, ls="--",
                        label="open loop")  # fmt: skip
    ax_err.axhline(STANDOFF_TOLERANCE * 1000.0, color="0.4", lw=0.8, ls=":")
    ax_err.set_xlabel("t [s]")
    ax_err.set_ylabel("|standoff error| [mm]")
    ax_err.set_title(
        f"peak {closed.peak_standoff_error * 1000.0:.3g} mm "
        f"(limit {STANDOFF_TOLERANCE * 1000.0:.2g} mm, dotted)"
    )
    ax_err.legend(loc="upper right", fontsize=7)
    ax_err.grid(True, alpha=0.3)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=dpi)
    return buf.getvalue()
