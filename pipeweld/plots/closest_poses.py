"""plots/closest_poses.png of a refused weld: the arm at the failing seam angle.

The poses of :attr:`pipeweld.planning.diagnosis.Diagnosis.closest` (those that come
closest to feasible), drawn with the pipe, the seam circle, the floor, the plinth column
and joint 6's target, each labelled with what it fails. Built without pyplot; callers
turn it into bytes with :func:`pipeweld.plots.rendering.figure_bytes`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.geometry.seam import seam_from_config, seam_points
from pipeweld.planning.diagnosis import Diagnosis
from pipeweld.planning.requirements.floor_clearance import FloorClearance
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.plots.rendering import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink")


def closest_poses_figure(cfg: Config, diagnosis: Diagnosis) -> Figure:
    """The closest poses at the failing seam angle, with pipe, floor and column."""
    # Here, not at the top: matplotlib ~0.4 s more on `pipeweld --help`.
    from matplotlib.patches import Circle, Rectangle

    fig = new_figure((8.0, 7.0))
    fig.set_layout_engine("constrained")
    ax = fig.add_subplot()
    centre = (cfg.pipe.distance, cfg.pipe.centre_height)
    seam = seam_from_config(cfg) if diagnosis.seam is None else diagnosis.seam
    ax.add_patch(Circle(centre, cfg.pipe.radius, color="0.75", zorder=1, label="pipe"))
    ax.add_patch(Circle(centre, seam.radius, fill=False, ls="--", lw=1.0, color="tab:red",
                        zorder=2, label="seam circle"))
    reqs = requirement_set(cfg)
    half = reqs.obstacles.column_half_width
    in_plane = cfg.construction.column_in_plane
    ax.add_patch(Rectangle((-half, 0.0), 2.0 * half, cfg.pipe.centre_height,
                           color="0.25" if in_plane else "0.6", zorder=2,
                           label="column (in the arm plane)" if in_plane else "column (behind)"))

    ax.axhline(reqs.of(FloorClearance).margin, color="0.3", lw=0.8, ls=":", label="floor margin")
    target = seam_points(seam, np.array([diagnosis.phi_shown]))
    p6, tip = target.joint6_position_in_world[0], target.tip_position_in_world[0]
    xs = [0.0, centre[0] + cfg.pipe.radius, float(p6[0])]
    zs = [0.0, centre[1] + cfg.pipe.radius, float(p6[1])]
    for i, pose in enumerate(diagnosis.closest):
        pts = pose.joints_in_world
        fails = ", ".join(pose.failed) if pose.failed else "feasible"
        ax.plot(pts[:, 0], pts[:, 1], "-o", ms=3, lw=1.4, color=_COLOURS[i % len(_COLOURS)],
                zorder=3, label=f"{i + 1}: elbow {pose.branch}, fails {fails} "
                f"(short {pose.shortfall:.3g} m)")
        xs += list(pts[:, 0])
        zs += list(pts[:, 1])
    ax.plot(*p6, "x", ms=8, mew=2, color="tab:red", zorder=4, label="joint 6 target")
    ax.plot(*tip, "+", ms=8, mew=2, color="tab:red", zorder=4, label="electrode tip target")
    pad = 0.4
    bottom = min(min(zs) - pad, -0.3)
    ax.axhspan(bottom, 0.0, color="0.55", zorder=0, label="floor")
    ax.set_xlim(min(xs) - pad, max(xs) + pad)
    ax.set_ylim(bottom, max(zs) + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    fig.legend(fontsize=7, loc="outside lower center", ncol=2)
    iv = diagnosis.intervals[0]
    fig.suptitle(f"{cfg.name}: {diagnosis.kind} at phi = "
                 f"{math.degrees(diagnosis.phi_shown):.1f} deg (binding: "
                 f"{' and '.join(iv.binding) or 'several'})", fontsize=10)
    return fig
