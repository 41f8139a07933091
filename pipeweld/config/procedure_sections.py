"""The weld procedure's configuration (a WPS): joint, wire, passes and their sectors by clock.

One frozen dataclass per (sub)section, declared as the other sections are (default,
check and doc per field; SI units, °C for the interpass temperature only), and
:func:`procedure_from_dict`, which parses the ``procedure:`` section and runs the checks
that need nothing but the section itself: the qualified ranges, the joint, the order of
the passes, tie-in and overlap, and the sectors of every pass (contiguous, in travel
order, covering the pass's nominal span, each wider than ``blend_angle``). The checks
that need the groove's geometry and the pipe are
:func:`pipeweld.procedure.procedure_checks.check_procedure`'s.

Clock positions (docs/configuration.md, "The weld procedure"): seen looking along world
+y, 12 o'clock at the top and 3 o'clock on the far side from the plinth. Travel ``ccw``
(the seam angle increasing) runs the clock backwards (6 -> 3 -> 12), ``cw`` forwards.
A double-up pass's sectors describe its half A, which travels ccw from ``start_clock``
over 6 h; one-way passes travel 12 h in their own direction.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from pipeweld.config.field_checks import each, in_range, one_of, spec
from pipeweld.config.section_parsing import section_from_dict
from pipeweld.exceptions import ConfigError

#: Hours of the clock face in one turn [h].
HOURS_PER_TURN = 12.0
#: Two clock readings closer than this are the same position [h] (about 5e-10 rad).
CLOCK_TOLERANCE = 1e-9
#: Pass kinds in the order they are welded (hot passes before fill passes).
PASS_KINDS = ("root", "hot", "fill", "cap")
#: Nominal span of a pass's sectors by direction [h]: one way round, or one half.
NOMINAL_HOURS = {"ccw": 12.0, "cw": 12.0, "double-up": 6.0}


def _named(value: str) -> str | None:
    """Check a non-empty name."""
    return None if isinstance(value, str) and value.strip() else "a non-empty name"


def _listed(value: tuple[Any, ...]) -> str | None:
    """Check a non-empty list (of passes or sectors)."""
    return None if len(value) > 0 else "a non-empty list"


_CLOCK = in_range(0.0, HOURS_PER_TURN)
_TIE = in_range(0.0, math.pi / 2.0)


@dataclass(frozen=True)
class SectorConfig:
    """One sector of a pass: a clock range in travel order and its four setpoints."""

    from_clock: float = spec(6.0, _CLOCK, "clock position where the sector starts [h]")
    to_clock: float = spec(0.0, _CLOCK, "clock position where the sector ends [h]")
    current: float = spec(150.0, in_range(0.0, 2000.0, True), "welding current [A]")
    voltage: float = spec(20.0, in_range(0.0, 100.0, True), "arc voltage [V]")
    wire_feed_speed: float = spec(0.1, in_range(0.0, 1.0, True), "wire feed speed [m/s]")
    travel_speed: float = spec(
        0.005, in_range(0.0, 1.0, True), "electrode tip speed along the seam [m/s]"
    )


@dataclass(frozen=True)
class PassConfig:
    """One pass (one layer of one bead): its kind, direction, start and sectors."""

    name: str = spec("pass", _named, "name of the pass in the reports [-]")
    kind: str = spec("fill", one_of(*PASS_KINDS), "root, hot, fill or cap [-]")
    direction: str = spec(
        "double-up",
        one_of("double-up", "ccw", "cw"),
        "double-up: two halves from start_clock, A ccw then B cw; ccw, cw: 360 deg one way [-]",
    )
    start_clock: float = spec(6.0, _CLOCK, "clock position of the start, staggered [h]")
    tie_in: float = spec(
        0.0, _TIE, "double-up: half B overruns each of half A's craters by this [rad]"
    )
    overlap: float = spec(0.0, in_range(0.0, math.pi), "one-way: weld past 360 deg by this [rad]")
    sectors: tuple[SectorConfig, ...] = spec(
        (), _listed, "sectors in travel order (of half A on a double-up pass) [-]"
    )


@dataclass(frozen=True)
class JointConfig:
    """The single-V groove of the butt joint (flat-plate cross-section)."""

    wall_thickness: float = spec(0.0127, in_range(0.0, 0.2, True), "pipe wall thickness [m]")
    bevel_angle: float = spec(
        0.1745,
        in_range(0.0, math.radians(60.0)),
        "bevel per side, half the included angle of the V [rad]",
    )
    root_face: float = spec(0.0013, in_range(0.0, 0.2), "root face (land) height [m]")
    root_gap: float = spec(0.001, in_range(0.0, 0.05), "gap between the root faces [m]")
    cap_reinforcement: float = spec(
        0.0015, in_range(0.0, 0.02), "cap height above the pipe surface [m]"
    )
    cap_overhang: float = spec(
        0.0015, in_range(0.0, 0.02), "cap width past each groove edge [m]"
    )


@dataclass(frozen=True)
class WireConfig:
    """The filler wire."""

    diameter: float = spec(0.0009, in_range(1e-4, 0.01), "wire diameter [m]")
    deposition_efficiency: float = spec(
        0.97, in_range(0.0, 1.0, True), "deposited / fed wire mass (spatter lost) [-]"
    )
    density: float = spec(7850.0, in_range(1000.0, 25000.0), "wire density [kg/m^3]")


@dataclass(frozen=True)
class ProcedureConfig:
    """The weld procedure (WPS) of a multi-pass weld."""

    name: str = spec("WPS", _named, "name of the procedure specification [-]")
    process: str = spec(
        "GMAW", one_of("GMAW", "FCAW", "GTAW", "SMAW"), "welding process (sets k, EN 1011-1) [-]"
    )
    heat_input_range: tuple[float, ...] = spec(
        (0.2e6, 1.5e6), each(in_range(0.0, 1e9, True), 2), "qualified heat input, min, max [J/m]"
    )
    travel_speed_range: tuple[float, ...] = spec(
        (0.002, 0.02), each(in_range(0.0, 1.0, True), 2), "qualified travel speed, min, max [m/s]"
    )
    blend_angle: float = spec(
        0.0873,
        in_range(0.0, math.pi, True),
        "seam angle over which setpoints blend into the next sector's [rad]",
    )
    interpass_wait: float = spec(120.0, in_range(0.0, 1e5), "wait between two passes [s]")
    interpass_temperature_max: float = spec(
        250.0, in_range(0.0, 1500.0), "highest interpass temperature, recorded only [°C]"
    )
    max_bead_width: float = spec(
        0.012, in_range(0.0, 0.1, True), "widest single stringer bead, no weaving [m]"
    )
    joint: JointConfig = spec(JointConfig(), None, "the single-V groove [-]")
    wire: WireConfig = spec(WireConfig(), None, "the filler wire [-]")
    passes: tuple[PassConfig, ...] = spec((), _listed, "passes, root first and cap last [-]")


# --------------------------------------------------------------------------- clock hours
def hours_along(c_from: float, c_to: float, direction: str) -> float:
    """Clock hours travelled from ``c_from`` to ``c_to`` in ``direction``, in [0, 12) [h].

    ``ccw`` (seam angle increasing) runs the clock backwards, ``cw`` forwards.
    """
    diff = c_from - c_to if direction == "ccw" else c_to - c_from
    return diff % HOURS_PER_TURN


def signed_hours_along(c_from: float, c_to: float, direction: str) -> float:
    """:func:`hours_along` wrapped into (-6, 6]: negative when ``c_to`` lies behind [h]."""
    hours = hours_along(c_from, c_to, direction)
    return hours - HOURS_PER_TURN if hours > 0.5 * HOURS_PER_TURN else hours


def travel_direction(p: PassConfig) -> str:
    """The direction the pass's sectors are listed in: ccw for a double-up pass (half A)."""
    return "ccw" if p.direction == "double-up" else p.direction


