"""Diagrams of a weld: the paper's six diagrams per joint and overview figures.

Per joint q1..q6 (``joint_q<k>``), against time: position, velocity and
acceleration (left column; angles in degrees, as labelled, q1 in metres), the
horizontal and vertical force transmitted through the joint and the joint
torque (q1: force) (right column), as the paper's Figs. 6-11.

Overview: ``overview_poses`` (the arm at about 12 moments around the pipe, with
the seam, the plinth and the floor), ``clearance`` (min distance of links 2..5
to the obstacles against the seam angle, with the margin), ``tip_path`` (the
tip path against the ideal seam circle, the paper's section 4.2 XY graph, with
the radial error magnified and plotted), and ``structure`` when a structural
check is given (peak link stress and tip deflection against time).

Figures are ``matplotlib.figure.Figure`` objects rendered without pyplot (Agg
for PNG), so no display is ever needed. Only :func:`write_diagrams` writes files.
"""

from __future__ import annotations

import io
import math
from pathlib import Path
from typing import Any

import numpy as np

from pipeweld.config import Config
from pipeweld.exceptions import ConfigError, OutputPathError
from pipeweld.files import atomic_write_bytes
from pipeweld.plots.workcell import plot_poses
from pipeweld.sizing.link_loads import LOADED_LINK_NAMES

#: Figure sizes [inch] and resolution [dpi]: a PNG is exactly size * dpi pixels.
JOINT_FIGSIZE = (12.0, 9.0)
OVERVIEW_FIGSIZE = (10.0, 8.0)
DPI = 100
FORMATS = ("png", "pdf", "svg")
STROBE_POSES = 12


def _figure(size: tuple[float, float]) -> Any:
    from matplotlib.figure import Figure

    return Figure(figsize=size, dpi=DPI, layout="constrained")


def joint_figure(traj: Any, joint: int) -> Any:
    """The six diagrams of joint ``joint`` (1..6) against time.

    Args:
        traj: a ``WeldTrajectory`` (``t``, ``q``, ``dq``, ``ddq``, ``dynamics`` with
            ``effort`` and ``force_in_world``).
        joint: 1..6.

    Returns:
        The figure.
    """
    j = joint - 1
    t = np.asarray(traj.t)
    dyn = traj.dynamics
    force = np.asarray(dyn.force_in_world)
    if joint == 1:
        kin = [(traj.q[:, 0], "d1 [m]"), (traj.dq[:, 0], "d1 rate [m/s]"),
               (traj.ddq[:, 0], "d1 acceleration [m/s²]")]
        effort_label = "actuator force F1 [N]"
    else:
        deg = 180.0 / math.pi
        kin = [(traj.q[:, j] * deg, f"θ{joint} [deg]"),
               (traj.dq[:, j] * deg, f"θ̇{joint} [deg/s]"),
               (traj.ddq[:, j] * deg, f"θ̈{joint} [deg/s²]")]
        effort_label = f"actuator torque T{joint} [N·m]"
    loads = [(force[:, j, 0], f"horizontal force Fx{joint} [N]"),
             (force[:, j, 2], f"vertical force Fz{joint} [N]"),
             (np.asarray(dyn.effort)[:, j], effort_label)]
    fig = _figure(JOINT_FIGSIZE)
    axes = fig.subplots(3, 2, sharex=True)
    for row in range(3):
        for col, (values, label) in enumerate((kin[row], loads[row])):
            ax = axes[row, col]
            ax.plot(t, values, color="C0" if col == 0 else "C3", lw=1.2)
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
            ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useOffset=False)
    for col in range(2):
        axes[2, col].set_xlabel("time t [s]")
    name = "plinth (prismatic) q1" if joint == 1 else f"joint {joint} (revolute)"
    fig.suptitle(f"{name}: motion and the force and torque through the joint (world frame)")
    return fig


