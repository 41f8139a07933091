"""Every arc of the procedure planned: its seam at the pass radius, its time law and path.

Each arc of :func:`pipeweld.procedure.pass_paths.pass_paths` (a double-up half or a
whole one-way pass) is a seam of its own (:func:`pipeweld.geometry.seam.arc_seam`: the
electrode tip on the circle of the pass's radius, from the arc's start to its end), timed
at its sectors' travel speeds (:func:`pipeweld.procedure.wps_table.arc_time_law`) and
planned as the single weld is (:func:`pipeweld.planning.planner.plan_weld_path`). Each
arc starts and ends at rest; the moves between them are the cycle's.

:func:`sample_sectors` tells which sector a sample's seam angle lies in: the sector's
nominal range on the arc (a blend straddles a boundary; its samples count to the sector
they are in).
"""

from __future__ import annotations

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


def plan_arcs(cfg: Config, plan: ArcPlanner | None = None) -> tuple[ArcPlan, ...]:
    """Plan every arc of ``cfg``'s procedure, in welding order.

    Args:
        cfg: a configuration with a ``procedure:`` section.
        plan: the planner of one arc; ``None`` is
            :func:`pipeweld.planning.planner.plan_weld_path`.

    Raises:
        ConfigError: naming ``procedure`` when there is none, or an arc's ramps too long.
        ArcInfeasible: when an arc cannot be planned; its reason names the pass and half.
    """
    proc = cfg.procedure
    if proc is None:
        raise ConfigError("procedure", None, "a procedure: section (a multi-pass weld)")
    plan = plan_weld_path if plan is None else plan
    plans = []
    for index, arc in enumerate(pass_paths(cfg)):
        law = arc_time_law(arc, proc, cfg.weld.ramp_time)
        seam = seam_of_arc(cfg, arc)
        try:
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
