"""The cycle of a multi-pass procedure: every arc welded, with the moves between them.

park -> approach (to arc 1's lifted start, as for one weld) -> for each arc k:
touchdown -> pre_flow -> weld (arc k's path at its sector time law) -> post_flow ->
liftoff -> unwind (TOPP-RA back along arc k's own path, the torch ``cycle.lift`` off
it, to its start: the joints unwind the arc's own turns) -> transfer (TOPP-RA on a
joint line from arc k's lifted start to arc k+1's) -> interpass (a dwell of
``procedure.interpass_wait`` at arc k+1's lifted start, between two passes only, not
between the two halves of one pass) -> ... after the last arc, the transfer goes back to
arc 1's lifted start and to_park reverses the approach.

The transfer is a straight joint line: the arcs are planned one by one, so two arcs may
meet the same point in different elbow branches and joint turns (the example's lifted
starts differ by up to 13 rad in q6), and a joint line between them can sweep a link
through the pipe or the floor. The cycle's clearance check
(:mod:`pipeweld.cycle.clearance_check`) checks every transfer as it checks every phase
and names the one that collides; a collision-free transfer between such poses is a
motion-planning problem this module does not solve.

Every phase starts and ends at rest with zero acceleration (:mod:`pipeweld.cycle.plan`),
so the cycle is C² at every join.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.cycle.moves import Dwell
from pipeweld.cycle.plan import (
    CyclePlan,
    Phase,
    approach_poses,
    arc_motions,
    check_cycle_config,
    cycle_limits,
    lifted_on_path,
)
from pipeweld.exceptions import ConfigError
from pipeweld.export.controller_samples import TimedMotion, WeldMotion
from pipeweld.motion.repositioning import time_optimal_move
from pipeweld.procedure.arc_plans import ArcPlan, sample_sectors
from pipeweld.procedure.wps_table import first_sector_numbers
from pipeweld.robot.model import RobotModel

if TYPE_CHECKING:
    import pinocchio as pin

Array = NDArray[np.float64]

#: The move between two arcs: a TOPP-RA joint line between their lifted starts.
TRANSFER = "transfer"
#: The dwell between two passes (``procedure.interpass_wait``).
INTERPASS = "interpass"
#: The phases that move the arm (arc off); the others are the arcs, waits and dwells.
MOVE_PHASES = ("approach", "touchdown", "liftoff", "unwind", TRANSFER, "to_park")
#: The dwells that are neither arc-on nor the interpass wait: park and the gas flows.
DWELL_PHASES = ("park", "pre_flow", "post_flow")


def _lifted_start(cfg: Config, plan: ArcPlan) -> Array:
    jp = plan.path.joint_path
    return lifted_on_path(cfg, jp, np.array([float(jp.phi_start)]), np.array([cfg.cycle.lift]))[0]


def _procedure_motions(
    cfg: Config, plans: Sequence[ArcPlan], model: pin.Model | RobotModel
) -> list[tuple[str, TimedMotion, int | None, float | None]]:
    """(name, motion, arc index, seam radius) of every phase in cycle order."""
    proc = cfg.procedure
    if proc is None or not plans:
        raise ConfigError("procedure", None, "a procedure: section with at least one arc")
    c, limits = cfg.cycle, cycle_limits(cfg)
    approach = approach_poses(cfg, plans[0].path.joint_path)
    starts = [_lifted_start(cfg, p) for p in plans]
    out: list[tuple[str, TimedMotion, int | None, float | None]] = [
        ("park", Dwell(approach[0], c.park_dwell), None, None),
        ("approach", time_optimal_move(approach, limits, model, ramp=c.ramp_time), None,
         plans[0].seam.radius),
    ]
    for k, p in enumerate(plans):
        if k > 0 and p.arc.pass_index != plans[k - 1].arc.pass_index:
            out.append((INTERPASS, Dwell(starts[k], proc.interpass_wait), k, p.seam.radius))
        jp = p.path.joint_path
        out += [(name, motion, k, p.seam.radius) for name, motion in
                arc_motions(cfg, jp, WeldMotion(jp, p.law), limits, model)]
        n = (k + 1) % len(plans)
        if n != k:  # one arc alone: the unwind ends at its start, where the approach began
            move = time_optimal_move(np.array([starts[k], starts[n]]), limits, model,
                                     ramp=c.ramp_time)
            out.append((TRANSFER, move, k, min(p.seam.radius, plans[n].seam.radius)))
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
