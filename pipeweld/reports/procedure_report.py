"""report.md of ``pipeweld procedure``: the WPS and its calculations, as engineers read it.

Units as a WPS gives them: mm, degrees, A, V, m/min wire feed, mm/min travel, kJ/mm heat
input, s and g. Every number comes from
:class:`pipeweld.procedure.procedure_summary.ProcedureSummary`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from pipeweld.procedure.clock import phi_to_clock
from pipeweld.procedure.procedure_summary import ProcedureSummary
from pipeweld.procedure.wps_table import clock_text

_MM = 1e3
_MM2 = 1e6
_KJ_MM = 1e-6
_MM_MIN = 60000.0


def _table(header: list[str], rows: Iterable[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def verdict(s: ProcedureSummary) -> str:
    """One sentence: within the qualified ranges or not, and why not."""
    if s.feasible:
        return ("Every sector's heat input and travel speed lie within the procedure's "
                "qualified ranges (feasible: true).")
    return "Outside the qualified ranges (feasible: false):\n\n" + "\n".join(
        f"- {reason}" for reason in s.reasons)


def process_section(s: ProcedureSummary) -> str:
    """Process, wire, joint and the groove's areas against the beads."""
    p, j, w = s.procedure, s.procedure.joint, s.procedure.wire
    k = s.rows[0].k
    items = [
        ["process", f"{p.process} (k = {k:g}, EN 1011-1)"],
        ["wire", f"{w.diameter * _MM:g} mm, deposition efficiency {w.deposition_efficiency:g}, "
                 f"{w.density:g} kg/m^3"],
        ["joint", f"single V, wall {j.wall_thickness * _MM:g} mm, bevel "
                  f"{math.degrees(j.bevel_angle):.1f} deg per side, root face "
                  f"{j.root_face * _MM:g} mm, root gap {j.root_gap * _MM:g} mm"],
        ["cap", f"reinforcement {j.cap_reinforcement * _MM:g} mm, {j.cap_overhang * _MM:g} mm "
                "past each groove edge"],
        ["groove area", f"{s.groove_area * _MM2:.2f} mm^2 + crown {s.reinforcement_area * _MM2:.2f}"
                        f" mm^2 = {(s.groove_area + s.reinforcement_area) * _MM2:.2f} mm^2"],
        ["fill bead area", f"{s.fill_bead_area * _MM2:.2f} mm^2 (mean of the fill passes)"],
        ["passes", f"{len(p.passes)} configured; the groove needs {s.passes_needed} of the fill "
                   "bead area"],
        ["interpass", f"wait {p.interpass_wait:g} s, at most {p.interpass_temperature_max:g} °C "
                      "(recorded, not simulated)"],
    ]
    return "## Process and joint\n\n" + _table(["", ""], items)


def passes_section(s: ProcedureSummary) -> str:
    """One row per pass: where it runs and what it deposits."""
    rows = [[
        str(p.number), p.name, p.kind, p.direction,
        clock_text(s.procedure.passes[p.number - 1].start_clock),
        f"{p.radius * _MM:.2f}", f"{p.layer_top * _MM:.2f}", f"{p.bead_area * _MM2:.2f}",
        f"{p.arc_time:.1f}", f"{p.wire_mass * 1e3:.1f}", f"{p.deposition_rate * 3600.0:.2f}",
        f"{p.heat_input_range[0] * _KJ_MM:.3f}–{p.heat_input_range[1] * _KJ_MM:.3f}",
    ] for p in s.passes]
    head = ["pass", "name", "kind", "direction", "start", "electrode radius [mm]",
            "layer top [mm]", "bead [mm^2]", "arc time [s]", "wire [g]", "deposition [kg/h]",
            "heat input [kJ/mm]"]
    return ("## Passes\n\nThe electrode radius is the bore's plus the layer's top plus "
            "weld.standoff; the layer tops fill the groove from the root with each pass's "
            "bead area.\n\n" + _table(head, rows))


