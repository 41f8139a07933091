"""Checks of a weld path: geometric impossibilities before a search, and a path's check.

:func:`check_geometry` rejects seams no search can follow (joint 2 in the pipe,
out of reach, link 6 through the plinth column, the wrist circle below the
floor, the last two where the arc passes: a whole turn, or a shorter arc's
nearest point), with the margins of the weld's requirements. :func:`check_joint_path` checks a
smooth joint path on a fine grid against every requirement of the weld
(:mod:`pipeweld.planning.requirements`), by forward kinematics: tip and tool
errors, the elbow singularity, every clearance, the winding about the pipe,
joint limits and the joint rate along the seam, in the set's order. The planner never
returns a path that fails it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.clearance import chain_clearance, chain_winding
from pipeweld.geometry.kinematics import forward_kinematics, wrap_angle
from pipeweld.geometry.seam import Seam, seam_points
from pipeweld.planning.pose_free import PoseFreeLimits, joint2_gap
from pipeweld.planning.requirements import column_clearance
from pipeweld.planning.requirements.requirement import PathSample
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.planning.smoothing import JointPath

Array = NDArray[np.float64]


# --------------------------------------------------------------------------- pre-checks
def check_geometry(cfg: Config, seam: Seam, phi: Array) -> None:
    """Raise InfeasiblePath for impossibilities that no search can overcome.

    The conditions and their thresholds are :mod:`pipeweld.planning.pose_free`'s.

    Raises:
        InfeasiblePath: joint 2 in the pipe, out of reach, link 6 through the
            plinth column, or the wrist circle below the floor margin.
    """
    limits = PoseFreeLimits.of(cfg)
    if joint2_gap(cfg, seam) < limits.pipe_gap:
        raise InfeasiblePath(
            "joint 2 (top of the plinth) is inside the pipe or within the clearance margin of it",
            phi=float(phi[0]),
            value=cfg.pipe.distance,
            valid=f"pipe.distance >= {cfg.pipe.radius + limits.pipe_gap:.4g} m",
        )
    _check_reach(seam, phi, limits)
    if limits.column_x is not None:
        # Joint 6's least x: where the tip faces the plinth (phi = pi modulo 2 pi) when the
        # arc passes there (a whole turn always does), else at the arc's nearer end.
        at, x6 = _lowest_on_arc(seam, math.pi, math.cos)
        back = seam.wrist_radius if at is None else -seam.wrist_radius * x6
        if cfg.pipe.distance - back < limits.column_x:
            raise InfeasiblePath(
                "link 6 sweeps through the plinth column when the tip faces the plinth "
                f"(pipe.distance must exceed R + standoff + L6 + {column_clearance.FIELD} + "
                "robot.width, "
                "or set construction.column: behind for a stacked arm)",
                phi=_arc_angle(seam, math.pi) if at is None else at,
                value=cfg.pipe.distance,
                valid=f"pipe.distance >= {back + limits.column_x:.4g} m",
            )
    # Joint 6's least height: with the tip under the pipe (phi = 3 pi / 2 modulo 2 pi) when
    # the arc passes there, else at the arc's lower end.
    at, z6 = _lowest_on_arc(seam, 1.5 * math.pi, math.sin)
    drop = seam.wrist_radius if at is None else -seam.wrist_radius * z6
    low = cfg.pipe.centre_height - drop - 0.5 * cfg.robot.width
    if cfg.pipe.centre_height - drop < limits.floor_z:
        raise InfeasiblePath(
            "joint 6 goes below the floor margin when the tip is under the pipe",
            phi=_arc_angle(seam, 1.5 * math.pi) if at is None else at,
            value=float(low),
            valid=f"pipe.centre_height >= {drop + limits.floor_z:.4g} m",
        )


def _arc_angle(seam: Seam, angle: float) -> float:
    """The first seam angle ``angle`` + 2 pi k [rad] at or above the arc's lower end."""
    k = math.ceil((min(seam.phi_start, seam.phi_end) - angle) / (2.0 * math.pi))
    return angle + 2.0 * math.pi * k


