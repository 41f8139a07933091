"""Every arc of the procedure planned: its seam at the pass radius, its time law and path.

Each arc of :func:`pipeweld.procedure.pass_paths.pass_paths` (a double-up half or a
whole one-way pass) is a seam of its own (:func:`pipeweld.geometry.seam.arc_seam`: the
electrode tip on the circle of the pass's radius, from the arc's start to its end), timed
at its sectors' travel speeds (:func:`pipeweld.procedure.wps_table.arc_time_law`) and
planned as the single weld is (:func:`pipeweld.planning.planner.plan_weld_path`). Each
arc starts and ends at rest; the moves between them are the cycle's.

**Poses the cycle can join.** Planned alone, the arcs of one pass start in different
elbow branches and windings about the pipe: half A (6 -> 3 -> 12) starts with the arm
wrapped over the pipe's far side, half B (6 -> 9 -> 12) from below, and no pose near
6 o'clock starts both (the ladder finds none). At 12 o'clock both halves end with the arm
over the top. So every arc after the first is planned to *end* near the first arc's end
(:func:`plan_joined_arc`: its last rung's links within
:data:`pipeweld.planning.search.NEAR_SPREAD`), and its joint values are moved by whole
turns to those nearest the first arc's end (:func:`nearest_turns`): the cycle's move
between two arcs is then a short joint line between their lifted ends, and the arm
reaches the next start along that arc's own lifted path. An arc that cannot end there is
planned freely (its move from the others is then checked, and refused, by the cycle).

:func:`sample_sectors` tells which sector a sample's seam angle lies in: the sector's
nominal range on the arc (a blend straddles a boundary; its samples count to the sector
they are in).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.exceptions import ArcInfeasible, ConfigError, InfeasiblePath
from pipeweld.geometry.seam import Seam, SeamOf, arc_seam
from pipeweld.motion.sector_time_law import SectorTimeLaw
from pipeweld.planning.planner import WeldPath, plan_weld_path
from pipeweld.procedure.pass_paths import HalfPath, pass_paths
from pipeweld.procedure.wps_table import arc_time_law

Array = NDArray[np.float64]

#: One whole turn of a revolute joint [rad].
TURN = 2.0 * math.pi

#: A planner of one arc: ``(cfg, seam) -> WeldPath``.
ArcPlanner = Callable[[Config, Seam], WeldPath]


@dataclass(frozen=True)
class ArcPlan:
    """One arc of the procedure, planned.

    Attributes:
        arc: the arc: its pass, half, direction, radius and sectors.
        seam: the seam the tip follows, at the arc's radius.
        law: its time law at the sectors' travel speeds, ramps included.
        path: the planner's path along ``seam``.
    """

    arc: HalfPath
    seam: Seam
    law: SectorTimeLaw
    path: WeldPath

    @property
    def label(self) -> str:
        """``pass <k> <name>`` and its half (``A``/``B``) for a double-up pass."""
        half = "" if self.arc.half == "whole" else f" half {self.arc.half}"
        return f"pass {self.arc.pass_index + 1} {self.arc.pass_name}{half}"


def arc_label(arc: HalfPath) -> str:
    """``procedure.passes[k]`` (its name, its half) for messages."""
    half = "" if arc.half == "whole" else f", half {arc.half}"
    return f"procedure.passes[{arc.pass_index}] ({arc.pass_name}{half})"


def seam_of_arc(cfg: Config, arc: HalfPath) -> Seam:
    """The seam of ``arc``: its start, end and electrode radius on ``cfg``'s pipe."""
    return arc_seam(cfg, arc.phi_start, arc.phi_end, arc.radius)


def arc_seam_of(arc_index: int) -> SeamOf:
    """The seam of the procedure's arc ``arc_index`` as a function of the configuration.

    A diagnosis of a refused arc varies the configuration (e.g. ``pipe.distance``) and
    rebuilds the arc's seam from it (its radius follows the pipe and the groove).
    """

    def seam_of(cfg: Config) -> Seam:
        return seam_of_arc(cfg, pass_paths(cfg)[arc_index])

    return seam_of