def overview_poses_figure(traj: Any, cfg: Config, poses: int = STROBE_POSES) -> Any:
    """Stroboscopic picture of the arm at ``poses`` moments of the weld, with the workcell.

    The arm, pipe, seam, plinth column and floor are drawn by
    :func:`pipeweld.plots.plot_poses`; the poses are evenly spaced in time and
    coloured by time, and the tip path is added.
    """
    from matplotlib import colormaps
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize


    t = np.asarray(traj.t)
    idx = np.unique(np.linspace(0, len(t) - 1, poses).round().astype(int))
    fig = _figure(OVERVIEW_FIGSIZE)
    ax = fig.subplots()
    plot_poses(ax, cfg, traj.q[idx], cmap="viridis")
    tip = np.asarray(traj.tip_position_in_world)
    ax.plot(tip[:, 0], tip[:, 1], color="C3", lw=1.0, zorder=4, label="tip path")
    t0, t1 = float(t[idx[0]]), float(t[idx[-1]])
    norm = Normalize(t0, t1 if t1 > t0 else t0 + 1.0)
    fig.colorbar(ScalarMappable(norm=norm, cmap=colormaps["viridis"]), ax=ax,
                 label="time t [s] of each pose")
    ax.set_xlabel("x [m] (from the plinth axis toward the pipe)")
    ax.set_ylabel("z [m] (up from the floor)")
    ax.legend(loc="upper left", fontsize="small")
    ax.set_title(f"The arm at {len(idx)} moments of the weld (seam dashed)")
    return fig


def clearance_figure(traj: Any, cfg: Config) -> Any:
    """Min clearance of links 2..5 against the seam angle, with the planner margin."""
    phi = np.degrees(np.asarray(traj.phi))
    c = np.asarray(traj.clearance)
    i = int(np.argmin(c))
    fig = _figure(OVERVIEW_FIGSIZE)
    ax = fig.subplots()
    ax.plot(phi, c * 1e3, color="C0", lw=1.2, label="min clearance of links 2..5")
    ax.axhline(cfg.planner.clearance_margin * 1e3, color="C3", ls="--",
               label=f"margin {cfg.planner.clearance_margin * 1e3:.0f} mm")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.plot(phi[i], c[i] * 1e3, "o", color="C3",
            label=f"minimum {c[i] * 1e3:.1f} mm at {phi[i]:.1f} deg")
    ax.set_xlabel("seam angle φ [deg]")
    ax.set_ylabel("clearance [mm]")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title("Clearance against the seam angle")
    return fig


def tip_path_figure(traj: Any, cfg: Config) -> Any:
    """Tip path against the ideal seam circle, radial error magnified; errors against φ."""
    cx, cz, rs = cfg.pipe.distance, cfg.pipe.centre_height, cfg.seam_radius
    tip = np.asarray(traj.tip_position_in_world)
    rel = tip - [cx, cz]
    radius = np.hypot(rel[:, 0], rel[:, 1])
    ang = np.arctan2(rel[:, 1], rel[:, 0])
    err = radius - rs
    peak = float(np.max(np.abs(err))) if len(err) else 0.0
    gain = 10.0 ** math.floor(math.log10(0.1 * rs / peak)) if peak > 0 else 1.0
    fig = _figure(OVERVIEW_FIGSIZE)
    grid = fig.add_gridspec(2, 2, width_ratios=(1.2, 1.0))
    ax = fig.add_subplot(grid[:, 0])
    s = np.linspace(0, 2 * np.pi, 721)
    ax.plot(cx + rs * np.cos(s), cz + rs * np.sin(s), "k--", lw=1.0, label="ideal seam circle")
    ax.plot(tip[:, 0], tip[:, 1], color="C0", lw=1.5, label="tip path")
    mag = rs + gain * err
    ax.plot(cx + mag * np.cos(ang), cz + mag * np.sin(ang), color="C3", lw=1.0,
            label=f"radial error × {gain:.0e}")
    ax.set_aspect("equal")
    ax.set_xlabel("tip x [m]")
    ax.set_ylabel("tip z [m]")
    ax.legend(loc="lower left", fontsize="small")
    ax.set_title("Tip path (XY graph)")
    phi = np.degrees(np.asarray(traj.phi))
    ax1 = fig.add_subplot(grid[0, 1])
    ax1.plot(phi, err * 1e6, color="C3")
    ax1.set_ylabel("radial error [µm]")
    ax1.grid(True, alpha=0.3)
    ax2 = fig.add_subplot(grid[1, 1], sharex=ax1)
    ax2.plot(phi, np.degrees(np.asarray(traj.tool_angle_error)) * 1e3, color="C2")
    ax2.set_ylabel("tool-angle error [millideg]")
    ax2.set_xlabel("seam angle φ [deg]")
    ax2.grid(True, alpha=0.3)
    return fig


