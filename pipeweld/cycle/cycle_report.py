"""The cycle's summary.json, report.md and trajectory.csv (with its ``phase`` column).

:class:`CycleSummary` names summary.json's keys (:func:`cycle_summary` builds it);
report.md (:func:`cycle_report`) reads those keys and the typed results of the 3-D check,
the motor sizing and the verification.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, TypedDict

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.cycle.clearance_check import PhaseClearance
from pipeweld.cycle.multipass import REWIND, TRANSFER
from pipeweld.cycle.plan import TOPPRA_PHASES, CyclePlan
from pipeweld.cycle.samples import CycleSamples
from pipeweld.cycle.verification import STANDOFF_TOLERANCE, CycleVerification
from pipeweld.outputs.json_value import JsonObject
from pipeweld.outputs.text_formats import csv_text
from pipeweld.reports.markdown import split_section
from pipeweld.reports.motor_report import motor_report_markdown
from pipeweld.reports.summary_types import Provenance
from pipeweld.sizing.motors import MotorSizing

if TYPE_CHECKING:
    from pipeweld.robot.collision import CollisionCheck

#: Numeric columns of the cycle's trajectory.csv (``phase`` is the second column).
CYCLE_COLUMNS: tuple[str, ...] = (
    "t",
    *(f"q{i}" for i in range(1, 7)),
    *(f"dq{i}" for i in range(1, 7)),
    *(f"ddq{i}" for i in range(1, 7)),
    *(f"tau{i}" for i in range(1, 7)),
)


class PhaseSummary(TypedDict):
    """One phase in the cycle's summary.json: its time [s], timing law and peaks (SI).

    The peaks are per joint q1..q6 (m/s or rad/s, m/s² or rad/s², N or N·m); ``clearance``
    is :meth:`pipeweld.cycle.clearance_check.PhaseClearance.to_dict` [m].
    """

    start: float
    duration: float
    timing: str
    peak_velocity: list[float]
    peak_acceleration: list[float]
    peak_effort: list[float]
    clearance: JsonObject


class CycleLimits(TypedDict):
    """The TOPP-RA moves' limits per joint (SI): velocity, acceleration and effort."""

    velocity: list[float]
    acceleration: list[float]
    effort: list[float]


class _CycleSummaryFirst(TypedDict):
    """The keys :func:`cycle_summary` writes (all required)."""

    config: str
    cycle_time: float
    weld_time: float
    phases: dict[str, PhaseSummary]
    samples: int
    limits: CycleLimits
    peak_effort: list[float]
    actuators: list[str]
    collision_3d: JsonObject
    motors: JsonObject
    verification: JsonObject | None
    feasible: bool
    timings: dict[str, float]


class CycleSummary(_CycleSummaryFirst, total=False):
    """The cycle's summary.json (SI units).

    ``cycle_time`` and ``weld_time`` [s] (a procedure's: the arc-on time of all its
    arcs), each phase by its key in cycle order (its name; a procedure's prefixed by its
    arc, ``pass 1 root half A: weld``), the samples, the moves' limits, the peak efforts
    over the cycle, the mounted actuators, the 3-D check, the motor sizing, the
    verification (None when off), the verdict, the stage timings [s] and, added by the
    job, the provenance. A procedure's cycle adds ``time_split`` (arc_on, interpass,
    moves, dwells [s], :func:`pipeweld.cycle.multipass.time_split`) and ``pass_times``
    (arc-on time of each pass by its number [s]).
    """

    provenance: Provenance
    time_split: dict[str, float]
    pass_times: dict[str, float]


def trajectory_csv(plan: CyclePlan, samples: CycleSamples,
                   passes: tuple[NDArray[np.int64], NDArray[np.int64]] | None = None) -> str:
    """trajectory.csv: ``t, phase, q1..q6, dq1..dq6, ddq1..ddq6, tau1..tau6`` (SI).

    Args:
        plan: the cycle.
        samples: its samples.
        passes: a procedure's integer ``pass`` and ``sector`` of each sample (0 outside
            the weld phases), appended as the last two columns; None: no such columns.
    """
    header: tuple[str, ...] = CYCLE_COLUMNS
    columns: list[np.ndarray] = [samples.t, *samples.q.T, *samples.dq.T, *samples.ddq.T,
                                 *samples.dynamics.effort.T]
    if passes is not None:
        header = (*header, "pass", "sector")
        columns += list(passes)
    lines = csv_text(header, columns, "trajectory.csv").splitlines()
    names = [plan.names[k] for k in samples.phase]
    out = ["t,phase," + lines[0].split(",", 1)[1]]
    out += [f"{t},{name},{rest}" for (t, rest), name in
            zip((line.split(",", 1) for line in lines[1:]), names, strict=True)]
    return "\n".join(out) + "\n"


