"""The procedure's numbers per pass and sector: heat input, arc energy, arc time and wire.

Each arc of the procedure (a double-up half, or a one-way pass;
:func:`pipeweld.procedure.pass_paths.pass_paths`) runs its sectors' travel speeds,
blended over ``procedure.blend_angle``, with the weld's start and stop ramps
(``weld.ramp_time``): :class:`pipeweld.motion.sector_time_law.SectorTimeLaw`. A sector's
row holds

* its nominal setpoints and, from them, the heat input ``k U I / v`` and the arc energy
  ``U I / v`` (:mod:`pipeweld.procedure.heat_input`);
* its arc time: the time the tip spends between the sector's boundaries (the middles
  of the blends) under that time law, ramps included;
* the wire fed meanwhile, ``rho (pi d^2 / 4) int WFS(t) dt``, with the wire feed speed
  blended by position as the travel speed is.

Rows are numbered per pass across its halves (half B's sectors after half A's).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.config.procedure_sections import ProcedureConfig
from pipeweld.exceptions import ConfigError
from pipeweld.motion.blended_steps import BlendedSteps
from pipeweld.motion.sector_time_law import SectorTimeLaw
from pipeweld.procedure.clock import phi_to_clock
from pipeweld.procedure.heat_input import arc_energy, heat_input, thermal_efficiency, wire_section
from pipeweld.procedure.pass_paths import HalfPath, SectorPath, pass_paths

Array = NDArray[np.float64]

#: Gauss–Legendre nodes per sub-interval, and sub-intervals per sector, of the wire integral.
_GAUSS_NODES = 16
_GAUSS_PIECES = 32


@dataclass(frozen=True)
class SectorRow:
    """One sector of one arc of a pass, as procedure.csv lists it (SI units here).

    Attributes:
        pass_number: 1-based pass number [-].
        sector_number: 1-based number of the sector within its pass, across halves [-].
        name: e.g. ``root A 6:00-4:30`` (pass, half, clock range).
        arc: the arc (half) it lies on.
        path: its seam-angle range and setpoints.
        k: thermal efficiency of the process [-].
        heat_input: k U I / v [J/m].
        arc_energy: U I / v [J/m].
        arc_time: time the tip spends in the sector, ramps included [s].
        wire_mass: wire fed in the sector [kg].
    """

    pass_number: int
    sector_number: int
    name: str
    arc: HalfPath
    path: SectorPath
    k: float
    heat_input: float
    arc_energy: float
    arc_time: float
    wire_mass: float


@dataclass(frozen=True)
class ArcTiming:
    """One arc's time law and its sectors' rows.

    Attributes:
        arc: the arc (a double-up half or a one-way pass).
        law: its time law (sector speeds, blends, ramps).
        rows: its sectors' rows, in travel order.
    """

    arc: HalfPath
    law: SectorTimeLaw
    rows: tuple[SectorRow, ...]

    @property
    def arc_time(self) -> float:
        """Arc-on time of the arc, its time law's duration [s]."""
        return self.law.duration

    @property
    def wire_mass(self) -> float:
        """Wire fed on the arc [kg]."""
        return sum(r.wire_mass for r in self.rows)


def clock_text(clock: float) -> str:
    """A clock reading as h:mm, 12 for the top (e.g. 4.5 -> ``4:30``, 0 -> ``12:00``)."""
    minutes = int(round(clock * 60.0)) % 720
    hours, rest = divmod(minutes, 60)
    return f"{hours or 12}:{rest:02d}"


def schedule(arc: HalfPath, values: list[float], blend_angle: float) -> BlendedSteps:
    """A setpoint of ``arc``'s sectors over its travel angle, blended at the boundaries."""
    starts = [abs(s.phi_start - arc.phi_start) for s in arc.sectors[1:]]
    return BlendedSteps(span=arc.span, boundaries=starts, values=values,
                        blend_angle=blend_angle if len(values) > 1 else 0.0)


def arc_time_law(arc: HalfPath, proc: ProcedureConfig, ramp_time: float) -> SectorTimeLaw:
    """The time law of ``arc``: its sectors' travel speeds, blended, with the ramps."""
    speeds = schedule(arc, [s.travel_speed for s in arc.sectors], proc.blend_angle)
    return SectorTimeLaw(phi_start=arc.phi_start, phi_end=arc.phi_end, seam_radius=arc.radius,
                         speeds=speeds, ramp_time=ramp_time)


def _fed_length(law: SectorTimeLaw, feed: BlendedSteps, t0: float, t1: float) -> float:
    """Wire length fed between times t0 and t1, int WFS(u(t)) dt [m] (Gauss–Legendre)."""
    if t1 <= t0:
        return 0.0
    x, w = np.polynomial.legendre.leggauss(_GAUSS_NODES)
    edges = np.linspace(t0, t1, _GAUSS_PIECES + 1)
    mid, half = 0.5 * (edges[1:] + edges[:-1]), 0.5 * np.diff(edges)
    t = (mid[:, None] + half[:, None] * x[None, :]).ravel()
    u = np.abs(law.evaluate(t).phi - law.phi_start)
    wfs = feed.value(np.clip(u, 0.0, feed.span)).reshape(_GAUSS_PIECES, _GAUSS_NODES)
    return float(np.sum(half[:, None] * w[None, :] * wfs))


