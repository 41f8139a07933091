"""The time law along the seam: constant tip speed between smooth start and stop ramps.

The electrode tip travels the seam circle of radius ``rho = R + standoff`` at
the travel speed ``V``. Its speed follows

* a start ramp ``v(t) = V h(t / T_r)`` for ``0 <= t <= T_r``,
* a cruise ``v(t) = V`` until ``T - T_r``,
* a stop ramp ``v(t) = V h((T - t) / T_r)`` until the end time ``T``,

with the quintic smoothstep ``h(u) = 10 u^3 - 15 u^4 + 6 u^5``. Since
``h(0) = 0, h(1) = 1`` and ``h' = h'' = 0`` at both ends, the speed is C², the
tip acceleration ``V h' / T_r`` is continuous, bounded by ``15 V / (8 T_r)``,
and zero at the start, at the end and at the ramp joints (so is the jerk).
Each ramp covers ``V T_r / 2`` of arc, so the arc length ``S`` takes
``T = S / V + T_r`` seconds. A ``ramp_time`` of 0 gives a constant speed with
a velocity step at the ends.

The seam angle follows ``phi(t) = phi_start + sign * s(t) / rho`` with
``sign = +1`` for ``direction='ccw'`` and ``-1`` for ``'cw'``; every derivative is
analytic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.exceptions import ConfigError
from pipeweld.geometry.seam import seam_from_config

Array = NDArray[np.float64]


def smoothstep(u: ArrayLike) -> tuple[Array, Array, Array, Array]:
    """Quintic smoothstep and its integral and derivatives on ``u`` in [0, 1].

    Args:
        u: normalised ramp time, clipped to [0, 1].

    Returns:
        ``(H, h, dh, d2h)``: the integral ``H(u) = int_0^u h`` (``H(1) = 1/2``),
        the smoothstep ``h``, and its first and second derivatives in ``u``.
    """
    x = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    x2 = x * x
    x3 = x2 * x
    big_h = x3 * x * (2.5 - 3.0 * x + x2)
    h = x3 * (10.0 - 15.0 * x + 6.0 * x2)
    dh = 30.0 * x2 * (1.0 - x) ** 2
    d2h = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x)
    return big_h, h, dh, d2h


def uniform_sample_times(duration: float, dt: float) -> Array:
    """Sample times ``0, dt, 2 dt, ...`` and the exact end time ``duration`` [s].

    The last interval is shorter than ``dt`` unless ``duration`` is a multiple of
    ``dt``; a multiple within ``1e-9 dt`` of the end is replaced by the end itself
    (no rounding sliver).

    Args:
        duration: end time T > 0 [s].
        dt: sample period [s].

    Raises:
        ConfigError: when ``dt`` is not a finite number > 0 (``weld.dt``).
    """
    if not (dt > 0.0 and math.isfinite(dt)):
        raise ConfigError("weld.dt", dt, "a finite number > 0")
    n = int(math.floor(duration / dt * (1.0 + 1e-12)))
    t = np.arange(n + 1, dtype=float) * dt
    if duration - t[-1] > 1e-9 * dt:
        t = np.append(t, duration)
    else:
        t[-1] = duration
    return t


@dataclass(frozen=True)
class TimeLawSample:
    """The time law at sample times ``t``.

    Attributes:
        t: (N,) time since the start of the weld [s].
        arc: (N,) arc length travelled by the tip along the seam [m].
        speed: (N,) tip speed along the seam [m/s], >= 0.
        accel: (N,) tangential tip acceleration [m/s^2].
        phi: (N,) seam angle [rad], from +x toward +z about the pipe centre.
        dphi: (N,) seam angle rate [rad/s].
        ddphi: (N,) seam angle acceleration [rad/s^2].
    """

    t: Array
    arc: Array
    speed: Array
    accel: Array
    phi: Array
    dphi: Array
    ddphi: Array


class SeamTimeLaw(Protocol):
    """What the weld job needs of a time law along the seam.

    :class:`TimeLaw` (one travel speed) and
    :class:`pipeweld.motion.sector_time_law.SectorTimeLaw` (speeds by sector) satisfy it.
    """

    @property
    def phi_start(self) -> float:
        """Seam angle of the start [rad]."""
        ...

    @property
    def phi_end(self) -> float:
        """Seam angle of the end [rad]."""
        ...

    @property
    def arc_length(self) -> float:
        """Length of the tip's path along the seam [m]."""
        ...

    @property
    def duration(self) -> float:
        """Duration of the weld, ramps included [s]."""
        ...

    @property
    def max_speed(self) -> float:
        """Largest cruise tip speed [m/s]."""
        ...

    @property
    def ramp_arc_length(self) -> float:
        """Arc the tip travels on the longer of the start and stop ramps [m]."""
        ...

    @property
    def peak_tangential_acceleration(self) -> float:
        """Largest |tangential tip acceleration| [m/s^2]."""
        ...

    def sample_times(self, dt: float) -> Array:
        """Sample times ``0, dt, 2 dt, ...`` and the exact end time [s]."""
        ...

    def evaluate(self, t: ArrayLike) -> TimeLawSample:
        """The law at times ``t`` [s], held at the ends outside [0, duration]."""
        ...


