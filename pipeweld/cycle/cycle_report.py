"""The cycle's summary.json, report.md and trajectory.csv (with its ``phase`` column)."""

from __future__ import annotations

from typing import Any

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.cycle.clearance_check import PhaseClearance
from pipeweld.cycle.plan import TOPPRA_PHASES, CyclePlan
from pipeweld.outputs.text_formats import csv_text
from pipeweld.reports.markdown import split_section
from pipeweld.reports.motor_report import motor_report_markdown

#: Numeric columns of the cycle's trajectory.csv (``phase`` is the second column).
CYCLE_COLUMNS: tuple[str, ...] = (
    "t",
    *(f"q{i}" for i in range(1, 7)),
    *(f"dq{i}" for i in range(1, 7)),
    *(f"ddq{i}" for i in range(1, 7)),
    *(f"tau{i}" for i in range(1, 7)),
)


def trajectory_csv(plan: CyclePlan, samples: Any) -> str:
    """trajectory.csv: ``t, phase, q1..q6, dq1..dq6, ddq1..ddq6, tau1..tau6`` (SI)."""
    columns = [samples.t, *samples.q.T, *samples.dq.T, *samples.ddq.T,
               *samples.dynamics.effort.T]
    lines = csv_text(CYCLE_COLUMNS, columns, "trajectory.csv").splitlines()
    names = [plan.names[k] for k in samples.phase]
    out = ["t,phase," + lines[0].split(",", 1)[1]]
    out += [f"{t},{name},{rest}" for (t, rest), name in
            zip((line.split(",", 1) for line in lines[1:]), names, strict=True)]
    return "\n".join(out) + "\n"


def _peaks(values: np.ndarray) -> list[float]:
    return np.abs(values).max(axis=0).tolist()


def cycle_summary(
    cfg: Config, plan: CyclePlan, samples: Any, clearances: tuple[PhaseClearance, ...],
    coal: Any, motors: Any, verification: Any, timings: dict[str, float],
) -> dict[str, Any]:
    """summary.json: cycle time, and by phase its time, peaks, clearances; motors; checks."""
    phases = {}
    for k, (phase, clear) in enumerate(zip(plan.phases, clearances, strict=True)):
        at = np.flatnonzero(samples.phase == k)
        if at.size == 0:
            # A phase shorter than 1e-9 of a sample period (cycle.park_dwell = 1e-300) has
            # only its end sampled, the join, which is the next phase's first sample: its
            # peaks are the state there (the phase moves the arm by nothing in between).
            at = np.flatnonzero(samples.t >= phase.start)[:1]
        phases[phase.name] = {
            "start": phase.start, "duration": float(phase.motion.duration),
            "timing": "TOPP-RA" if phase.name in TOPPRA_PHASES else (
                "weld time law" if phase.name == "weld" else (
                    "quintic" if phase.name in ("touchdown", "liftoff") else "dwell")),
            "peak_velocity": _peaks(samples.dq[at]),
            "peak_acceleration": _peaks(samples.ddq[at]),
            "peak_effort": _peaks(samples.dynamics.effort[at]),
            "clearance": clear.to_dict(),
        }
    feasible = bool(coal.ok and motors.all_fit and (verification is None or verification.on_seam))
    return {
        "config": cfg.name, "cycle_time": plan.duration,
        "weld_time": float(plan.phase("weld").motion.duration),
        "phases": phases, "samples": int(samples.t.size),
        "limits": {"velocity": list(cfg.cycle.velocity_limits),
                   "acceleration": list(cfg.cycle.acceleration_limits),
                   "effort": list(cfg.cycle.effort_limits)},
        "peak_effort": _peaks(samples.dynamics.effort),
        "actuators": list(cfg.robot.actuators),
        "collision_3d": coal.to_dict(), "motors": motors.to_dict(),
        "verification": None if verification is None else verification.to_dict(),
        "feasible": feasible, "timings": timings,
    }


def _row(values: list[float], digits: int = 3) -> str:
    return " | ".join(f"{v:.{digits}g}" for v in values)


def cycle_report(summary: dict[str, Any], files: list[str], motors: Any) -> str:
    """report.md of the cycle."""
    s = summary
    lines = [f"# Weld cycle: {s['config']}", "",
             f"Cycle time **{s['cycle_time']:.2f} s**, of which the weld "
             f"{s['weld_time']:.2f} s. The cycle is "
             f"**{'feasible' if s['feasible'] else 'NOT feasible'}** (every phase clear of "
             "the obstacles with the planner's margins, 3-D check, motors, verification).", "",
             "## Cycle time by phase", "",
             "| phase | start [s] | duration [s] | timing | min pipe clearance [m] | "
             "min torch clearance [m] |", "|---|---|---|---|---|---|"]
    for name, p in s["phases"].items():
        c = p["clearance"]
        lines.append(f"| {name} | {p['start']:.3f} | {p['duration']:.3f} | {p['timing']} | "
                     f"{c['pipe']:.4g} | {c['torch']:.4g} |")
    lines += ["", "## Peak efforts by phase (inverse dynamics, q1 [N], q2..q6 [N m])", "",
              "| phase | q1 | q2 | q3 | q4 | q5 | q6 |", "|---|---|---|---|---|---|---|"]
    lines += [f"| {n} | {_row(p['peak_effort'])} |" for n, p in s["phases"].items()]
    lines += ["", "## Peak joint speeds by phase (q1 [m/s], q2..q6 [rad/s])", "",
              "| phase | q1 | q2 | q3 | q4 | q5 | q6 |", "|---|---|---|---|---|---|---|"]
    lines += [f"| {n} | {_row(p['peak_velocity'])} |" for n, p in s["phases"].items()]
    lines += ["", f"Limits of the TOPP-RA moves: velocity {s['limits']['velocity']}, "
              f"acceleration {s['limits']['acceleration']}, effort {s['limits']['effort']}.",
              ("The mounted motors' pull-out torque at speed (robot.actuators, over "
               "motors.safety_factor) limits the efforts too." if s["actuators"] else
               "No actuators mounted (robot.actuators): the effort limit is constant, not "
               "the motors' speed-dependent pull-out torque."), ""]
    v = s["verification"]
    if v is not None:
        lines += ["## Forward-dynamics verification of the whole cycle", "",
                  f"{v['law'].replace('_', ' ')}, RK4 dt {v['step']:g} s: weld phase peak "
                  f"standoff error {v['weld_standoff_error'] * 1000:.3g} mm (limit "
                  f"{v['standoff_tolerance'] * 1000:g} mm): "
                  f"{'on the seam' if v['on_seam'] else 'OFF THE SEAM'}.", "",
                  "| phase | peak tip tracking error [m] | min pipe clearance [m] |",
                  "|---|---|---|"]
        lines += [f"| {n} | {p['tip_tracking_error']:.3g} | {p['min_pipe_clearance']:.4g} |"
                  for n, p in v["phases"].items()]
        lines.append("")
    coal = s["collision_3d"]
    lines += ["## 3-D collision check (coal, every sample)", "",
              f"{'clear' if coal['ok'] else 'NOT clear'}: {coal['samples']} samples, "
              f"{coal['contacts']} contacts.", ""]
    heading, body = split_section(motor_report_markdown(motors))
    lines += [f"## {heading} (over the whole cycle)", "", body, "", "## Outputs", ""]
    lines += [f"- `{name}`" for name in files]
    return "\n".join(lines) + "\n"