def sectors_section(s: ProcedureSummary) -> str:
    """One row per sector (procedure.csv in WPS units)."""
    rows = [[
        str(r.pass_number), str(r.sector_number), r.name,
        f"{clock_text(phi_to_clock(r.path.phi_start))}→{clock_text(phi_to_clock(r.path.phi_end))}",
        f"{r.path.current:g}", f"{r.path.voltage:g}", f"{r.path.wire_feed_speed * 60.0:.2f}",
        f"{r.path.travel_speed * _MM_MIN:.0f}", f"{r.heat_input * _KJ_MM:.3f}",
        f"{r.arc_energy * _KJ_MM:.3f}", f"{r.arc_time:.1f}", f"{r.wire_mass * 1e3:.1f}",
    ] for r in s.rows]
    head = ["pass", "sector", "name", "clock", "I [A]", "U [V]", "WFS [m/min]",
            "v [mm/min]", "heat input [kJ/mm]", "arc energy [kJ/mm]", "arc time [s]", "wire [g]"]
    return (f"## Sectors\n\nSetpoints blend into the next sector's over "
            f"{math.degrees(s.procedure.blend_angle):.1f} deg of seam angle; arc times include "
            "the start and stop ramps (weld.ramp_time).\n\n" + _table(head, rows))


def qualified_section(s: ProcedureSummary) -> str:
    """The qualified ranges and the verdict."""
    (q_lo, q_hi), (v_lo, v_hi) = (s.procedure.heat_input_range,
                                  s.procedure.travel_speed_range)
    return ("## Qualified ranges\n\n"
            f"Heat input {q_lo * _KJ_MM:.3f}–{q_hi * _KJ_MM:.3f} kJ/mm, travel speed "
            f"{v_lo * _MM_MIN:.0f}–{v_hi * _MM_MIN:.0f} mm/min.\n\n" + verdict(s))


def cycle_section(s: ProcedureSummary) -> str:
    """Arc-on time, waits and the total, with what is not counted."""
    return ("## Cycle time\n\n"
            f"Arc on {s.arc_time:.1f} s, interpass waits {s.interpass_total:.1f} s: "
            f"{s.cycle_time:.1f} s ({s.cycle_time / 60.0:.1f} min). The arm's moves between "
            "the arcs (lift off, reposition to the next start, touch down) are not planned by "
            "`pipeweld procedure` and are not counted.")


FORMULAS = """## Formulas and sources

- Heat input Q = k·U·I·60 / (1000·v) in kJ/mm, v in mm/min (EN 1011-1:2009, with its
  thermal efficiency k: 0.8 for GMAW, FCAW and SMAW, 0.6 for GTAW).
- Arc energy U·I·60 / (1000·v) in kJ/mm (ASME BPVC Section IX, QW-409.1(a)).
- Bead area η·WFS·πd²/4 / v; passes needed = ⌈(groove + crown) / fill bead area⌉.
- Groove area (single V, flat-plate section): g·t + (t − f)²·tan β; crown ⅔·w_cap·r.
  The ring's curvature is ignored (relative error about t / (2R)).
- Arc time: the time the tip spends in each sector at the blended sector speeds with the
  start and stop ramps; wire fed ρ·πd²/4·∫WFS dt, deposited η times that.
"""

SCOPE = """## Not covered yet

`pipeweld weld` on this configuration welds every arc at its pass's radius and sector
speeds (plan, dynamics, 3-D check, motors, structure, verification, animation); the
moves between the passes are not planned yet: `pipeweld plan`, `cycle`, `design` and
`sweep` refuse a configuration with a procedure."""


def procedure_report(s: ProcedureSummary, outputs: Iterable[tuple[str, str]]) -> str:
    """report.md of ``pipeweld procedure``.

    Args:
        s: the procedure's numbers.
        outputs: (path, note) of every file the run writes.
    """
    listed = "\n".join(f"- `{name}`: {note}" for name, note in outputs)
    parts = [
        f"# Weld procedure {s.procedure.name}",
        process_section(s), passes_section(s), sectors_section(s), qualified_section(s),
        cycle_section(s), FORMULAS.strip(), SCOPE, "## Outputs\n\n" + listed,
    ]
    return "\n\n".join(parts) + "\n"