def nearest_turns(cfg: Config, path: WeldPath, near: Array) -> WeldPath:
    """``path`` with whole turns added to joints 2..6, its end nearest the pose ``near``.

    A joint's turns are added only where the whole path stays within
    ``robot.joint_limit`` (checked on the planner's samples and its C2 path on a 10x finer
    grid); the poses, efforts and clearances are those of ``path``.

    Args:
        cfg: the configuration (``robot.joint_limit``).
        path: a planned path.
        near: (6,) the pose q1..q6 [m, rad] its end should be nearest.
    """
    jp = path.joint_path
    fine = np.linspace(float(jp.phi_start), float(jp.phi_end), 10 * len(path.phi))
    q = np.vstack([path.q, jp.evaluate(fine).q])
    turns = np.zeros(6)
    for j in range(1, 6):
        k = round((float(near[j]) - float(path.q[-1, j])) / TURN)
        if k and np.abs(q[:, j] + k * TURN).max() <= cfg.robot.joint_limit:
            turns[j] = k * TURN
    if not turns.any():
        return path
    old = np.zeros(6) if jp.joint_turns is None else np.asarray(jp.joint_turns)
    moved = dataclasses.replace(jp, joint_turns=tuple(float(v) for v in old + turns))
    return dataclasses.replace(path, q=path.q + turns, joint_path=moved)


def plan_joined_arc(cfg: Config, seam: Seam, end_near: Array | None) -> WeldPath:
    """Plan one arc to end near ``end_near``, in its nearest turns; else freely.

    Args:
        cfg: the configuration.
        seam: the arc's seam.
        end_near: (6,) the pose q1..q6 [m, rad] the arc should end near (the first arc's
            end); None: plan freely (the first arc).

    Raises:
        InfeasiblePath: when the arc cannot be planned at all.
    """
    if end_near is None:
        return plan_weld_path(cfg, seam)
    try:
        path = plan_weld_path(cfg, seam, end_near=end_near)
    except InfeasiblePath:
        path = plan_weld_path(cfg, seam)
    return nearest_turns(cfg, path, end_near)


def plan_arcs(cfg: Config, plan: ArcPlanner | None = None) -> tuple[ArcPlan, ...]:
    """Plan every arc of ``cfg``'s procedure, in welding order.

    Args:
        cfg: a configuration with a ``procedure:`` section.
        plan: the planner of one arc; ``None`` is :func:`plan_joined_arc`, every arc
            after the first ending near the first arc's end.

    Raises:
        ConfigError: naming ``procedure`` when there is none, or an arc's ramps too long.
        ArcInfeasible: when an arc cannot be planned; its reason names the pass and half.
    """
    proc = cfg.procedure
    if proc is None:
        raise ConfigError("procedure", None, "a procedure: section (a multi-pass weld)")
    plans: list[ArcPlan] = []
    for index, arc in enumerate(pass_paths(cfg)):
        law = arc_time_law(arc, proc, cfg.weld.ramp_time)
        seam = seam_of_arc(cfg, arc)
        try:
            if plan is None:
                path = plan_joined_arc(cfg, seam, plans[0].path.q[-1] if plans else None)
            else:
                path = plan(cfg, seam)
        except InfeasiblePath as exc:
            raise ArcInfeasible(
                index, f"procedure.passes[{arc.pass_index}]",
                f"{arc_label(arc)} at radius {arc.radius:.6g} m: {exc.reason}",
                exc.phi, exc.value, exc.valid) from exc
        plans.append(ArcPlan(arc=arc, seam=seam, law=law, path=path))
    return tuple(plans)


def sample_sectors(arc: HalfPath, phi: ArrayLike) -> NDArray[np.int64]:
    """The position in ``arc.sectors`` of the sector range holding each seam angle.

    Args:
        arc: the arc.
        phi: (N,) seam angles on the arc [rad] (outside it: the first or last range).

    Returns:
        (N,) indices into ``arc.sectors``; a boundary belongs to the range that starts
        there.
    """
    travel = arc.sign * (np.asarray(phi, dtype=float) - arc.phi_start)
    ends = np.array([abs(s.phi_end - arc.phi_start) for s in arc.sectors[:-1]])
    return np.searchsorted(ends, travel, side="right").astype(np.int64)
