"""What "feasible" means for a weld, and why a weld is not: the ``reasons`` of summary.json.

A weld is **feasible** when both parts hold:

* it is *collision-free with the margins*: at every sample of the timed trajectory,
  links 2..5 keep their margin from the pipe, the arm its margin above the floor, the
  bodies in the column's planes theirs from the plinth column (when it is an obstacle)
  and the in-plane pairs theirs (the weld requirements' margins,
  :meth:`pipeweld.planning.requirements.requirement_set.RequirementSet.sampled_margins`).
  The planner guarantees this on its
  own grid, or refuses the seam (:class:`pipeweld.exceptions.InfeasiblePath`, exit 2);
  here it is checked again on the samples that trajectory.csv holds; and in 3-D, coal
  finds no contact between the workcell.urdf bodies at any sample and every pair keeps
  its margin (:mod:`pipeweld.robot.collision`, joined by :func:`add_collision_verdict`);
* it is *within the URDF limits*: every joint stays within its position range, and its
  peak velocity and peak effort stay within the URDF's velocity and effort limits
  (:func:`pipeweld.reports.weld_report.joint_statistics`).

:func:`infeasibility_reasons` lists every broken part as a plain dict (JSON-ready), one
per joint and limit or per obstacle, with the value, the limit, and when; an empty list
means feasible. The CLI's exit status follows it (0 feasible, 1 not).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.motion.trajectory import WeldTrajectory
from pipeweld.planning.requirements.requirement import SampledClearance
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.reports.summary_types import JointStatistics, Reason, WeldSummary

if TYPE_CHECKING:
    from pipeweld.robot.collision import CollisionCheck

Array = NDArray[np.float64]

#: Units of joint 1 (prismatic plinth) and of joints 2..6 (revolute), per quantity.
_UNITS = {
    "position": ("m", "rad"),
    "velocity": ("m/s", "rad/s"),
    "effort": ("N", "N·m"),
}


def _reason(check: str, subject: str, value: float, limit: float, t: float | None,
            phi: float, message: str) -> Reason:
    """One reason: what was checked, on what, value against limit, when (SI units)."""
    return {
        "check": check,
        "subject": subject,
        "value": float(value),
        "limit": float(limit),
        "time": None if t is None else float(t),
        "phi": float(phi),
        "message": message,
    }


def _when(t: Array | None, phi: Array, i: int) -> str:
    """Where sample ``i`` is, for a message: its time, or its seam angle on a path."""
    return f"t = {t[i]:.4g} s" if t is not None else f"phi = {phi[i]:.4g} rad"


def position_limit_reasons(
    q: Array, t: Array | None, phi: Array, limits: list[tuple[float, float]]
) -> list[Reason]:
    """The URDF position ranges that joint positions leave.

    Args:
        q: (N, 6) joint positions [m, rad].
        t: (N,) times [s], or None for a path in the seam angle alone.
        phi: (N,) seam angles [rad].
        limits: the six (lower, upper) position limits [m, rad], as the URDF's.

    Returns:
        One reason per joint and side broken, at the farthest sample (see
        :func:`infeasibility_reasons`; ``time`` is None without ``t``).
    """
    out: list[Reason] = []
    for j, (lo, hi) in enumerate(limits):
        name, unit = f"q{j + 1}", _UNITS["position"][0 if j == 0 else 1]
        for value, limit, side in ((q[:, j], hi, "above"), (-q[:, j], lo, "below")):
            i = int(np.argmax(value))
            if not value[i] <= (limit if side == "above" else -limit):  # NaN breaks it
                qi = float(q[i, j])
                out.append(_reason(
                    "position_limit", name, qi, limit, None if t is None else t[i], phi[i],
                    f"{name} position {qi:.4g} {unit} {side} its URDF limit "
                    f"{limit:.4g} {unit} at {_when(t, phi, i)}",
                ))
    return out


def joint_position_limits(cfg: Config) -> list[tuple[float, float]]:
    """The six joints' position limits as the URDF has them [m, rad]."""
    r = cfg.robot
    lo, hi = r.plinth_travel
    return [(float(lo), float(hi))] + [(-r.joint_limit, r.joint_limit)] * 5


def _limit_reasons(traj: WeldTrajectory, joints: dict[str, JointStatistics]) -> list[Reason]:
    """The URDF limits each joint breaks (position, velocity, effort), from its statistics."""
    effort = np.asarray(traj.dynamics.effort)
    ranges = [joints[f"q{j + 1}"]["position_limits"] for j in range(6)]
    limits = [(lo, hi) for lo, hi in ranges]
    out = position_limit_reasons(traj.q, traj.t, traj.phi, limits)
    for j in range(6):
        name, st = f"q{j + 1}", joints[f"q{j + 1}"]
        unit = {k: v[0 if j == 0 else 1] for k, v in _UNITS.items()}
        for check, series, limit in (("velocity", traj.dq[:, j], st["velocity_limit"]),
                                     ("effort", effort[:, j], st["effort_limit"])):
            i = int(np.argmax(np.abs(series)))
            peak = abs(float(series[i]))
            if not peak <= limit:  # a NaN peak breaks the limit too
                out.append(_reason(
                    f"{check}_limit", name, peak, limit, traj.t[i], traj.phi[i],
                    f"{name} peak |{check}| {peak:.4g} {unit[check]} above its URDF limit "
                    f"{limit:.4g} {unit[check]} at t = {traj.t[i]:.4g} s",
                ))
    return out


