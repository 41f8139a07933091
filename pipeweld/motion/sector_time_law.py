"""The time law along the seam when the travel speed changes by sector.

The cruise speed ``V(s)`` is a :class:`~pipeweld.motion.blended_steps.BlendedSteps`
schedule of travel speeds over the travel angle ``u = s / rho`` (C² through the
blends). The start and stop ramps are those of :class:`~pipeweld.motion.time_law.TimeLaw`,
applied to a warped clock ``tau(t)``, the present law at unit speed:

* ``tau' = h(t / T_r)`` on the start ramp (``tau = T_r H(t / T_r)``),
* ``tau' = 1`` in cruise (``tau = t - T_r / 2``),
* ``tau' = h((T - t) / T_r)`` on the stop ramp,

with ``h`` the quintic smoothstep and ``H`` its integral. The tip then moves by
``ds / dtau = V(s)``, i.e. ``tau(s) = int_0^s ds' / V(s')`` (:class:`ArcClock`), so

    T = tau(S) + T_r,   ds/dt = V(s) tau',   d2s/dt2 = V'(s) V(s) tau'^2 + V(s) tau''.

``V`` is C² in ``s`` and ``tau'`` is C² in ``t``, so speed, acceleration and jerk are
continuous (``s(t)`` is C², indeed C³); the speed is ``V(s)`` exactly outside the ramps
and the blends. With all sector speeds equal to ``V`` this is :class:`TimeLaw`
(``s = V tau``). The seam angle is ``phi = phi_start + sign s / rho`` as in
:class:`TimeLaw`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.exceptions import ConfigError
from pipeweld.motion.arc_clock import ArcClock, solve_increasing
from pipeweld.motion.blended_steps import BlendedSteps
from pipeweld.motion.time_law import TimeLawSample, smoothstep, uniform_sample_times

Array = NDArray[np.float64]

_PEAK_SAMPLES = 129  # samples per ramp or blend, and per refinement of the peak


def _ramp_position(y: Array) -> Array:
    """``x`` in [0, 1] with ``H(x) = y``, for ``y`` in [0, 1/2] (H the smoothstep's integral)."""

    def residual(x: Array, mask: NDArray[np.bool_]) -> tuple[Array, Array]:
        big_h, h, _, _ = smoothstep(x)
        return big_h - y[mask], h

    yc = np.clip(y, 0.0, 0.5)
    x0 = np.clip((yc / 2.5) ** 0.25, 0.0, 1.0)  # H(x) = 2.5 x^4 + O(x^5)
    return solve_increasing(residual, np.zeros_like(yc), np.ones_like(yc), x0)


@dataclass(frozen=True)
class SectorTimeLaw:
    """Sector travel speeds along the seam, C² through the blends, with C² start/stop ramps.

    Attributes:
        phi_start: seam angle of the start [rad].
        phi_end: seam angle of the end [rad] (either side of ``phi_start``).
        seam_radius: radius ``rho`` of the tip's circle, R + standoff [m].
        speeds: cruise travel speed [m/s] over the travel angle
            ``u = |phi - phi_start|`` [rad]; its span is ``|phi_end - phi_start|``.
        ramp_time: duration T_r of each ramp [s].
    """

    phi_start: float
    phi_end: float
    seam_radius: float
    speeds: BlendedSteps
    ramp_time: float
    _clock: ArcClock = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        """Validate the law and tabulate its clock; errors name the field."""
        if not (math.isfinite(self.phi_start) and math.isfinite(self.phi_end)):
            raise ConfigError("phi_end", (self.phi_start, self.phi_end), "finite seam angles [rad]")
        span = abs(self.phi_end - self.phi_start)
        if span == 0.0:
            raise ConfigError("phi_end", self.phi_end, "a seam of length > 0")
        if not (self.ramp_time >= 0.0 and math.isfinite(self.ramp_time)):
            raise ConfigError("weld.ramp_time", self.ramp_time, "a finite number >= 0")
        if not math.isclose(self.speeds.span, span, rel_tol=1e-12, abs_tol=0.0):
            raise ConfigError(
                "speeds.span",
                self.speeds.span,
                f"the seam's {span:.12g} rad, |phi_end - phi_start|",
            )
        v = self.speeds.values
        if self.speeds.blend_angle == 0.0 and any(a != b for a, b in zip(v, v[1:], strict=False)):
            raise ConfigError(
                "speeds.blend_angle", 0.0, "> 0 where the travel speed changes (a step is not C²)"
            )
        object.__setattr__(self, "_clock", ArcClock(self.speeds, self.seam_radius))
        if self.ramp_time >= self._clock.total:
            raise ConfigError(
                "weld.ramp_time",
                self.ramp_time,
                f"less than {self._clock.total:.6g} s, the seam's time at the sector speeds, "
                "so that both ramps fit in the weld",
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
        """Weld duration ``T = int_0^S ds / V(s) + T_r`` [s]."""
        return self._clock.total + self.ramp_time

    @property
    def max_speed(self) -> float:
        """Largest cruise speed [m/s]; the tip speed never exceeds it (blends are monotone)."""
        return max(self.speeds.values)

    @property
    def ramp_arc_length(self) -> float:
        """Arc the tip travels on the longer of the start and stop ramps [m]."""
        start, stop = self.evaluate([self.ramp_time, self.duration - self.ramp_time]).arc
        return max(float(start), self.arc_length - float(stop))

    def cruise_speed(self, arc: ArrayLike) -> Array:
        """Scheduled cruise speed ``V(s)`` [m/s] at arcs ``s`` [m] (without the ramps)."""
        return self._clock.speed(arc)[0]

    def sample_times(self, dt: float) -> Array:
        """Sample times ``0, dt, 2 dt, ...`` and the exact end time T [s].

        Raises:
            ConfigError: when ``dt`` is not a finite number > 0.
        """
        return uniform_sample_times(self.duration, dt)

    def _warp(self, tc: Array) -> tuple[Array, Array, Array]:
        """Warped clock ``tau`` [s], ``tau'`` [-] and ``tau''`` [1/s] at times ``tc`` in [0, T]."""
        tr, end = self.ramp_time, self.duration
        tau = tc - 0.5 * tr if tr > 0.0 else tc.copy()
        d1, d2 = np.ones_like(tc), np.zeros_like(tc)
        if tr > 0.0:
            up = tc < tr
            big_h, h, dh, _ = smoothstep(tc[up] / tr)
            tau[up], d1[up], d2[up] = tr * big_h, h, dh / tr
            down = tc > end - tr
            big_h, h, dh, _ = smoothstep((end - tc[down]) / tr)
            tau[down], d1[down], d2[down] = self._clock.total - tr * big_h, h, -dh / tr
        return tau, d1, d2

    def _unwarp(self, tau: Array) -> Array:
        """Times t [s] at which the warped clock reads ``tau`` [s] (``tau`` in [0, tau(S)])."""
        tr, total = self.ramp_time, self._clock.total
        if tr == 0.0:
            return tau.copy()
        t = tau + 0.5 * tr
        up = tau < 0.5 * tr
        t[up] = tr * _ramp_position(tau[up] / tr)
        down = tau > total - 0.5 * tr
        t[down] = self.duration - tr * _ramp_position((total - tau[down]) / tr)
        return t

    def evaluate(self, t: ArrayLike) -> TimeLawSample:
        """Evaluate arc length, speed, acceleration and the seam angle with its derivatives.

        Args:
            t: times [s]; values outside [0, T] are held at the ends (at rest).

        Returns:
            The time law at ``t`` (1-D arrays of the same length).
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        tc = np.clip(t, 0.0, self.duration)
        tau, d1, d2 = self._warp(tc)
        arc = np.minimum(self._clock.arc_of_tau(tau), self.arc_length)
        arc[tc >= self.duration] = self.arc_length  # the end exactly, as TimeLaw's
        v, dv = self._clock.speed(arc)
        speed = v * d1
        accel = dv * v * d1 * d1 + v * d2
        outside = (t < 0.0) | (t > self.duration)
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

    def time_at_arc(self, arc: ArrayLike) -> Array:
        """Times [s] at which the tip passes arcs ``s`` [m] (held to [0, S]), ramps included."""
        sc = np.clip(np.atleast_1d(np.asarray(arc, dtype=float)), 0.0, self.arc_length)
        t = np.clip(self._unwarp(self._clock.tau_of_arc(sc)), 0.0, self.duration)
        # The tip creeps into the ends (t(s) is ill-conditioned there): the ends exactly.
        t[sc >= self.arc_length] = self.duration
        return t

    def sector_times(self) -> Array:
        """Time [s] the tip spends in each sector of ``speeds``, ramps included; sums to T."""
        edges = self.seam_radius * np.asarray(self.speeds.edges)
        t = self.time_at_arc(edges)
        t[0], t[-1] = 0.0, self.duration
        return np.diff(t)

    @cached_property
    def peak_tangential_acceleration(self) -> float:
        """Largest |d2s/dt2| [m/s^2] (0 with neither ramps nor speed changes).

        Found numerically: the acceleration is 0 outside the ramps and the blends, so
        each ramp and each blend (in time) is sampled at 129 points and the interval
        round the largest sample is resampled four times (each 64 times narrower); the
        result is the true peak to about 1e-12 relative (TimeLaw's 15 V / (8 T_r) when
        all speeds are V).
        """
        end, tr = self.duration, self.ramp_time
        spans = [(0.0, tr), (end - tr, end)] if tr > 0.0 else []
        for p in self.speeds.pieces():
            if p.blend and p.v_lo != p.v_hi:
                lo, hi = self.time_at_arc(self.seam_radius * np.array([p.u_lo, p.u_hi]))
                spans.append((float(lo), float(hi)))
        peak = 0.0
        for lo, hi in spans:
            for _ in range(5):
                t = np.linspace(lo, hi, _PEAK_SAMPLES)
                a = np.abs(self.evaluate(t).accel)
                k = int(np.argmax(a))
                peak = max(peak, float(a[k]))
                lo, hi = float(t[max(k - 1, 0)]), float(t[min(k + 1, t.size - 1)])
        return peak
