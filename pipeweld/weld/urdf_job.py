"""The urdf job (``pipeweld urdf``): the robot (and workcell) URDF of a configuration.

:func:`urdf_config` applies a new pipe size and an explicit link scaling to a
configuration; :func:`write_urdfs` renders both URDFs first, then writes them.
"""

from __future__ import annotations

import math
from pathlib import Path

from pipeweld.config.job_config import Config, resize_pipe
from pipeweld.exceptions import ConfigError
from pipeweld.outputs.atomic import atomic_write_text
from pipeweld.robot.description import render_robot_urdf, render_workcell_urdf


def urdf_config(
    cfg: Config, pipe_diameter: float | None, placement: str, scale_links: float | None
) -> Config:
    """``cfg`` for a pipe of ``pipe_diameter`` [m] and links scaled by ``scale_links``.

    Args:
        cfg: the configuration.
        pipe_diameter: the new pipe.diameter [m] (None: as configured).
        placement: ``keep-surface`` or ``keep-centre`` (:func:`resize_pipe`).
        scale_links: factor on every link length L2..L6 (None: as configured).

    Raises:
        ConfigError: naming ``--scale-links`` when it is not a finite number > 0, or the
            field a new pipe size breaks.
    """
    if pipe_diameter is not None:
        cfg = resize_pipe(cfg, pipe_diameter, placement)
    if scale_links is not None:
        if not (scale_links > 0.0 and math.isfinite(scale_links)):
            raise ConfigError("--scale-links", scale_links, "a finite number > 0")
        scaled = [scale_links * v for v in cfg.robot.link_lengths]
        cfg = cfg.replace(**{"robot.link_lengths": scaled})
    return cfg


def write_urdfs(cfg: Config, robot_out: Path, cell_out: Path | None) -> str:
    """Render the robot URDF (and the workcell's when ``cell_out``), then write them.

    Returns:
        The robot URDF's text.
    """
    robot = render_robot_urdf(cfg)
    workcell = render_workcell_urdf(cfg) if cell_out is not None else None
    atomic_write_text(robot_out, robot)
    if cell_out is not None and workcell is not None:
        atomic_write_text(cell_out, workcell)
    return robot