def _peaks(values: np.ndarray) -> list[float]:
    return np.abs(values).max(axis=0).tolist()


def cycle_summary(
    cfg: Config, plan: CyclePlan, samples: CycleSamples,
    clearances: tuple[PhaseClearance, ...], coal: CollisionCheck, motors: MotorSizing,
    verification: CycleVerification | None, timings: dict[str, float],
) -> CycleSummary:
    """summary.json: cycle time, and by phase its time, peaks, clearances; motors; checks."""
    phases: dict[str, PhaseSummary] = {}
    for k, (phase, clear) in enumerate(zip(plan.phases, clearances, strict=True)):
        at = np.flatnonzero(samples.phase == k)
        if at.size == 0:
            # A phase shorter than 1e-9 of a sample period (cycle.park_dwell = 1e-300) has
            # only its end sampled, the join, which is the next phase's first sample: its
            # peaks are the state there (the phase moves the arm by nothing in between).
            at = np.flatnonzero(samples.t >= phase.start)[:1]
        phases[phase.key] = {
            "start": phase.start, "duration": float(phase.motion.duration),
            "timing": "TOPP-RA" if phase.name in (*TOPPRA_PHASES, TRANSFER, REWIND) else (
                "weld time law" if phase.name == "weld" else (
                    "quintic" if phase.name in ("touchdown", "liftoff")
                    else "dwell")),
            "peak_velocity": _peaks(samples.dq[at]),
            "peak_acceleration": _peaks(samples.ddq[at]),
            "peak_effort": _peaks(samples.dynamics.effort[at]),
            "clearance": clear.to_dict(),
        }
    feasible = bool(coal.ok and motors.all_fit and (verification is None or verification.on_seam))
    return {
        "config": cfg.name, "cycle_time": plan.duration,
        "weld_time": sum(float(p.motion.duration) for p in plan.phases if p.name == "weld"),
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


def split_lines(summary: CycleSummary) -> list[str]:
    """report.md's split of a procedure's cycle time: arc-on, interpass, moves, dwells."""
    split, passes = summary["time_split"], summary["pass_times"]
    lines = ["## Cycle time split", "",
             "| part | time [s] | share |", "|---|---|---|"]
    total = summary["cycle_time"]
    names = {"arc_on": "passes (arc on)", "interpass": "interpass waits",
             "moves": "moves (approach, touch-downs, lift-offs, unwinds, transfers, to park)",
             "dwells": "dwells (park, gas pre- and post-flow)"}
    lines += [f"| {names[k]} | {v:.2f} | {100.0 * v / total:.1f} % |" for k, v in split.items()]
    lines += [f"| **cycle** | **{total:.2f}** | 100 % |", "",
              "| pass | arc-on time [s] |", "|---|---|"]
    lines += [f"| {k} | {v:.2f} |" for k, v in passes.items()]
    return lines


def _row(values: list[float], digits: int = 3) -> str:
    return " | ".join(f"{v:.{digits}g}" for v in values)


def cycle_report(summary: CycleSummary, files: list[str], motors: MotorSizing,
                 coal: CollisionCheck, verification: CycleVerification | None) -> str:
    """report.md of the cycle: its summary and the typed results of its checks."""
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
    if "time_split" in s:
        lines += ["", *split_lines(s)]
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
    v = verification
    if v is not None:
        lines += ["## Forward-dynamics verification of the whole cycle", "",
                  f"{v.law.replace('_', ' ')}, RK4 dt {v.dt:g} s: weld phase peak "
                  f"standoff error {v.weld_standoff_error * 1000:.3g} mm (limit "
                  f"{STANDOFF_TOLERANCE * 1000:g} mm): "
                  f"{'on the seam' if v.on_seam else 'OFF THE SEAM'}.", "",
                  "| phase | peak tip tracking error [m] | min pipe clearance [m] |",
                  "|---|---|---|"]
        lines += [f"| {n} | {e.tip_tracking_error:.3g} | {e.min_pipe_clearance:.4g} |"
                  for n, e in v.phases.items()]
        lines.append("")
    lines += ["## 3-D collision check (coal, every sample)", "",
              f"{'clear' if coal.ok else 'NOT clear'}: {coal.samples} samples, "
              f"{coal.contacts} contacts.", ""]
    heading, body = split_section(motor_report_markdown(motors))
    lines += [f"## {heading} (over the whole cycle)", "", body, "", "## Outputs", ""]
    lines += [f"- `{name}`" for name in files]
    return "\n".join(lines) + "\n"