def sector_hours(s: SectorConfig, direction: str) -> float:
    """A sector's span in travel order, in (0, 12] [h]; equal ends are a whole turn."""
    hours = hours_along(s.from_clock, s.to_clock, direction)
    near_zero = min(hours, HOURS_PER_TURN - hours) <= CLOCK_TOLERANCE
    return HOURS_PER_TURN if near_zero else hours


@dataclass(frozen=True)
class ArcWorkBound:
    """Upper bounds of the work a procedure's arcs imply (pipeweld.config.workload).

    Attributes:
        duration: arc-on time of every arc with its ramps, each pass's span at its
            slowest sector [s] (at least the time the arcs take).
        longest_span: the seam angle of the longest single arc [rad] (the planner
            plans one arc at a time).
        slowest: the slowest sector's travel speed [m/s] and ``fastest`` the fastest.
        slowest_field: that sector's field, e.g. ``procedure.passes[2].sectors[0].travel_speed``.
    """

    duration: float
    longest_span: float
    slowest: float
    fastest: float
    slowest_field: str


def arc_work_bound(proc: ProcedureConfig, radius: float, ramp_time: float) -> ArcWorkBound:
    """Bound the procedure's arc-on time from its numbers alone, before anything is planned.

    A double-up pass welds 2 pi + 2 tie_in in two arcs, a one-way pass 2 pi + overlap in
    one; each arc has two ramps (``ramp_time`` each, at most ``ramp_time`` more than at
    cruise speed).

    Args:
        proc: the procedure.
        radius: the largest electrode radius of any pass [m] (e.g. R + cap
            reinforcement + standoff).
        ramp_time: ``weld.ramp_time`` [s].
    """
    duration, longest = 0.0, 0.0
    speeds = [(s.travel_speed, f"procedure.passes[{k}].sectors[{j}].travel_speed")
              for k, p in enumerate(proc.passes) for j, s in enumerate(p.sectors)]
    for p in proc.passes:
        double = p.direction == "double-up"
        span = 2.0 * math.pi + (2.0 * p.tie_in if double else p.overlap)
        arcs = 2 if double else 1
        slowest = min(s.travel_speed for s in p.sectors)
        duration += radius * span / slowest + arcs * ramp_time
        longest = max(longest, math.pi + 2.0 * p.tie_in if double else span)
    (low, field), high = min(speeds), max(v for v, _ in speeds)
    return ArcWorkBound(duration, longest, low, high, field)