def _clearance_reasons(traj: WeldTrajectory, cfg: Config) -> list[Reason]:
    """The obstacle margins the sampled trajectory breaks (pipe, floor, plinth column, pairs)."""
    sampled = SampledClearance(traj.clearance, traj.floor_clearance, traj.plinth_clearance,
                               traj.pair_slack)
    out: list[Reason] = []
    for m in requirement_set(cfg).sampled_margins(sampled):
        values, margin = m.values, m.margin
        i = int(np.argmin(values))
        if not values[i] >= margin:  # argmin finds a NaN first; it breaks the margin
            out.append(_reason(
                m.check, m.subject, values[i], margin, traj.t[i], traj.phi[i],
                f"clearance of {m.subject} {values[i] * 1000.0:.4g} mm below {m.source} "
                f"{margin * 1000.0:.4g} mm at t = {traj.t[i]:.4g} s",
            ))
    return out


def infeasibility_reasons(
    traj: WeldTrajectory, cfg: Config, joints: dict[str, JointStatistics]
) -> list[Reason]:
    """Why the weld is not feasible: every broken margin and URDF limit; empty if feasible.

    Args:
        traj: the weld trajectory.
        cfg: the configuration (margins).
        joints: :func:`pipeweld.reports.weld_report.joint_statistics` of ``traj`` (limits).

    Returns:
        Reasons, clearances first, then the position limits of q1..q6, then their
        velocity and effort limits, each a
        dict with ``check`` (e.g. ``effort_limit``, ``pipe_clearance``), ``subject``
        (``q2``, or the obstacle), ``value`` (the peak or the smallest clearance, SI),
        ``limit`` (SI), ``time`` [s] and ``phi`` [rad] where it happens, and ``message``
        (one line for a person).
    """
    return _clearance_reasons(traj, cfg) + _limit_reasons(traj, joints)


def collision_reasons(collision: CollisionCheck) -> list[Reason]:
    """Why the 3-D collision check fails: one reason per pair in contact or below its margin.

    Args:
        collision: the 3-D collision check (:func:`pipeweld.robot.collision.check_collisions`).

    Returns:
        Reasons as :func:`infeasibility_reasons` gives them, ``check`` ``collision_3d``
        (contact) or ``collision_3d_margin``, ``subject`` the pair (``link2-link4``),
        ``value`` its smallest distance [m] and ``limit`` 0 or its margin [m].
    """
    out: list[Reason] = []
    for p in collision.pairs:
        if p.ok:
            continue
        pair, d = f"{p.a}-{p.b}", p.min_distance
        if p.contacts:
            check, limit = "collision_3d", 0.0
            message = (f"coal: {p.a} and {p.b} in contact at {p.contacts} samples, "
                       f"penetration {-d * 1000.0:.4g} mm at t = {p.time:.4g} s")
        else:
            check, limit = "collision_3d_margin", p.margin
            message = (f"coal: {p.a} and {p.b} {d * 1000.0:.4g} mm apart, below "
                       f"{p.margin_source} {limit * 1000.0:.4g} mm at {p.below_margin} "
                       f"samples, closest at t = {p.time:.4g} s")
        out.append(_reason(check, pair, d, limit, p.time, p.phi, message))
    return out


def add_collision_verdict(summary: WeldSummary, collision: CollisionCheck) -> None:
    """Join the 3-D check to the summary's verdict, in place.

    A failed check makes the weld neither collision-free nor feasible; its reasons
    (:func:`collision_reasons`) follow the 2-D clearance reasons in ``reasons``.
    """
    extra = collision_reasons(collision)
    if not extra:
        return
    reasons = summary["reasons"]
    at = sum(1 for r in reasons if r["check"].endswith("_clearance"))
    summary["reasons"] = reasons[:at] + extra + reasons[at:]
    summary["collision_free"] = False
    summary["feasible"] = False


def add_procedure_verdict(summary: WeldSummary, reasons: list[Reason]) -> None:
    """Join a procedure's sectors outside its qualified ranges to the verdict, in place.

    Each such sector makes the weld not feasible; its reasons follow the others.
    """
    if not reasons:
        return
    summary["reasons"] = [*summary["reasons"], *reasons]
    summary["feasible"] = False
