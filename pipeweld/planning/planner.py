"""Weld-path planner: the full seam with redundancy resolution and collision avoidance.

The arm has five revolute joints for three task coordinates, so two are free.
The planner resolves them in three steps (the paper's Sec. 4.1 "sub functions"
made explicit):

1. **Search** (:mod:`pipeweld.planning.ladder`): dynamic programming over a periodic grid
   (``grid_step``) of the absolute angles of links 2 and 3 at rungs spaced
   ``grid_step`` along the seam, joints 4..6 in closed form, every node checked
   for reach, elbow singularity, clearance from the pipe, the floor and the
   plinth column, and the winding of the chain about the pipe. The arm ends
   wound once more about the pipe than it started: its winding angle is
   ``phi - pi + 2 pi k`` with k fixed (the k needing the least wrap is tried
   first). Both elbow branches are searched when ``elbow`` is 'auto'; a branch
   never switches. Then a second search on a 4x finer grid within a window
   about that path resolves the joint rates.
2. **Smoothing** (:mod:`pipeweld.planning.smoothing`): cubic (C2) B-splines
   Theta2(phi), Theta3(phi) fitted to the search path, refined if needed by
   sparse least squares under hinge barriers (clearances, joint rate,
   singularity) with stiffening continuation.
3. **Checks** (:mod:`pipeweld.planning.path_checks`) on a grid ten times finer
   than ``sample_spacing``: tip and tool errors by forward kinematics, every
   clearance, the winding, joint limits and the joint rate. A path that fails
   is not returned: the next branch is tried, else
   :class:`~pipeweld.exceptions.InfeasiblePath` is raised with the reason and
   the seam angle.

Geometric impossibilities (joint 2 in the pipe, out of reach, link 6 through
the column, the wrist circle below the floor) are reported before any search.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config import Config
from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.ik import ELBOW_SIGN
from pipeweld.geometry.seam import Seam, seam_angles, seam_from_config
from pipeweld.planning.ladder import LadderPath, LadderSettings, refine_ladder, search_ladder
from pipeweld.planning.path_checks import PathCheck, check_geometry, check_joint_path
from pipeweld.planning.smoothing import (
    JointPath,
    RefineSettings,
    fit_free_angles,
    refine_free_angles,
)

Array = NDArray[np.float64]

#: Path-check grid: this many samples per planner sample spacing.
FINE_FACTOR = 10


@dataclass(frozen=True)
class WeldPath:
    """A planned, verified weld path.

    Attributes:
        phi: (M,) planner samples of the seam angle [rad], spaced by at most
            ``planner.sample_spacing``, in weld order.
        q: (M, 6) joint coordinates there (q1 [m], q2..q6 [rad]).
        clearance: (M,) smallest distance of links 2..5 to the pipe surface [m].
        pipe_clearance: (M, 4) distance of each of links 2..5 to the pipe [m].
        floor_clearance: (M,) height of the lowest joint above the floor [m].
        plinth_clearance: (M,) smallest distance of links 3..6 to the column [m]
            (+inf when the column is not an obstacle).
        branch: elbow branch of joints 4..6, 'up' or 'down'.
        winding: k, the chain's winding angle about the pipe is phi - pi + 2 pi k.
        max_tip_error: largest FK tip position error on the verification grid [m].
        max_tool_angle_error: largest FK tool-direction error there [rad].
        max_joint_rate: largest |dq/dphi| of joints 2..6 on the verification grid.
        min_fine_clearance: smallest pipe clearance on the verification grid [m].
        feasible: True (an infeasible path raises instead).
        joint_path: the smooth joint path q(phi).
    """

    phi: Array
    q: Array
    clearance: Array
    pipe_clearance: Array
    floor_clearance: Array
    plinth_clearance: Array
    branch: str
    winding: int
    max_tip_error: float
    max_tool_angle_error: float
    max_joint_rate: float
    min_fine_clearance: float
    feasible: bool
    joint_path: JointPath


def _winding_candidates(seam: Seam) -> list[int]:
    """Winding numbers k ordered by how little the arm must wrap (|winding| smallest first)."""
    j2 = seam.joint2_in_world - seam.centre_in_world
    j2_angle = math.atan2(j2[1], j2[0])
    mid = 0.5 * (seam.phi_start + seam.phi_end) - j2_angle
    k0 = -mid / (2.0 * math.pi)
    base = math.floor(k0)
    return sorted({base, base + 1}, key=lambda k: (round(abs(k - k0), 9), k))


def _ladder_settings(cfg: Config, sigma: float, winding: int) -> LadderSettings:
    pl = cfg.planner
    n = max(12, int(round(2.0 * math.pi / pl.grid_step)))
    return LadderSettings(
        grid_count=n,
        reach=2,
        sigma=sigma,
        winding=winding,
        clearance_margin=pl.clearance_margin,
        floor_margin=pl.floor_margin,
        plinth_margin=pl.plinth_margin if cfg.construction.column_in_plane else None,
        clearance_target=max(pl.clearance_target, pl.clearance_margin),
        min_elbow_sine=pl.min_elbow_sine,
        max_step=3.0 * pl.max_joint_rate * (2.0 * math.pi / n),
        soft_step=0.8 * pl.max_joint_rate * (2.0 * math.pi / n),
        step_weight=10.0,
        clearance_weight=10.0,
    )


def _progress(exc: InfeasiblePath, seam: Seam) -> float:
    """How far along the seam [rad] a failed search got (-1 when it gives no angle)."""
    return -1.0 if exc.phi is None else abs(exc.phi - seam.phi_start)


def _search(cfg: Config, seam: Seam) -> Iterator[tuple[LadderPath, float, int]]:
    """Run the ladder search on each allowed branch and winding, lazily.

    Yields:
        Coarse paths as (path, elbow sign, winding k): windings that need less
        wrap first, and within a winding the cheapest branch first. The next
        winding is searched only when the caller asks for more.

    Raises:
        InfeasiblePath: when no branch and winding has a path (the failure that
            got farthest along the seam), after the last yield.
    """
    pl = cfg.planner
    n = max(12, int(round(2.0 * math.pi / pl.grid_step)))
    rungs = seam_angles(seam, 2.0 * math.pi / n)
    branches = ["down", "up"] if pl.elbow == "auto" else [pl.elbow]
    failure: InfeasiblePath | None = None
    any_found = False
    for k in _winding_candidates(seam):
        found: list[tuple[LadderPath, float, int]] = []
        for name in branches:
            sigma = ELBOW_SIGN[name]
            try:
                path = search_ladder(
                    seam, rungs, cfg.robot.lengths, cfg.pipe.radius, _ladder_settings(cfg, sigma, k)
                )
            except InfeasiblePath as exc:
                if failure is None or _progress(exc, seam) > _progress(failure, seam):
                    failure = exc
                continue
            found.append((path, sigma, k))
        any_found = any_found or bool(found)
        yield from sorted(found, key=lambda item: item[0].cost)
    if not any_found:
        raise failure if failure is not None else InfeasiblePath("no ladder search ran")


def _smooth(
    cfg: Config, seam: Seam, coarse: LadderPath, sigma: float, winding: int, fine: Array
) -> tuple[JointPath, PathCheck]:
    """Refine the coarse path, fit and refine its splines until it passes the check on ``fine``.

    Returns the passing path and its check, else the last path tried and its failed check.
    """
    pl = cfg.planner
    ladder = refine_ladder(
        seam, coarse, cfg.robot.lengths, cfg.pipe.radius, _ladder_settings(cfg, sigma, winding)
    )
    spline = fit_free_angles(ladder.phi, ladder.link_angles[:, :2], pl.knot_spacing)
    # Penalty continuation: each stage starts from the previous spline, with stiffer hinges.
    stages = ((0, 0.0, 0.0), (30, 100.0, 0.1), (40, 300.0, 0.05), (60, 1000.0, 0.02))
    for nfev, stiffness, headroom in stages:
        if nfev:
            settings = _refine_settings(cfg, sigma, winding, stiffness, headroom)
            spline = refine_free_angles(spline, seam, cfg.robot.lengths, settings, nfev)
        path = _joint_path(cfg, seam, ladder, sigma, spline)
        check = check_joint_path(cfg, path, winding, fine)
        if check.failure is None:
            break
    return path, check


# --------------------------------------------------------------------------- smoothing
def _refine_settings(
    cfg: Config, sigma: float, winding: int, stiffness: float, headroom: float = 0.1
) -> RefineSettings:
    pl = cfg.planner
    return RefineSettings(
        sigma=sigma,
        pipe_radius=cfg.pipe.radius,
        column_height=cfg.pipe.centre_height if cfg.construction.column_in_plane else None,
        clearance_target=max(pl.clearance_target, pl.clearance_margin),
        margins=(pl.clearance_margin, pl.floor_margin, pl.plinth_margin),
        max_joint_rate=pl.max_joint_rate,
        min_elbow_sine=pl.min_elbow_sine,
        sample_spacing=2.0 * pl.sample_spacing,
        stiffness=stiffness,
        headroom=headroom,
        winding=winding,
    )


def _joint_path(cfg: Config, seam: Seam, ladder: LadderPath, sigma: float, spline) -> JointPath:
    """Build a JointPath of the free-angle spline whose Theta4, Theta5 unwrap continuously."""
    column_height = cfg.pipe.centre_height if cfg.construction.column_in_plane else None

    def path(reference_phi: Array, reference_theta45: Array) -> JointPath:
        return JointPath(
            phi_start=seam.phi_start,
            phi_end=seam.phi_end,
            q1=cfg.pipe.centre_height,
            sigma=sigma,
            link_lengths=cfg.robot.lengths,
            seam=seam,
            free_angles=spline,
            pipe_radius=cfg.pipe.radius,
            column_height=column_height,
            reference_phi=reference_phi,
            reference_theta45=reference_theta45,
        )

    order = np.argsort(ladder.phi)
    coarse = path(ladder.phi[order], ladder.link_angles[order][:, 2:4])
    fine = seam_angles(seam, cfg.planner.sample_spacing / FINE_FACTOR)
    angles = np.cumsum(coarse.evaluate(fine).q[:, 1:], axis=1)
    theta45 = np.unwrap(angles[:, 2:4], axis=0)
    theta45 += np.round((angles[0, 2:4] - theta45[0]) / (2.0 * np.pi)) * 2.0 * np.pi
    order = np.argsort(fine)
    return path(fine[order], theta45[order])


# --------------------------------------------------------------------------- planner
def plan_weld_path(cfg: Config) -> WeldPath:
    """Plan the whole weld: a smooth, collision-free, verified joint path q(phi).

    Args:
        cfg: the configuration (pipe, weld seam, robot, planner settings).

    Returns:
        The verified path, sampled at ``planner.sample_spacing`` and as a C2 function.

    Raises:
        InfeasiblePath: with the reason and the seam angle where it fails.
    """
    pl = cfg.planner
    seam = seam_from_config(cfg)
    phi = seam_angles(seam, pl.sample_spacing)
    check_geometry(cfg, seam, phi)
    fine = seam_angles(seam, pl.sample_spacing / FINE_FACTOR)
    failure: InfeasiblePath | None = None
    for coarse, sigma, winding in _search(cfg, seam):
        path, check = _smooth(cfg, seam, coarse, sigma, winding, fine)
        if check.failure is None:
            break
        failure = failure or check.failure  # report the cheapest path's failure
    else:
        raise failure if failure is not None else InfeasiblePath("no candidate path to smooth")
    sample = path.evaluate(phi)
    clear = path.clearances(phi)
    return WeldPath(
        phi=phi,
        q=sample.q,
        clearance=clear.pipe_min,
        pipe_clearance=clear.pipe,
        floor_clearance=clear.floor_min,
        plinth_clearance=clear.plinth_min,
        branch="down" if sigma > 0 else "up",
        winding=winding,
        max_tip_error=check.max_tip_error,
        max_tool_angle_error=check.max_tool_angle_error,
        max_joint_rate=check.max_joint_rate,
        min_fine_clearance=check.min_clearance,
        feasible=True,
        joint_path=path,
    )