def arc_timing(arc: HalfPath, proc: ProcedureConfig, ramp_time: float,
               first_number: int) -> ArcTiming:
    """The time law and sector rows of one arc; rows numbered from ``first_number``."""
    law = arc_time_law(arc, proc, ramp_time)
    feed = schedule(arc, [s.wire_feed_speed for s in arc.sectors], proc.blend_angle)
    times = law.sector_times()
    ends = np.concatenate([[0.0], np.cumsum(times)])
    k, section = thermal_efficiency(proc.process), wire_section(proc.wire)
    rows = []
    for i, path in enumerate(arc.sectors):
        fed = _fed_length(law, feed, float(ends[i]), float(ends[i + 1]))
        half = "" if arc.half == "whole" else f" {arc.half}"
        name = (f"{arc.pass_name}{half} {clock_text(phi_to_clock(path.phi_start))}-"
                f"{clock_text(phi_to_clock(path.phi_end))}")
        rows.append(SectorRow(
            pass_number=arc.pass_index + 1, sector_number=first_number + i, name=name,
            arc=arc, path=path, k=k,
            heat_input=heat_input(k, path.voltage, path.current, path.travel_speed),
            arc_energy=arc_energy(path.voltage, path.current, path.travel_speed),
            arc_time=float(times[i]), wire_mass=proc.wire.density * section * fed,
        ))
    return ArcTiming(arc=arc, law=law, rows=tuple(rows))


def procedure_timings(cfg: Config) -> tuple[ArcTiming, ...]:
    """Every arc of ``cfg``'s procedure in welding order, timed, with its sectors' rows.

    Raises:
        ConfigError: when ``cfg`` has no procedure, or an arc's time law is refused
            (e.g. ``weld.ramp_time`` longer than an arc).
    """
    proc = cfg.procedure
    if proc is None:
        raise ConfigError("procedure", None, "a procedure: section (a multi-pass weld)")
    arcs = pass_paths(cfg)
    return tuple(arc_timing(arc, proc, cfg.weld.ramp_time, first)
                 for arc, first in zip(arcs, first_sector_numbers(arcs), strict=True))


def first_sector_numbers(arcs: Sequence[HalfPath]) -> tuple[int, ...]:
    """The number procedure.csv gives each arc's first sector.

    A pass's sectors count from 1 on, through both halves of a double-up pass (half B's
    first follows A's last).
    """
    firsts: list[int] = []
    number: dict[int, int] = {}
    for arc in arcs:
        first = number.get(arc.pass_index, 1)
        firsts.append(first)
        number[arc.pass_index] = first + len(arc.sectors)
    return tuple(firsts)


def sector_rows(timings: tuple[ArcTiming, ...]) -> tuple[SectorRow, ...]:
    """All rows of the procedure, in welding order."""
    return tuple(row for timing in timings for row in timing.rows)


@dataclass(frozen=True)
class RangeBreach:
    """A sector setpoint outside the procedure's qualified range.

    Attributes:
        row: the sector's row.
        quantity: ``heat_input`` [J/m] or ``travel_speed`` [m/s].
        value: the sector's value, in that quantity's SI unit.
        low: the qualified range's least value.
        high: its largest value.
    """

    row: SectorRow
    quantity: str
    value: float
    low: float
    high: float

    @property
    def message(self) -> str:
        """One line for a person, in the WPS's units (kJ/mm, mm/min)."""
        r = self.row
        where = f"pass {r.pass_number} sector {r.sector_number} ({r.name})"
        if self.quantity == "heat_input":
            return (f"{where}: heat input {self.value / 1e6:.3f} kJ/mm outside the qualified "
                    f"{self.low / 1e6:.3f}..{self.high / 1e6:.3f} kJ/mm")
        return (f"{where}: travel speed {self.value * 60000.0:.0f} mm/min outside the qualified "
                f"{self.low * 60000.0:.0f}..{self.high * 60000.0:.0f} mm/min")


def range_breaches(rows: tuple[SectorRow, ...], proc: ProcedureConfig) -> tuple[RangeBreach, ...]:
    """Each sector's heat input and travel speed outside the qualified ranges, in row order."""
    (q_lo, q_hi), (v_lo, v_hi) = proc.heat_input_range, proc.travel_speed_range
    out = []
    for r in rows:
        q, v = r.heat_input, r.path.travel_speed
        if not q_lo <= q <= q_hi:
            out.append(RangeBreach(r, "heat_input", q, q_lo, q_hi))
        if not v_lo <= v <= v_hi:
            out.append(RangeBreach(r, "travel_speed", v, v_lo, v_hi))
    return tuple(out)


def out_of_range(rows: tuple[SectorRow, ...], proc: ProcedureConfig) -> tuple[str, ...]:
    """A reason per sector whose heat input or travel speed leaves the qualified range."""
    return tuple(b.message for b in range_breaches(rows, proc))
