"""The cycle of a multi-pass procedure: every arc welded, with the moves between them.

Each arc is reached at its *lifted end* and rewound along its own lifted path to its
start, where it touches down:

park -> approach (along the seam normal to arc 1's lifted end) -> for each arc k:
[transfer (TOPP-RA on a joint line from arc k-1's lifted end to arc k's, arc k > 1) ->
interpass (a dwell of ``procedure.interpass_wait`` there, between two passes only, not
between the two halves of one pass)] -> rewind (TOPP-RA along arc k's own path, the
torch ``cycle.lift`` off it, from its end to its start) -> touchdown -> pre_flow -> weld
(arc k's path at its sector time law) -> post_flow -> liftoff -> ... after the last arc,
a transfer to arc 1's lifted end, and to_park reverses the approach.

Why the ends: the arcs are planned to end near the first arc's end, in its joint turns
(:mod:`pipeweld.procedure.arc_plans`), since the two halves of a double-up pass can share
their 12 o'clock end pose but not their 6 o'clock start. The transfers are then short
joint lines above 12 o'clock. The cycle's clearance check
(:mod:`pipeweld.cycle.clearance_check`) checks every transfer as it checks every phase
and names the one that collides (an arc planned freely, because it could not end near
the first, may be far in joint space).

Every phase starts and ends at rest with zero acceleration (:mod:`pipeweld.cycle.plan`),
so the cycle is C² at every join.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.cycle.lifted import clearance_slack, lifted_poses
from pipeweld.cycle.moves import Dwell
from pipeweld.cycle.plan import (
    CyclePlan,
    Phase,
    approach_poses,
    check_cycle_config,
    cycle_limits,
    lifted_on_path,
    lifted_path_move,
    weld_motions,
)
from pipeweld.exceptions import ConfigError
from pipeweld.export.controller_samples import TimedMotion, WeldMotion
from pipeweld.geometry.kinematics import wrap_angle
from pipeweld.motion.repositioning import time_optimal_move
from pipeweld.procedure.arc_plans import ArcPlan, sample_sectors
from pipeweld.procedure.wps_table import first_sector_numbers
from pipeweld.robot.model import RobotModel

if TYPE_CHECKING:
    import pinocchio as pin

Array = NDArray[np.float64]

#: The move between two arcs: a TOPP-RA joint line between their lifted ends.
TRANSFER = "transfer"
#: The move along an arc's lifted path to its start, before it is welded.
REWIND = "rewind"
#: Largest seam-angle step between the transfer's waypoints [rad] (0.5 deg).
TRANSFER_SPACING = math.radians(0.5)
#: The dwell between two passes (``procedure.interpass_wait``).
INTERPASS = "interpass"
#: The phases that move the arm (arc off); the others are the arcs, waits and dwells.
MOVE_PHASES = ("approach", REWIND, "touchdown", "liftoff", TRANSFER, "unwind", "to_park")
#: The dwells that are neither arc-on nor the interpass wait: park and the gas flows.
DWELL_PHASES = ("park", "pre_flow", "post_flow")


def transfer_poses(cfg: Config, leaving: ArcPlan, joining: ArcPlan) -> Array:
    """The transfer's waypoints, from one arc's lifted end to the next's.

    The tip moves on the circle ``cycle.lift`` off the seams (the radius blended from the
    one arc's to the other's), the tool radial, between the two ends' seam angles (the
    shorter way round). The redundancy follows the joint line between the two lifted
    end poses: each waypoint is that line's pose moved onto the circle by the lift's
    Gauss-Newton solve (:func:`pipeweld.cycle.lifted.lifted_poses`, keeping the
    clearances), so the waypoints are smooth in the seam angle and end at both poses.

    Returns:
        (K, 6) waypoints, K >= 2, one every :data:`TRANSFER_SPACING` at most.
    """
    jk, jn = leaving.path.joint_path, joining.path.joint_path
    phi_k, phi_n = float(jk.phi_end), float(jn.phi_end)
    lift = np.array([cfg.cycle.lift])
    q_k = lifted_on_path(cfg, jk, np.array([phi_k]), lift)[0]
    q_n = lifted_on_path(cfg, jn, np.array([phi_n]), lift)[0]
    gap = float(wrap_angle(phi_n - phi_k))
    count = max(int(math.ceil(abs(gap) / TRANSFER_SPACING)) + 1, 2)
    s = np.linspace(0.0, 1.0, count)
    line = (1.0 - s)[:, None] * q_k + s[:, None] * q_n
    rho_k, rho_n = leaving.seam.radius, joining.seam.radius
    d = rho_k + (rho_n - rho_k) * s + cfg.cycle.lift - rho_k  # off rho_k [m]
    poses = lifted_poses(line, phi_k + gap * s, d, jk.seam.centre_in_world, rho_k,
                         cfg.robot.lengths, "cycle.lift", clearance_slack(cfg))
    poses[0], poses[-1] = q_k, q_n  # the solve moves them by rounding only
    return poses


def _transfer(
    cfg: Config, plans: Sequence[ArcPlan], k: int, n: int, model: pin.Model | RobotModel,
) -> tuple[str, TimedMotion, int | None, float | None]:
    """The transfer from arc k's lifted end to arc n's, timed by TOPP-RA."""
    move = time_optimal_move(transfer_poses(cfg, plans[k], plans[n]), cycle_limits(cfg), model,
                             ramp=cfg.cycle.ramp_time)
    return TRANSFER, move, k, min(plans[k].seam.radius, plans[n].seam.radius)


def _procedure_motions(
    cfg: Config, plans: Sequence[ArcPlan], model: pin.Model | RobotModel
) -> list[tuple[str, TimedMotion, int | None, float | None]]:
    """(name, motion, arc index, seam radius) of every phase in cycle order."""
    proc = cfg.procedure
    if proc is None or not plans:
        raise ConfigError("procedure", None, "a procedure: section with at least one arc")
    c, limits = cfg.cycle, cycle_limits(cfg)
    approach = approach_poses(cfg, plans[0].path.joint_path, at_end=True)
    out: list[tuple[str, TimedMotion, int | None, float | None]] = [
        ("park", Dwell(approach[0], c.park_dwell), None, None),
        ("approach", time_optimal_move(approach, limits, model, ramp=c.ramp_time), None,
         plans[0].seam.radius),
    ]
    for k, p in enumerate(plans):
        jp = p.path.joint_path
        if k > 0:
            out.append(_transfer(cfg, plans, k - 1, k, model))
            if p.arc.pass_index != plans[k - 1].arc.pass_index:
                end = lifted_on_path(cfg, jp, np.array([float(jp.phi_end)]),
                                     np.array([c.lift]))[0]
                out.append((INTERPASS, Dwell(end, proc.interpass_wait), k, p.seam.radius))
        out.append((REWIND, lifted_path_move(cfg, jp, limits, model), k, p.seam.radius))
        out += [(name, motion, k, p.seam.radius) for name, motion in
                weld_motions(cfg, jp, WeldMotion(jp, p.law))]
    if len(plans) > 1:
        out.append(_transfer(cfg, plans, len(plans) - 1, 0, model))
    out.append(("to_park", time_optimal_move(approach[::-1], limits, model, ramp=c.ramp_time),
                None, plans[0].seam.radius))
    return out


def plan_procedure_cycle(
    cfg: Config, plans: Sequence[ArcPlan], model: pin.Model | RobotModel
) -> CyclePlan:
    """Build the multi-pass cycle's phases around the planned arcs.

    Args:
        cfg: a configuration with a ``procedure:`` section (``cycle`` settings, the
            interpass wait).
        plans: the procedure's arcs as planned
            (:func:`pipeweld.procedure.arc_plans.plan_arcs`), in welding order.
        model: the robot's Pinocchio model (TOPP-RA's effort limits).

    Returns:
        The cycle; each phase carries its arc's label and index and the seam radius its
        clearance check uses; ``weld_path`` and ``time_law`` are the first arc's.

    Raises:
        ConfigError: on a park pose or limits :func:`check_cycle_config` refuses, or no
            procedure.
        InfeasiblePath: when a lifted pose is out of reach or TOPP-RA finds no timing.
    """
    check_cycle_config(cfg)
    phases, start = [], 0.0
    for name, motion, arc, radius in _procedure_motions(cfg, plans, model):
        if float(motion.duration) <= 0.0:
            continue
        label = "" if arc is None else plans[arc].label
        phases.append(Phase(name=name, start=start, motion=motion, label=label, arc=arc,
                            seam_radius=radius))
        start += float(motion.duration)
    first = plans[0]
    return CyclePlan(phases=tuple(phases), weld_path=first.path.joint_path, time_law=first.law)


def time_split(plan: CyclePlan) -> dict[str, float]:
    """The cycle time [s] split into arc-on, interpass waits, moves and other dwells.

    ``arc_on`` is the weld phases (ramps included), ``interpass`` the waits between
    passes, ``moves`` the phases of :data:`MOVE_PHASES`, ``dwells`` the park dwell and
    the gas flows (:data:`DWELL_PHASES`); they add up to the cycle time.
    """
    split = {"arc_on": 0.0, "interpass": 0.0, "moves": 0.0, "dwells": 0.0}
    for p in plan.phases:
        kind = ("arc_on" if p.name == "weld" else "interpass" if p.name == INTERPASS
                else "moves" if p.name in MOVE_PHASES else "dwells")
        split[kind] += float(p.motion.duration)
    return split


def pass_time(plan: CyclePlan, plans: Sequence[ArcPlan]) -> dict[int, float]:
    """Arc-on time [s] of each pass, by its number (``procedure.passes[k]`` is k + 1)."""
    out: dict[int, float] = {}
    for p in plan.phases:
        if p.name == "weld" and p.arc is not None:
            number = plans[p.arc].arc.pass_index + 1
            out[number] = out.get(number, 0.0) + float(p.motion.duration)
    return out


def sample_phi(plan: CyclePlan, plans: Sequence[ArcPlan], t: ArrayLike) -> Array:
    """(N,) the seam angle [rad] at cycle times ``t`` (increasing).

    In a weld phase, its arc's law; elsewhere the angle where the last arc welded so far
    stopped (before the first weld: its start).
    """
    t = np.asarray(t, dtype=float)
    phi = np.full(t.size, float(plans[0].law.phi_start))
    for p in plan.phases:
        if p.name != "weld" or p.arc is None:
            continue
        law = plans[p.arc].law
        after = t >= p.start
        local = np.clip(t[after] - p.start, 0.0, float(law.duration))
        phi[after] = law.evaluate(local).phi
    return phi


def pass_sector_columns(
    plan: CyclePlan, plans: Sequence[ArcPlan], t: ArrayLike, phase: NDArray[np.int64]
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """(N,) trajectory.csv's ``pass`` and ``sector`` of each sample; 0 outside the welds.

    Numbered as procedure.csv's rows (:func:`pipeweld.weld.weld_arcs.pass_columns`):
    pass k of ``procedure.passes`` is k + 1 and a pass's sectors count from 1 through
    both halves of a double-up pass; a sample of a weld phase has its arc's pass and the
    sector its seam angle lies in, every other sample 0 and 0.
    """
    t = np.asarray(t, dtype=float)
    firsts = first_sector_numbers([p.arc for p in plans])
    passes = np.zeros(t.size, dtype=np.int64)
    sectors = np.zeros(t.size, dtype=np.int64)
    for k, p in enumerate(plan.phases):
        if p.name != "weld" or p.arc is None:
            continue
        at = phase == k
        arc = plans[p.arc]
        local = np.clip(t[at] - p.start, 0.0, float(arc.law.duration))
        passes[at] = arc.arc.pass_index + 1
        sectors[at] = sample_sectors(arc.arc, arc.law.evaluate(local).phi) + firsts[p.arc]
    return passes, sectors