# --------------------------------------------------------------------------- parsing
def procedure_from_dict(data: Any, prefix: str = "procedure") -> ProcedureConfig:
    """Parse and check the ``procedure:`` section.

    Args:
        data: the section as parsed from YAML (a mapping).
        prefix: its dotted name in the errors.

    Returns:
        The procedure, checked as far as the section alone allows.

    Raises:
        ConfigError: naming the dotted field (``procedure.passes[2].sectors[0].current``)
            on an unknown key, a bad value, a range whose min is not below its max, a
            root face as thick as the wall, passes out of order (one root first, one cap
            last, hot passes before fill passes), a tie-in on a one-way pass or an
            overlap on a double-up one, sectors that overlap, leave a gap or do not
            cover the pass, and a blend wider than the shortest sector.
    """
    if not isinstance(data, Mapping):
        raise ConfigError(
            prefix, data, "a mapping of the weld procedure's keys (leave it out for one pass)"
        )
    proc: ProcedureConfig = section_from_dict(ProcedureConfig, data, prefix)
    for name in ("heat_input_range", "travel_speed_range"):
        lo, hi = getattr(proc, name)
        if not lo < hi:
            raise ConfigError(f"{prefix}.{name}", [lo, hi], "[min, max] with min < max")
    _check_joint(proc.joint, f"{prefix}.joint")
    _check_pass_order(proc.passes, f"{prefix}.passes")
    for k, p in enumerate(proc.passes):
        where = f"{prefix}.passes[{k}]"
        _check_tie_in_and_overlap(p, where)
        _check_sectors(p, where)
    _check_blend(proc, prefix)
    return proc


def _check_joint(j: JointConfig, where: str) -> None:
    """The root face below the wall's top, and a groove with an area."""
    if j.root_face >= j.wall_thickness:
        raise ConfigError(
            f"{where}.root_face", j.root_face, f"< {where}.wall_thickness = {j.wall_thickness:g} m"
        )
    if j.root_gap == 0.0 and j.bevel_angle == 0.0:
        raise ConfigError(
            f"{where}.root_gap", j.root_gap, "> 0 when bevel_angle is 0 (the groove has no area)"
        )


