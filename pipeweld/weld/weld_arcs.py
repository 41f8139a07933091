"""The weld job's arcs: the single weld's one, or every pass of a procedure.

:func:`single_arc` is the paper's weld: the configured seam at ``weld.travel_speed``.
:func:`procedure_arcs` plans every arc of the ``procedure:`` section
(:func:`pipeweld.procedure.arc_plans.plan_arcs`) and times each at its sector speeds.
Each arc's trajectory is measured against its own seam (its pass's radius), from t = 0;
:func:`pipeweld.motion.timed_arcs.join_arcs` lists them back to back.
:func:`verify_arcs` simulates each arc through the forward dynamics, and
:func:`pass_columns` gives trajectory.csv's integer ``pass`` and ``sector`` columns.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.motion.time_law import SeamTimeLaw
from pipeweld.motion.timed_arcs import TimedArc
from pipeweld.motion.trajectory import joint_trajectory, weld_trajectory
from pipeweld.planning.planner import WeldPath
from pipeweld.planning.torque_bound import TorqueBound, torque_bound
from pipeweld.procedure.arc_plans import ArcPlan, plan_arcs, sample_sectors
from pipeweld.procedure.wps_table import first_sector_numbers
from pipeweld.robot.model import RobotModel
from pipeweld.simulation.verification import VerificationRun, run_verification
from pipeweld.weld.stages import Stages

Array = NDArray[np.float64]


def single_arc(
    run: Stages, cfg: Config, plan: Callable[[Config], WeldPath], law: SeamTimeLaw, t: Array,
    robot: RobotModel,
) -> tuple[TimedArc, TorqueBound | None]:
    """The configured weld planned, timed at ``t`` [s] and its dynamics (stages as before).

    Returns:
        The arc and the least-effort bound of its path (None for a stand-in ``plan``).
    """
    path = run.long_stage("plan weld path", plan, cfg)
    bound = None
    if path.ladder is not None:  # a path from pipeweld's search (not a stand-in)
        bound = run.stage("torque bound", torque_bound, path.ladder)
    joints = run.stage("joint trajectory", joint_trajectory, path.joint_path, law, t)
    traj = run.stage("dynamics", weld_trajectory, joints, robot.model, cfg)
    return TimedArc(path=path, law=law, joints=joints, trajectory=traj), bound


def _timed(plan: ArcPlan, robot: RobotModel, cfg: Config) -> TimedArc:
    law = plan.law
    joints = joint_trajectory(plan.path.joint_path, law, law.sample_times(cfg.weld.dt))
    traj = weld_trajectory(joints, robot.model, cfg, plan.seam)
    return TimedArc(path=plan.path, law=law, joints=joints, trajectory=traj)


def procedure_arcs(
    run: Stages, cfg: Config, robot: RobotModel,
    plan: Callable[[Config], WeldPath] | None = None,
) -> tuple[tuple[ArcPlan, ...], tuple[TimedArc, ...]]:
    """Every arc of ``cfg``'s procedure planned, timed and with its dynamics.

    Args:
        run: runs and times the stages ("plan passes", "pass trajectories").
        cfg: a configuration with a ``procedure:`` section.
        robot: the robot model.
        plan: a stand-in planner ``cfg -> WeldPath`` used for every arc (tests);
            ``None`` plans each arc's own seam.

    Raises:
        InfeasiblePath: when an arc cannot be planned (its reason names the pass).
    """
    arc_plan = None if plan is None else (lambda c, _seam: plan(c))
    plans = run.long_stage("plan passes", plan_arcs, cfg, arc_plan)
    arcs = run.stage("pass trajectories", lambda: tuple(_timed(p, robot, cfg) for p in plans))
    return plans, arcs


def verify_arcs(
    cfg: Config, model: RobotModel, arcs: Sequence[TimedArc], plans: Sequence[ArcPlan]
) -> tuple[VerificationRun, ...]:
    """Each arc simulated (``cfg.verify``) and measured against its own seam."""
    if not plans:
        return (run_verification(cfg, model, arcs[0].path.joint_path, arcs[0].law),)
    return tuple(run_verification(cfg, model, a.path.joint_path, a.law, p.seam)
                 for a, p in zip(arcs, plans, strict=True))


def worst_run(runs: Sequence[VerificationRun]) -> VerificationRun:
    """The run of the largest closed-loop peak standoff error (the first of equals)."""
    return max(runs, key=lambda r: r.closed_loop.peak_standoff_error)


def pass_columns(
    plans: Sequence[ArcPlan], arcs: Sequence[TimedArc]
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """(N,) trajectory.csv's ``pass`` and ``sector`` of every joined sample.

    Numbered as procedure.csv's rows: pass k of ``procedure.passes`` is k + 1, and a
    pass's sectors count from 1 through both halves of a double-up pass.
    """
    firsts = first_sector_numbers([p.arc for p in plans])
    passes = [np.full(a.trajectory.t.size, p.arc.pass_index + 1, dtype=np.int64)
              for p, a in zip(plans, arcs, strict=True)]
    sectors = [sample_sectors(p.arc, a.trajectory.phi) + first
               for p, a, first in zip(plans, arcs, firsts, strict=True)]
    return np.concatenate(passes), np.concatenate(sectors)
