"""Drawings of the work cell: arm poses with the pipe, the seam, the plinth column and the floor.

Matplotlib is imported lazily inside the functions (it is slow to import and
needs a non-interactive backend for files). Nothing here writes files; callers
turn the returned figure into bytes with :func:`pipeweld.plots.rendering.figure_bytes`
and save them through :mod:`pipeweld.outputs.atomic`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from pipeweld.config.job_config import Config
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.plots.rendering import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure


def plot_poses(
    ax: Any,
    cfg: Config,
    q_samples: ArrayLike,
    labels: list[str] | None = None,
    cmap: str = "viridis",
) -> None:
    """Draw arm poses with the pipe, the seam circle, the plinth column and the floor.

    Args:
        ax: a matplotlib Axes (x horizontal, z up, equal aspect is set).
        cfg: the configuration (pipe, link lengths, weld standoff).
        q_samples: (K, 6) or (6,) joint coordinates of the poses to draw.
        labels: optional legend label of each pose.
        cmap: matplotlib colour map name for the poses.
    """
    # Here, not at the top: matplotlib ~0.4 s more on `pipeweld --help`.
    from matplotlib import colormaps
    from matplotlib.patches import Circle

    q = np.atleast_2d(np.asarray(q_samples, dtype=float))
    pose = forward_kinematics(q, cfg.robot.lengths)
    pts = pose.joint_positions_in_world  # (K, 6, 2)
    centre = (cfg.pipe.distance, cfg.pipe.centre_height)
    ax.add_patch(Circle(centre, cfg.pipe.radius, color="0.75", zorder=1, label="pipe"))
    ax.add_patch(
        Circle(centre, cfg.seam_radius, fill=False, ls="--", lw=1.2, color="tab:red", zorder=2,
               label="seam circle")
    )
    top = float(q[0, 0])
    ax.plot([0.0, 0.0], [0.0, top], color="0.3", lw=4, solid_capstyle="butt", zorder=2,
            label="plinth")  # fmt: skip
    colours = colormaps[cmap](np.linspace(0.0, 1.0, max(len(q), 2)))
    for i, p in enumerate(pts):
        label = labels[i] if labels is not None and i < len(labels) else None
        ax.plot(p[:, 0], p[:, 1], "-o", ms=2.5, lw=1.2, color=colours[i], zorder=3, label=label)
        ax.plot(p[-1, 0], p[-1, 1], "x", ms=4, color="tab:red", zorder=4,
                label="electrode tip" if i == 0 else None)
    xs = np.concatenate([pts[..., 0].ravel(), [0.0, cfg.pipe.distance + cfg.pipe.radius]])
    zs = np.concatenate([pts[..., 1].ravel(), [0.0, cfg.pipe.centre_height + cfg.pipe.radius]])
    pad = 0.5
    lo, hi = xs.min() - pad, xs.max() + pad
    ax.axhspan(-1.0, 0.0, color="0.55", zorder=0)  # the floor, across any later x limits
    ax.axhline(0.0, color="0.2", lw=1.0)
    ax.set_xlim(lo, hi)
    ax.set_ylim(-0.3, zs.max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")


def poses_figure(
    cfg: Config, phi: ArrayLike, q_samples: ArrayLike, count: int = 10, columns: int = 5
) -> Figure:
    """A strip of panels, one arm pose each, at ``count`` seam angles spread over the weld.

    Args:
        cfg: the configuration.
        phi: (M,) seam angles of the samples [rad].
        q_samples: (M, 6) joint coordinates at those angles.
        count: number of poses (panels) to draw, 8..12 is readable.
        columns: panels per row.

    Returns:
        The matplotlib Figure (not saved).
    """
    phi = np.asarray(phi, dtype=float)
    q = np.atleast_2d(np.asarray(q_samples, dtype=float))
    idx = np.unique(np.linspace(0, len(phi) - 1, count).round().astype(int))
    rows = math.ceil(len(idx) / columns)
    fig = new_figure((3.2 * columns, 3.0 * rows))
    fig.set_layout_engine("constrained")
    axes = fig.subplots(rows, columns, squeeze=False)
    for ax in axes.ravel()[len(idx):]:
        ax.set_axis_off()
    for ax, i in zip(axes.ravel(), idx, strict=False):
        plot_poses(ax, cfg, q[i : i + 1], cmap="tab10")
        ax.set_title(f"phi = {math.degrees(phi[i]):.0f} deg", fontsize=9)
        ax.tick_params(labelsize=7)
    drawn = axes.ravel()[: len(idx)]
    xlo = min(ax.get_xlim()[0] for ax in drawn)
    xhi = max(ax.get_xlim()[1] for ax in drawn)
    zhi = max(ax.get_ylim()[1] for ax in drawn)
    for ax in drawn:  # one scale for every panel, so that poses compare
        ax.set_xlim(xlo, xhi)
        ax.set_ylim(-0.3, zhi)
    fig.suptitle(f"{cfg.name}: arm poses along the weld (d = {cfg.pipe.distance:g} m)")
    return fig