def _check_pass_order(passes: tuple[PassConfig, ...], where: str) -> None:
    """Exactly one root, first, and one cap, last; hot passes before fill passes."""
    if len(passes) < 2:
        raise ConfigError(where, [p.name for p in passes], "at least a root and a cap pass")
    last = len(passes) - 1
    for k, p in enumerate(passes):
        if k == 0 and p.kind != "root":
            raise ConfigError(f"{where}[0].kind", p.kind, "'root' (the first pass)")
        if k == last and p.kind != "cap":
            raise ConfigError(f"{where}[{k}].kind", p.kind, "'cap' (the last pass)")
        if 0 < k < last and p.kind in ("root", "cap"):
            raise ConfigError(
                f"{where}[{k}].kind", p.kind, "'hot' or 'fill' (one root first, one cap last)"
            )
        if 0 < k and PASS_KINDS.index(p.kind) < PASS_KINDS.index(passes[k - 1].kind):
            raise ConfigError(
                f"{where}[{k}].kind", p.kind,
                f"a kind that may follow a {passes[k - 1].kind!r} pass (the order is root, hot, "
                "fill, cap)",
            )


def _check_tie_in_and_overlap(p: PassConfig, where: str) -> None:
    """tie_in belongs to double-up passes, overlap to one-way passes."""
    if p.direction != "double-up" and p.tie_in != 0.0:
        raise ConfigError(
            f"{where}.tie_in", p.tie_in, "0 on a one-way pass (its overlap is 'overlap')"
        )
    if p.direction == "double-up" and p.overlap != 0.0:
        raise ConfigError(
            f"{where}.overlap", p.overlap, "0 on a double-up pass (its halves overlap by 'tie_in')"
        )


def _check_sectors(p: PassConfig, where: str) -> None:
    """The sectors start at start_clock, follow each other and cover the nominal span."""
    direction, nominal = travel_direction(p), NOMINAL_HOURS[p.direction]
    first = p.sectors[0]
    if abs(signed_hours_along(p.start_clock, first.from_clock, direction)) > CLOCK_TOLERANCE:
        raise ConfigError(
            f"{where}.sectors[0].from_clock", first.from_clock,
            f"the pass's start_clock {p.start_clock:g} h",
        )
    for i in range(1, len(p.sectors)):
        prev_to, s = p.sectors[i - 1].to_clock, p.sectors[i]
        step = signed_hours_along(prev_to, s.from_clock, direction)
        field = f"{where}.sectors[{i}].from_clock"
        if step < -CLOCK_TOLERANCE:
            raise ConfigError(
                field, s.from_clock,
                f"the previous to_clock {prev_to:g} h: it overlaps the previous sector by "
                f"{-step:.6g} h",
            )
        if step > CLOCK_TOLERANCE:
            raise ConfigError(
                field, s.from_clock,
                f"the previous to_clock {prev_to:g} h: it leaves a gap of {step:.6g} h after "
                "the previous sector",
            )
    total = sum(sector_hours(s, direction) for s in p.sectors)
    if abs(total - nominal) > CLOCK_TOLERANCE * len(p.sectors):
        last = len(p.sectors) - 1
        raise ConfigError(
            f"{where}.sectors[{last}].to_clock", p.sectors[last].to_clock,
            f"the end of the pass: the sectors cover {total:.6g} h of the pass's {nominal:g} h",
        )


def _check_blend(proc: ProcedureConfig, prefix: str) -> None:
    """blend_angle at most the shortest sector's span (in seam angle)."""
    spans = [
        (sector_hours(s, travel_direction(p)) * math.pi / 6.0, k, i)
        for k, p in enumerate(proc.passes)
        for i, s in enumerate(p.sectors)
    ]
    shortest, k, i = min(spans)
    if proc.blend_angle > shortest:
        raise ConfigError(
            f"{prefix}.blend_angle", proc.blend_angle,
            f"at most the shortest sector's span, {shortest:.6g} rad "
            f"({prefix}.passes[{k}].sectors[{i}])",
        )
