"""Seam geometry: the circle the electrode tip traces around the pipe.

The seam angle ``phi`` [rad] is measured at the pipe centre from world +x
toward +z. The electrode tip target is::

    tip(phi) = centre + (R + standoff) * (cos phi, sin phi)
    centre   = (pipe.distance, pipe.centre_height)

and the electrode points at the centre, so the tool angle (absolute angle of
link 6) is ``phi + pi`` (continuous, never wrapped), less a whole number of
turns that puts the start tool angle in (-pi, pi] (none for the default start
angle 0; joints then start within one turn, away from their limits). Joint 6 then always lies on
the circle of radius ``R + standoff + L6`` about the centre, on the same radius
as the tip ("the wrist circle").

``direction='ccw'`` means phi increases from ``start_angle`` to
``start_angle + 2 pi + overlap``; ``'cw'`` means it decreases by the same span.

:func:`arc_seam` is the same seam for any arc: a pass's half or whole path
(:mod:`pipeweld.procedure.pass_paths`), of any span (less than a turn included) and at any
tip radius about the pipe centre; :func:`seam_from_config` is the arc of the configured weld.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config

Array = NDArray[np.float64]


@dataclass(frozen=True)
class Seam:
    """The weld seam of a configuration.

    Attributes:
        centre_in_world: (2,) x, z of the pipe centre [m].
        radius: seam radius R + standoff [m] (the circle of the tip).
        wrist_radius: R + standoff + L6 [m] (the circle of joint 6).
        phi_start: seam angle of the first weld point [rad].
        phi_end: seam angle of the last weld point [rad].
        joint2_in_world: (2,) x, z of joint 2 (top of the plinth) [m].
        tool_offset: whole turns [rad] added to phi + pi so the start tool angle is in (-pi, pi].
    """

    centre_in_world: Array
    radius: float
    wrist_radius: float
    phi_start: float
    phi_end: float
    joint2_in_world: Array
    tool_offset: float = 0.0

    @property
    def sign(self) -> float:
        """+1 for a ccw seam (phi increases), -1 for cw."""
        return 1.0 if self.phi_end >= self.phi_start else -1.0

    @property
    def span(self) -> float:
        """|phi_end - phi_start| [rad]: 2 pi plus the overlap for the configured weld."""
        return abs(self.phi_end - self.phi_start)


def arc_seam(cfg: Config, phi_start: float, phi_end: float, radius: float) -> Seam:
    """The seam of an arc of ``cfg``'s pipe: the tip from ``phi_start`` to ``phi_end``.

    The conventions are :func:`seam_from_config`'s: the wrist radius is ``radius`` + L6,
    the electrode points at the pipe centre, and the tool offset is the whole turns that
    put the start tool angle in (-pi, pi].

    Args:
        cfg: the configuration (pipe position, joint 2's height, L6).
        phi_start: seam angle of the first weld point [rad].
        phi_end: seam angle of the last weld point [rad]; > phi_start travels ccw, < cw.
            The span may be any length, shorter than a turn included.
        radius: radius of the electrode tip's circle about the pipe centre [m], > 0.

    Raises:
        ValueError: an angle or the radius not finite, the radius <= 0, or a zero span.
    """
    if not (math.isfinite(phi_start) and math.isfinite(phi_end)) or phi_end == phi_start:
        raise ValueError(f"arc needs finite, distinct angles, got {phi_start!r}, {phi_end!r}")
    if not (math.isfinite(radius) and radius > 0.0):
        raise ValueError(f"arc radius must be finite and > 0 m, got {radius!r}")
    phi0 = float(phi_start)
    return Seam(
        centre_in_world=np.array([cfg.pipe.distance, cfg.pipe.centre_height]),
        radius=float(radius),
        wrist_radius=float(radius) + cfg.robot.lengths[4],
        phi_start=phi0,
        phi_end=float(phi_end),
        joint2_in_world=np.array([0.0, cfg.pipe.centre_height]),
        tool_offset=-2.0 * math.pi * math.ceil(phi0 / (2.0 * math.pi)),
    )


#: A seam as a function of the configuration: :func:`seam_from_config` for the configured
#: weld, or one pass's arc (a diagnosis varies the configuration and rebuilds the seam).
SeamOf = Callable[[Config], Seam]


def seam_from_config(cfg: Config) -> Seam:
    """Return the seam of ``cfg``: circle, start and end angles, direction.

    The arc (:func:`arc_seam`) of 2 pi + ``weld.overlap`` from ``weld.start_angle`` in
    ``weld.direction``, at ``cfg.seam_radius`` (R + standoff).
    """
    sign = 1.0 if cfg.weld.direction == "ccw" else -1.0
    span = 2.0 * math.pi + cfg.weld.overlap
    phi0 = float(cfg.weld.start_angle)
    return arc_seam(cfg, phi0, phi0 + sign * span, cfg.seam_radius)


def seam_angles(seam: Seam, spacing: float) -> Array:
    """Seam angles [rad] from start to end inclusive, evenly spaced by at most ``spacing``.

    Args:
        seam: the seam.
        spacing: largest angle between consecutive samples [rad], > 0.

    Returns:
        (M,) angles in the weld order (decreasing for a cw seam); the first is
        exactly ``phi_start`` and the last exactly ``phi_end``.
    """
    if not spacing > 0.0:
        raise ValueError(f"spacing must be > 0, got {spacing!r}")
    count = int(math.ceil(seam.span / spacing - 1e-9)) + 1
    phi = np.linspace(seam.phi_start, seam.phi_end, max(count, 2))
    phi[-1] = seam.phi_end
    return phi


@dataclass(frozen=True)
class SeamPoints:
    """Targets along the seam at given angles.

    Attributes:
        phi: (N,) seam angles [rad].
        tip_position_in_world: (N, 2) x, z of the electrode tip target [m].
        tool_angle: (N,) electrode direction phi + pi + tool_offset [rad] (unwrapped).
        joint6_position_in_world: (N, 2) x, z of joint 6 [m], on the wrist circle.
    """

    phi: Array
    tip_position_in_world: Array
    tool_angle: Array
    joint6_position_in_world: Array


def seam_points(seam: Seam, phi: ArrayLike) -> SeamPoints:
    """Tip target, radial tool angle and joint-6 position at seam angles ``phi`` [rad]."""
    phi = np.atleast_1d(np.asarray(phi, dtype=float))
    radial = np.stack([np.cos(phi), np.sin(phi)], axis=-1)
    return SeamPoints(
        phi=phi,
        tip_position_in_world=seam.centre_in_world + seam.radius * radial,
        tool_angle=phi + math.pi + seam.tool_offset,
        joint6_position_in_world=seam.centre_in_world + seam.wrist_radius * radial,
    )