@dataclass(frozen=True)
class TimeLaw:
    """Constant tip speed along the seam with C² start/stop ramps.

    Attributes:
        phi_start: seam angle of the start [rad].
        phi_end: seam angle of the end [rad].
        seam_radius: radius of the tip's circle, R + standoff [m].
        travel_speed: cruise tip speed V [m/s].
        ramp_time: duration T_r of each ramp [s].
    """

    phi_start: float
    phi_end: float
    seam_radius: float
    travel_speed: float
    ramp_time: float

    def __post_init__(self) -> None:
        """Validate the law; errors name the config field."""
        if not (self.travel_speed > 0.0 and math.isfinite(self.travel_speed)):
            raise ConfigError("weld.travel_speed", self.travel_speed, "a finite number > 0")
        if not (self.seam_radius > 0.0 and math.isfinite(self.seam_radius)):
            raise ConfigError("seam_radius", self.seam_radius, "R + standoff > 0 [m]")
        if not (self.ramp_time >= 0.0 and math.isfinite(self.ramp_time)):
            raise ConfigError("weld.ramp_time", self.ramp_time, "a finite number >= 0")
        if not math.isfinite(self.phi_start):
            raise ConfigError("weld.start_angle", self.phi_start, "a finite seam angle [rad]")
        if not math.isfinite(self.phi_end):
            raise ConfigError(
                "weld.overlap",
                self.phi_end,
                "a finite seam end angle, weld.start_angle +- (2 pi + weld.overlap) [rad]",
            )
        if self.phi_end == self.phi_start:
            raise ConfigError("weld.overlap", self.phi_end - self.phi_start, "a seam of length > 0")
        if 2.0 * self.ramp_time >= self.duration:
            raise ConfigError(
                "weld.ramp_time",
                self.ramp_time,
                f"less than {self.arc_length / self.travel_speed:.6g} s, the seam length over "
                "weld.travel_speed, so that both ramps fit in the weld",
            )

    @property
    def sign(self) -> float:
        """+1 when the seam angle increases (ccw), -1 when it decreases (cw)."""
        return 1.0 if self.phi_end > self.phi_start else -1.0

    @property
    def arc_length(self) -> float:
        """Length S of the tip's path along the seam [m]."""
        return self.seam_radius * abs(self.phi_end - self.phi_start)

    @property
    def duration(self) -> float:
        """Weld duration T = S / V + T_r [s]."""
        return self.arc_length / self.travel_speed + self.ramp_time

    @property
    def max_speed(self) -> float:
        """The cruise tip speed V [m/s]."""
        return self.travel_speed

    @property
    def ramp_arc_length(self) -> float:
        """Arc the tip travels on each ramp, V T_r / 2 [m]."""
        return 0.5 * self.travel_speed * self.ramp_time

    @property
    def peak_tangential_acceleration(self) -> float:
        """Largest tangential tip acceleration 15 V / (8 T_r) [m/s^2] (0 without ramps)."""
        return 0.0 if self.ramp_time == 0.0 else 15.0 * self.travel_speed / (8.0 * self.ramp_time)

    def sample_times(self, dt: float) -> Array:
        """Sample times ``0, dt, 2 dt, ...`` and the exact end time T [s].

        The last interval is shorter than ``dt`` unless T is a multiple of ``dt``;
        a multiple within ``1e-9 dt`` of T is replaced by T itself (no rounding sliver).

        Raises:
            ConfigError: when ``dt`` is not a finite number > 0.
        """
        return uniform_sample_times(self.duration, dt)

    def evaluate(self, t: ArrayLike) -> TimeLawSample:
        """Evaluate arc length, speed, acceleration and the seam angle with its derivatives.

        Args:
            t: times [s]; values outside [0, T] are held at the ends (at rest).

        Returns:
            The time law at ``t`` (1-D arrays of the same length).
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        v, tr, end, s_total = self.travel_speed, self.ramp_time, self.duration, self.arc_length
        tc = np.clip(t, 0.0, end)
        arc = v * (tc - 0.5 * tr) if tr > 0.0 else v * tc
        speed = np.full_like(tc, v)
        accel = np.zeros_like(tc)
        if tr > 0.0:
            up = tc < tr
            big_h, h, dh, _ = smoothstep(tc[up] / tr)
            arc[up] = v * tr * big_h
            speed[up] = v * h
            accel[up] = v * dh / tr
            down = tc > end - tr
            big_h, h, dh, _ = smoothstep((end - tc[down]) / tr)
            arc[down] = s_total - v * tr * big_h
            speed[down] = v * h
            accel[down] = -v * dh / tr
        outside = (t < 0.0) | (t > end)
        speed[outside] = 0.0
        accel[outside] = 0.0
        k = self.sign / self.seam_radius
        return TimeLawSample(
            t=t,
            arc=arc,
            speed=speed,
            accel=accel,
            phi=self.phi_start + k * arc,
            dphi=k * speed,
            ddphi=k * accel,
        )


def time_law_from_config(cfg: Config) -> TimeLaw:
    """Build the time law of the configured weld.

    The seam angles and radius are those of :func:`pipeweld.geometry.seam.seam_from_config`
    (the seam the planner follows), so the time law and the planned path cover the
    same seam by construction.

    Raises:
        ConfigError: on a bad travel speed or a ramp as long as half the weld.
    """
    seam = seam_from_config(cfg)
    return TimeLaw(
        phi_start=seam.phi_start,
        phi_end=seam.phi_end,
        seam_radius=seam.radius,
        travel_speed=cfg.weld.travel_speed,
        ramp_time=cfg.weld.ramp_time,
    )