def structure_figure(check: Any) -> Any:
    """Peak stress of each link and the tip deflection against time (a StructureCheck)."""
    fig = _figure(OVERVIEW_FIGSIZE)
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    for j, name in enumerate(LOADED_LINK_NAMES):
        ax1.plot(check.t, check.stress_history[:, j] / 1e6, label=name)
    m = check.material
    ax1.axhline(m.strength / 1e6, color="k", ls="--", label=f"{m.strength_kind}")
    ax1.axhline(m.strength / check.target_factor / 1e6, color="0.5", ls=":",
                label=f"strength / {check.target_factor:g}")
    ax1.set_ylabel("peak stress along the link [MPa]")
    ax1.legend(fontsize="small", ncol=2)
    ax1.grid(True, alpha=0.3)
    ax2.plot(check.t, np.linalg.norm(check.tip_deflection_history, axis=1) * 1e3, color="C3")
    ax2.axhline(check.deflection_limit * 1e3, color="k", ls="--", label="limit")
    ax2.set_yscale("log")
    ax2.set_ylabel("arm tip deflection [mm]")
    ax2.set_xlabel("time t [s]")
    ax2.legend()
    ax2.grid(True, alpha=0.3, which="both")
    fig.suptitle(f"Links 2..6, {m.label}, {check.width * 1e3:.1f} x {check.thickness * 1e3:.1f} mm")
    return fig


def figure_bytes(fig: Any, fmt: str = "png") -> bytes:
    """Render a figure to PNG, PDF or SVG bytes (no pyplot, no display)."""
    if fmt == "png":
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=DPI)
    return buf.getvalue()


def render_diagrams(traj: Any, cfg: Config, fmt: str = "png",
                    structure: Any = None) -> dict[str, bytes]:
    """All diagrams as file contents keyed by file name, e.g. ``joint_q6.png``.

    Args:
        traj: the weld trajectory.
        cfg: its configuration.
        fmt: ``png`` (default), ``pdf`` or ``svg``.
        structure: an optional :class:`pipeweld.sizing.structure.StructureCheck`.

    Raises:
        ConfigError: on an unknown format.
    """
    if fmt not in FORMATS:
        raise ConfigError("--format", fmt, "one of " + ", ".join(FORMATS))
    figures = {f"joint_q{k}": (joint_figure, (traj, k)) for k in range(1, 7)}
    figures["overview_poses"] = (overview_poses_figure, (traj, cfg))
    figures["clearance"] = (clearance_figure, (traj, cfg))
    figures["tip_path"] = (tip_path_figure, (traj, cfg))
    if structure is not None:
        figures["structure"] = (structure_figure, (structure,))
    return {f"{name}.{fmt}": figure_bytes(make(*args), fmt) for name, (make, args) in
            figures.items()}


def write_diagrams(traj: Any, cfg: Config, out_dir: str | Path, fmt: str = "png",
                   structure: Any = None) -> list[Path]:
    """Render every diagram and write each file atomically into ``out_dir``.

    Args:
        traj: the weld trajectory.
        cfg: its configuration.
        out_dir: folder to write into; created when its parent exists.
        fmt: ``png``, ``pdf`` or ``svg``.
        structure: an optional structural check to plot.

    Returns:
        The files written.

    Raises:
        OutputPathError: when ``out_dir`` cannot be created.
    """
    out_dir = Path(out_dir)
    if not out_dir.parent.is_dir():
        raise OutputPathError(out_dir, f"folder {str(out_dir.parent)!r} does not exist")
    if out_dir.exists() and not out_dir.is_dir():
        raise OutputPathError(out_dir, "exists and is not a folder")
    files = render_diagrams(traj, cfg, fmt, structure)
    out_dir.mkdir(exist_ok=True)
    return [atomic_write_bytes(out_dir / name, data) for name, data in files.items()]