def _lowest_on_arc(
    seam: Seam, angle: float, coordinate: Callable[[float], float]
) -> tuple[float | None, float]:
    """Where on the arc ``coordinate`` (cos or sin of phi) is least, and its value.

    Args:
        seam: the arc.
        angle: the seam angle [rad] where ``coordinate`` is -1 (pi for cos, 3 pi / 2 for sin).
        coordinate: cos or sin of a seam angle.

    Returns:
        (None, -1.0) when the arc passes ``angle`` + 2 pi k; else the arc's end
        [rad] with the smaller coordinate, and that coordinate.
    """
    if _arc_angle(seam, angle) <= max(seam.phi_start, seam.phi_end):
        return None, -1.0
    end = min((seam.phi_start, seam.phi_end), key=coordinate)
    return end, coordinate(end)


def _check_reach(seam: Seam, phi: Array, limits: PoseFreeLimits) -> None:
    """Raise InfeasiblePath where joint 6 is out of reach of links 2..5, or too near."""
    p6 = seam_points(seam, phi).joint6_position_in_world
    dist = np.hypot(*(p6 - seam.joint2_in_world).T)
    far = dist > limits.reach
    if far.any():
        i = int(np.argmax(far))
        raise InfeasiblePath(
            "out of reach: joint 6 is farther from joint 2 than L2+L3+L4+L5",
            phi=float(phi[i]),
            value=float(dist[i]),
            valid=f"<= {limits.reach:.4g} m "
            f"(pipe.distance <= {limits.reach - seam.wrist_radius:.4g} m)",
        )
    near = dist < limits.fold
    if near.any():
        i = int(np.argmax(near))
        raise InfeasiblePath(
            "too close: joint 6 is nearer joint 2 than links 2..5 can fold",
            phi=float(phi[i]),
            value=float(dist[i]),
            valid=f">= {limits.fold:.4g} m",
        )


# --------------------------------------------------------------------------- path check
@dataclass(frozen=True)
class PathCheck:
    """Result of checking a joint path on a fine grid.

    Attributes:
        failure: None when every check passes, else the first failure.
        max_tip_error: largest tip position error by FK [m].
        max_tool_angle_error: largest tool-direction error by FK [rad].
        max_joint_rate: largest |dq/dphi| of joints 2..6 (finite steps on the grid).
        min_clearance: smallest pipe clearance of links 2..5 [m].
    """

    failure: InfeasiblePath | None
    max_tip_error: float
    max_tool_angle_error: float
    max_joint_rate: float
    min_clearance: float


def check_joint_path(cfg: Config, path: JointPath, winding: int, phi: Array) -> PathCheck:
    """Check a joint path at seam angles ``phi`` against every requirement of the weld.

    The first failure in the requirement set's order, at its first failing sample, is the
    check's failure.
    """
    seam = path.seam
    sample = path.evaluate(phi)
    q = sample.q
    # One evaluation and one forward kinematics for every measure (JointPath.clearances
    # and .winding would each evaluate the path again, to the same numbers).
    pose = forward_kinematics(q, cfg.robot.lengths)
    target = seam_points(seam, phi)
    tip_err = np.hypot(*(pose.tip_position_in_world - target.tip_position_in_world).T)
    tool_err = np.abs(wrap_angle(pose.tool_angle - target.tool_angle))
    same = tuple(path.link_lengths) == tuple(cfg.robot.lengths)
    joints = (pose if same else forward_kinematics(q, path.link_lengths)).joint_positions_in_world
    clear = chain_clearance(joints, path.obstacles, path.q1)
    wind = chain_winding(joints, seam.centre_in_world)
    j2 = seam.joint2_in_world - seam.centre_in_world
    expected = phi - math.atan2(j2[1], j2[0]) + 2.0 * math.pi * winding
    rate = np.abs(np.diff(q[:, 1:], axis=0)) / np.abs(np.diff(phi))[:, None]
    rate_max = rate.max(axis=1)
    checked = PathSample(q, tip_err, tool_err, sample.elbow_sine, clear, wind - expected,
                         np.append(rate_max, 0.0))
    failure = None
    for check in requirement_set(cfg).path_checks(checked):
        if not check.ok.all():
            i = int(np.argmin(check.ok))
            failure = InfeasiblePath(check.reason, phi=float(phi[i]), value=float(check.value[i]),
                                     valid=check.valid)
            break
    return PathCheck(
        failure=failure,
        max_tip_error=float(tip_err.max()),
        max_tool_angle_error=float(tool_err.max()),
        max_joint_rate=float(rate_max.max()),
        min_clearance=float(clear.pipe_min.min()),
    )
