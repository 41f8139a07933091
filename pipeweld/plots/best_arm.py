"""plots/best_arm.png of ``pipeweld design``: both arms, each at its worst pose.

Two panels side by side, one per arm, each in its own arm plane: x from the plinth axis
toward the pipe, z up from the floor [m]. Each panel draws the floor, the plinth column
(x = 0 up to joint 2, as wide as the links), the pipe and the seam circle, links 2..6 as
segments between their joints (link 6 ending where the torch begins), the torch body and
the electrode to its tip.

**The worst pose** of an arm is its weld's sample of the largest peak |tau2| (joint 2
carries the whole arm: its torque is the largest of the revolute joints' and sets the
motor, the gearbox and the root of link 2). The design's binding constraint is not known
per sample (the sizing reports each criterion's worst over the weld, not where it
occurs), so the figure does not pretend to draw "the binding pose"; the title says which
pose it is. :func:`worst_sample` is that argmax.

Side by side, not overlaid: the two arms stand at different plinth distances (the search
moves the plinth), so one frame would show two pipes. The panels share one scale and one
window, so that the arms' sizes compare. A panel whose arm has no weld path draws the
cell without an arm (the column up to the pipe axis' height), with the planner's reason.

Built without pyplot from plain arrays; :func:`pipeweld.plots.rendering.figure_bytes`
turns it into bytes. Nothing here writes files.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.geometry.construction import torch_span
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.plots.rendering import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "BEST_ARM_HEIGHTS",
    "BEST_ARM_WIDTH",
    "LINK_GIDS",
    "WORST_JOINT",
    "ArmPanel",
    "arm_extent",
    "best_arm_figure",
    "draw_arm",
    "worst_sample",
]

Array = NDArray[np.float64]

#: Figure width [inch], and the least and largest height [inch] (the height follows the
#: window's aspect: each panel is half the width, plus the titles and the legend).
BEST_ARM_WIDTH = 13.0
BEST_ARM_HEIGHTS = (4.0, 10.0)
#: Height of the titles and the legend [inch].
TEXT_HEIGHT = 1.8
#: The joint whose peak |effort| marks the worst pose (q2, the shoulder).
WORST_JOINT = 2
#: The links' artist ids (``Line2D.get_gid``): link k from joint k to joint k+1 (link 6 to
#: the torch's back end).
LINK_GIDS = ("link2", "link3", "link4", "link5", "link6")
#: Margin around what is drawn [m].
PAD = 0.3


@dataclass(frozen=True)
class ArmPanel:
    """One panel: an arm, the samples of its weld, and its title.

    Attributes:
        title: what the arm is, e.g. ``"configured arm"``.
        cfg: its configuration (pipe, link lengths and width, torch).
        q: (N, 6) joint coordinates along its weld (None: no path).
        effort: (N, 6) joint efforts at those samples [N, N m] (None: no path).
        phi: (N,) seam angles of the samples [rad] (None: no path).
        note: why there is no path (the planner's reason), shown in the panel.
    """

    title: str
    cfg: Config
    q: Array | None = None
    effort: Array | None = None
    phi: Array | None = None
    note: str = ""


def worst_sample(effort: ArrayLike, joint: int = WORST_JOINT) -> int:
    """The index of the sample of the largest |effort| of ``joint`` (the first of equals).

    Args:
        effort: (N, 6) joint efforts [N, N m], N >= 1.
        joint: 1..6 (q1 is the plinth force).

    Raises:
        ValueError: when ``effort`` is not (N, 6) with N >= 1 or ``joint`` not in 1..6.
    """
    e = np.asarray(effort, dtype=float)
    if e.ndim != 2 or e.shape[0] < 1 or e.shape[1] != 6 or not 1 <= joint <= 6:
        raise ValueError(f"effort must be (N >= 1, 6) and joint 1..6, got {e.shape}, {joint}")
    return int(np.argmax(np.abs(e[:, joint - 1])))


def draw_arm(ax: Any, cfg: Config, q: ArrayLike, colour: str = "tab:blue") -> Array:
    """Draw the arm of ``cfg`` at one pose: links with joints, the torch and the electrode.

    Args:
        ax: a matplotlib Axes (x, z [m]).
        cfg: the configuration (link lengths, torch).
        q: (6,) joint coordinates.
        colour: the links' colour.

    Returns:
        (6, 2) x, z [m] of joints 2..6 and the tip (the forward kinematics drawn).
    """
    pts = forward_kinematics(np.asarray(q, dtype=float), cfg.robot.link_lengths)
    p = pts.joint_positions_in_world
    to_nozzle, to_back = torch_span(cfg)  # from the tip back along link 6 [m]
    axis = np.array([math.cos(pts.tool_angle), math.sin(pts.tool_angle)])
    back, nozzle = p[5] - to_back * axis, p[5] - to_nozzle * axis
    ends = [*(p[k:k + 2] for k in range(4)), np.stack([p[4], back])]
    for gid, seg in zip(LINK_GIDS, ends, strict=True):
        ax.plot(seg[:, 0], seg[:, 1], "-o", lw=2.2, ms=5, color=colour, mfc="white",
                zorder=4, gid=gid, label="links and joints" if gid == "link2" else None)
    ax.plot([back[0], nozzle[0]], [back[1], nozzle[1]], lw=5, color="0.35",
            solid_capstyle="butt", zorder=5, gid="torch", label="torch")
    ax.plot([nozzle[0], p[5, 0]], [nozzle[1], p[5, 1]], lw=1.0, color="tab:red", zorder=5,
            gid="electrode")
    ax.plot(p[5, 0], p[5, 1], "x", ms=6, mew=1.5, color="tab:red", zorder=6, gid="tip",
            label="electrode tip")
    return p


def _draw_cell(ax: Any, cfg: Config, joint2_height: float) -> None:
    """The floor, the plinth column up to joint 2, the pipe and the seam circle."""
    # Here, not at the top: matplotlib ~0.4 s more on `pipeweld --help`.
    from matplotlib.patches import Circle, Rectangle

    centre = (cfg.pipe.distance, cfg.pipe.centre_height)
    ax.axhspan(-10.0, 0.0, color="0.8", zorder=0, label="floor")
    ax.axhline(0.0, color="0.2", lw=1.0, zorder=1)
    half = 0.5 * cfg.robot.width
    ax.add_patch(Rectangle((-half, 0.0), 2.0 * half, joint2_height, color="0.3", zorder=2,
                           label="plinth column", gid="column"))
    ax.add_patch(Circle(centre, cfg.pipe.radius, color="0.6", zorder=2, label="pipe",
                        gid="pipe"))
    ax.add_patch(Circle(centre, cfg.seam_radius, fill=False, ls="--", lw=1.0,
                        color="tab:red", zorder=3, label="seam circle", gid="seam"))


def arm_extent(panel: ArmPanel) -> tuple[float, float, float, float]:
    """(x_min, x_max, z_min, z_max) [m] of what the panel draws: the pipe, plinth, arm."""
    cfg = panel.cfg
    r = cfg.pipe.radius
    xs = [0.0, cfg.pipe.distance - r, cfg.pipe.distance + r]
    zs = [0.0, cfg.pipe.centre_height - r, cfg.pipe.centre_height + r]
    if panel.q is not None and panel.effort is not None:
        k = worst_sample(panel.effort)
        p = forward_kinematics(panel.q[k], cfg.robot.link_lengths).joint_positions_in_world
        xs += list(p[:, 0])
        zs += list(p[:, 1])
    return min(xs), max(xs), min(zs), max(zs)


def _panel_title(panel: ArmPanel, k: int | None) -> str:
    head = f"{panel.title} (d = {panel.cfg.pipe.distance:.3g} m, arm "
    head += f"{sum(panel.cfg.robot.link_lengths):.3g} m)"
    if k is None or panel.effort is None:
        return head + "\nno weld path: no pose to draw"
    j = WORST_JOINT
    where = "" if panel.phi is None else f" at phi = {math.degrees(panel.phi[k]):.1f} deg"
    return (head + f"\nworst pose: peak |tau{j}| = {abs(panel.effort[k, j - 1]):.4g} N m"
            f"{where} (sample {k + 1} of {len(panel.effort)})")


def _draw_panel(ax: Any, panel: ArmPanel) -> None:
    has_path = panel.q is not None and panel.effort is not None
    k = worst_sample(panel.effort) if has_path and panel.effort is not None else None
    q = None if k is None or panel.q is None else panel.q[k]
    _draw_cell(ax, panel.cfg, panel.cfg.pipe.centre_height if q is None else float(q[0]))
    if q is not None:
        draw_arm(ax, panel.cfg, q)
    elif panel.note:
        ax.text(0.5, 0.97, textwrap.fill(panel.note, 60), transform=ax.transAxes,
                ha="center", va="top", fontsize=8, gid="note",
                bbox={"facecolor": "white", "edgecolor": "0.5", "alpha": 0.9})
    ax.set_title(_panel_title(panel, k), fontsize=9)
    ax.set_xlabel("x from the plinth axis [m]")
    ax.set_ylabel("z [m]")
    ax.grid(True, lw=0.3, alpha=0.5)


def best_arm_figure(configured: ArmPanel, design: ArmPanel) -> Figure:
    """The configured arm and the design side by side, each at its worst pose.

    Args:
        configured: the arm as configured (round 1).
        design: the returned design (its last round).

    Returns:
        The figure (not saved): two Axes, one window and scale for both.
    """
    panels = (configured, design)
    extents = np.array([arm_extent(p) for p in panels])
    x_lo, x_hi = extents[:, 0].min() - PAD, extents[:, 1].max() + PAD
    z_lo, z_hi = min(extents[:, 2].min(), 0.0) - PAD, extents[:, 3].max() + PAD
    height = 0.5 * BEST_ARM_WIDTH * (z_hi - z_lo) / (x_hi - x_lo) + TEXT_HEIGHT
    fig = new_figure((BEST_ARM_WIDTH, float(np.clip(height, *BEST_ARM_HEIGHTS))))
    fig.set_layout_engine("constrained")
    axes = fig.subplots(1, 2)
    for ax, panel in zip(axes, panels, strict=True):
        _draw_panel(ax, panel)
        ax.set_xlim(x_lo, x_hi)
        ax.set_ylim(z_lo, z_hi)
        ax.set_aspect("equal", adjustable="box")
    labelled: dict[str, Any] = {}
    for ax in axes:  # one legend: the panel without an arm has fewer entries
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            labelled.setdefault(label, handle)
    fig.legend(list(labelled.values()), list(labelled), fontsize=8, ncol=len(labelled),
               loc="outside lower center")
    fig.suptitle(f"{design.cfg.name}: the configured arm and the design, each at its worst "
                 f"pose (its weld's peak |tau{WORST_JOINT}|; the binding check is not known "
                 "per sample)", fontsize=10)
    return fig
