"""The plan job (``pipeweld plan``): the weld path alone, as path.csv and poses.png.

:func:`run_plan` plans the path and draws its poses; :data:`PLAN_OUTPUTS` is the
output folder, which :func:`pipeweld.weld.output_folder.write_output_folder` writes.
:func:`weld_motion` is the planned weld's joint motion at ``weld.dt`` (what
``pipeweld animate`` plays without ``--from``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.motion.time_law import time_law_from_config
from pipeweld.motion.trajectory import joint_trajectory
from pipeweld.outputs.text_formats import csv_text
from pipeweld.planning.planner import WeldPath, plan_weld_path
from pipeweld.plots.rendering import figure_bytes
from pipeweld.plots.workcell import poses_figure
from pipeweld.weld.manifest import Manifest, OutputFile
from pipeweld.weld.stages import Stages, quiet_stages

Array = NDArray[np.float64]

#: Columns of path.csv: the seam angle [rad], the joints (q1 [m], q2..q6 [rad]) and the
#: clearance of links 2..5 to the pipe [m], at the planner's sample spacing.
PATH_COLUMNS = ("phi", *(f"q{i}" for i in range(1, 7)), "clearance")


@dataclass(frozen=True)
class PlanResult:
    """The planned path and the contents of the plan's output folder.

    Attributes:
        cfg: the configuration.
        path: the planner's path.
        path_csv: path.csv's text.
        poses_png: poses.png, the arm drawn at ``poses`` seam angles.
    """

    cfg: Config
    path: WeldPath
    path_csv: str
    poses_png: bytes


#: The plan job's output folder.
PLAN_OUTPUTS: Manifest[PlanResult] = Manifest((
    OutputFile("path.csv", "phi, q1..q6, clearance at the planner's sample spacing",
               lambda r: r.path_csv),
    OutputFile("poses.png", "the arm at evenly spaced seam angles", lambda r: r.poses_png),
))


def path_csv(path: WeldPath) -> str:
    """path.csv: one row per planner sample, the columns of :data:`PATH_COLUMNS`."""
    columns = [path.phi] + [path.q[:, i] for i in range(6)] + [path.clearance]
    return csv_text(list(PATH_COLUMNS), columns, "path.csv")


def run_plan(cfg: Config, poses: int, stages: Stages | None = None) -> PlanResult:
    """Plan the weld path of ``cfg`` and draw it at ``poses`` seam angles; no file written.

    Every file's content is made here, so that a NaN stops the job before anything is
    written.

    Raises:
        InfeasiblePath: when the planner cannot follow the seam.
    """
    run = quiet_stages(stages)
    path = run.stage("plan weld path", plan_weld_path, cfg)
    table = path_csv(path)
    fig = run.stage("poses.png", poses_figure, cfg, path.phi, path.q, poses)
    return PlanResult(cfg, path, table, figure_bytes(fig, "png"))


def summary_line(path: WeldPath) -> str:
    """What the job says it found: the elbow, winding, samples and the path's checks."""
    return (f"[pipeweld] feasible: elbow {path.branch}, winding {path.winding}, "
            f"{len(path.phi)} samples, min clearance {path.min_fine_clearance * 1000.0:.1f} mm, "
            f"max |dq/dphi| {path.max_joint_rate:.3f}, max tip error {path.max_tip_error:.2g} m, "
            f"max tool error {math.degrees(path.max_tool_angle_error):.2g} deg")


def weld_motion(cfg: Config) -> tuple[Array, Array]:
    """The planned weld's sample times [s] and (N, 6) joint positions, every ``weld.dt``."""
    law = time_law_from_config(cfg)
    path = plan_weld_path(cfg)
    joints = joint_trajectory(path.joint_path, law, law.sample_times(cfg.weld.dt))
    return joints.t, joints.q
