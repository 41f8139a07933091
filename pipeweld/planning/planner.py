"""Weld-path planner: the seam, or any arc, with redundancy resolution and collision avoidance.

The arm has five revolute joints for three task coordinates, so two are free.
The planner resolves them in three steps (the paper's Sec. 4.1 "sub functions"
made explicit):

1. **Search** (:mod:`pipeweld.planning.ladder`): dynamic programming over a periodic grid
   (``grid_step``) of the absolute angles of links 2 and 3 at rungs spaced
   ``grid_step`` along the seam, joints 4..6 in closed form, every node checked
   for reach, elbow singularity, clearance from the pipe, the floor and the
   plinth column, and the winding of the chain about the pipe. The arm ends
   wound about the pipe by the arc's span more than it started (once more for a whole
   turn): its winding angle is ``phi - pi + 2 pi k`` with k fixed (the k needing the
   least wrap is tried first). Both elbow branches are searched when ``elbow`` is 'auto'; a branch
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

Nothing here assumes a closed turn: an arc (:func:`pipeweld.geometry.seam.arc_seam`, a
pass's half or whole path) of any span and tip radius is planned the same way, its
efforts at ``weld.travel_speed`` along its own radius.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.dynamics.planar_effort import effort_weights, planar_arm, weighted_peak
from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.seam import Seam, seam_angles, seam_from_config
from pipeweld.planning.ladder import LadderPath
from pipeweld.planning.path_checks import PathCheck, check_geometry, check_joint_path
from pipeweld.planning.requirements.pipe_clearance import PipeClearance
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.planning.search import Candidate, Ladder, build_ladder, search_paths
from pipeweld.planning.smoothing import (
    JointPath,
    RefineSettings,
    fit_free_angles,
    refine_free_angles,
    violated_coefficients,
)

Array = NDArray[np.float64]

#: Path-check grid: this many samples per planner sample spacing.
FINE_FACTOR = 10
#: The smooth path may exceed the grid path's peak effort by this fraction at most before
#: the refinement's effort hinge acts (it acts from ``1 + EFFORT_HEADROOM / 2``).
EFFORT_HEADROOM = 0.03
#: Seam-angle spacing of the refinement's penalty samples, at least [rad]: the path check
#: on the fine grid then guards between them.
REFINE_SPACING = math.radians(2.0)


@dataclass(frozen=True)
class WeldPath:
    """A planned, verified weld path.

    Attributes:
        phi: (M,) planner samples of the seam angle [rad], spaced by at most
            ``planner.sample_spacing``, in weld order.
        q: (M, 6) joint coordinates there (q1 [m], q2..q6 [rad]).
        clearance: (M,) smallest surface distance of links 2..5 to the pipe [m].
        pipe_clearance: (M, 4) surface distance of each of links 2..5 to the pipe [m].
        floor_clearance: (M,) height of the arm's lowest point above the floor [m].
        plinth_clearance: (M,) smallest surface distance of a body to the column [m]
            (+inf when the column shares no plane with the arm).
        pair_slack: (M,) smallest distance less margin of the in-plane body pairs [m]
            (+inf when there are none).
        efforts: (M, 5) efforts of joints 2..6 at the weld's steady speed [N m].
        peak_effort: (5,) largest |effort| of joints 2..6 over the path [N m].
        weighted_peak: largest weighted effort over the path, the objective [N m].
        grid_peaks: the grid path's peak of each objective level (the search's bottleneck
            values: |tau2|, then the weighted effort, for the torque objective) [N m].
        branch: elbow branch of joints 4..6, 'up' or 'down'.
        winding: k, the chain's winding angle about the pipe is phi - pi + 2 pi k.
        max_tip_error: largest FK tip position error on the verification grid [m].
        max_tool_angle_error: largest FK tool-direction error there [rad].
        max_joint_rate: largest |dq/dphi| of joints 2..6 on the verification grid.
        min_fine_clearance: smallest pipe clearance on the verification grid [m].
        feasible: True (an infeasible path raises instead).
        joint_path: the smooth joint path q(phi).
        ladder: the coarse ladder the search used (for the torque bounds); None for a path
            that did not come from this search. Its nodes are evaluated where they may be
            feasible (``build_ladder(..., complete=False)``): the feasible nodes, their
            efforts and winding are exact; elsewhere only reach and the singularity are.
    """

    phi: Array
    q: Array
    clearance: Array
    pipe_clearance: Array
    floor_clearance: Array
    plinth_clearance: Array
    pair_slack: Array
    efforts: Array
    peak_effort: Array
    weighted_peak: float
    grid_peaks: tuple[float, ...]
    branch: str
    winding: int
    max_tip_error: float
    max_tool_angle_error: float
    max_joint_rate: float
    min_fine_clearance: float
    feasible: bool
    joint_path: JointPath
    ladder: Ladder | None


def seam_rate(cfg: Config, seam: Seam | None = None) -> float:
    """The weld's steady seam-angle rate, travel speed / the tip's radius [rad/s].

    Args:
        cfg: the configuration (``weld.travel_speed``).
        seam: the arc planned; None: the configured seam (radius ``cfg.seam_radius``).
    """
    radius = cfg.seam_radius if seam is None else seam.radius
    return cfg.weld.travel_speed / radius


def _refine_settings(
    cfg: Config, seam: Seam, sigma: float, winding: int, caps: tuple[tuple[Array, float], ...],
    stiffness: float, headroom: float,
) -> RefineSettings:  # fmt: skip
    pl = cfg.planner
    reqs = requirement_set(cfg)
    clearance = pl.objective == "clearance"
    return RefineSettings(
        sigma=sigma,
        requirements=reqs,
        column_height=cfg.pipe.centre_height,
        clearance_target=reqs.of(PipeClearance).soft_target if clearance else None,
        sample_spacing=max(2.0 * pl.sample_spacing, REFINE_SPACING),
        arm=planar_arm(cfg),
        effort_caps=caps,
        seam_rate=seam_rate(cfg, seam),
        stiffness=stiffness,
        headroom=headroom,
        winding=winding,
    )


def _joint_path(cfg: Config, seam: Seam, ladder: LadderPath, sigma: float, spline) -> JointPath:
    """Build a JointPath of the free-angle spline whose Theta4, Theta5 unwrap continuously."""
    obstacles = requirement_set(cfg).obstacles

    def path(reference_phi: Array, reference_theta45: Array) -> JointPath:
        return JointPath(
            phi_start=seam.phi_start,
            phi_end=seam.phi_end,
            q1=cfg.pipe.centre_height,
            sigma=sigma,
            link_lengths=cfg.robot.lengths,
            seam=seam,
            free_angles=spline,
            reference_phi=reference_phi,
            reference_theta45=reference_theta45,
            obstacles=obstacles,
        )

    order = np.argsort(ladder.phi)
    coarse = path(ladder.phi[order], ladder.link_angles[order][:, 2:4])
    # The reference only has to keep Theta4, Theta5 within half a turn: the samples do.
    fine = seam_angles(seam, cfg.planner.sample_spacing)
    angles = np.cumsum(coarse.evaluate(fine).q[:, 1:], axis=1)
    theta45 = np.unwrap(angles[:, 2:4], axis=0)
    theta45 += np.round((angles[0, 2:4] - theta45[0]) / (2.0 * np.pi)) * 2.0 * np.pi
    order = np.argsort(fine)
    return path(fine[order], theta45[order])


def _smooth(
    cfg: Config, seam: Seam, ladder: Ladder, grid: LadderPath, cand: Candidate, fine: Array
) -> tuple[JointPath, PathCheck]:
    """Fit splines to the grid path, refined until the path passes its check on ``fine``.

    The path must also keep the grid path's peak efforts (within :data:`EFFORT_HEADROOM`).
    Returns the passing path and its check, else the last path tried and its failed check.
    """
    pl = cfg.planner
    sigma = ladder.branches[cand.branch].sigma
    spline = fit_free_angles(grid.phi, grid.link_angles[:, :2], pl.knot_spacing)
    levels = ladder.levels
    caps = tuple(
        (w, peak * (1.0 + 0.5 * EFFORT_HEADROOM))
        for w, peak in zip(levels, grid.peaks, strict=True)
    )
    arm, rate = planar_arm(cfg), seam_rate(cfg, seam)
    limit_factor = (1.0 + EFFORT_HEADROOM) / (1.0 + 0.5 * EFFORT_HEADROOM)  # cap -> limit
    check_phi = seam_angles(seam, 2.0 * pl.sample_spacing)
    # Penalty continuation: each stage starts from the previous spline, with stiffer hinges.
    stages = ((0, 0.0, 0.0), (15, 100.0, 0.1), (40, 300.0, 0.05), (60, 1000.0, 0.02))
    local = True  # the first refinement moves only the coefficients near the violations
    for stage, (nfev, stiffness, headroom) in enumerate(stages):
        if nfev:
            settings = _refine_settings(cfg, seam, sigma, cand.winding, caps, stiffness, headroom)
            free = None
            if local:  # where the check's own limits are broken: no headroom, the effort limit
                limits = dataclasses.replace(
                    settings, headroom=0.0,
                    effort_caps=tuple((w, c * limit_factor) for w, c in caps),
                )  # fmt: skip
                free = violated_coefficients(spline, seam, cfg.robot.lengths, limits)
                local = False
                if not free.any():
                    free = None
            spline = refine_free_angles(spline, seam, cfg.robot.lengths, settings, nfev, free)
        path = _joint_path(cfg, seam, grid, sigma, spline)
        tau = path.efforts(check_phi, arm, rate)
        heavy = any(
            weighted_peak(tau, w).max() > peak * (1.0 + EFFORT_HEADROOM)
            for w, peak in zip(levels, grid.peaks, strict=True)
        )
        if stage < len(stages) - 1 and (heavy or _fails_on(cfg, path, cand.winding, fine)):
            continue  # this stage's path cannot pass: the next stage refines it
        check = check_joint_path(cfg, path, cand.winding, fine)
        if check.failure is None and not heavy:
            break
    return path, check


def _fails_on(cfg: Config, path: JointPath, winding: int, fine: Array) -> bool:
    """True when the path fails its check on the subset ``fine[::FINE_FACTOR]``.

    Then it fails the check on ``fine`` too (up to rounding): the pointwise checks see a
    subset of its samples, and a joint's rate over several samples is the mean of its rates
    between them (so at most their largest). A tenth of the work for a stage that fails.
    """
    return check_joint_path(cfg, path, winding, fine[::FINE_FACTOR]).failure is not None


# --------------------------------------------------------------------------- planner
def plan_weld_path(
    cfg: Config, seam: Seam | None = None, start_near: Array | None = None,
    end_near: Array | None = None,
) -> WeldPath:
    """Plan the whole weld, or one arc: a smooth, collision-free, verified joint path q(phi).

    With ``planner.objective: torque`` (the default) the path has the least peak
    weighted joint effort the search grid allows (within a few per cent, the cost
    of smoothing); with ``clearance`` it keeps away from the obstacles.

    Args:
        cfg: the configuration (pipe, weld seam, robot, construction, planner settings).
        seam: the arc to plan (:func:`pipeweld.geometry.seam.arc_seam`: any span, shorter
            than a turn included, at any tip radius); None: the configured seam
            (:func:`pipeweld.geometry.seam.seam_from_config`). The efforts are at
            ``weld.travel_speed`` along the arc's own radius.
        start_near: (6,) a pose q1..q6 [m, rad] the path must start near: the search's first
            rung has links 2..5 each within :data:`pipeweld.planning.search.NEAR_SPREAD` of
            this pose's,
            modulo whole turns (e.g. where the arm is before the arc); None: any start.
        end_near: (6,) a pose the path must end near, as ``start_near`` (the search's
            last rung; the smoothing may move the end from it); None: any end.

    Returns:
        The verified path, sampled at ``planner.sample_spacing`` and as a C2 function.

    Raises:
        InfeasiblePath: with the reason and the seam angle where it fails.
    """
    pl = cfg.planner
    seam = seam_from_config(cfg) if seam is None else seam
    phi = seam_angles(seam, pl.sample_spacing)
    check_geometry(cfg, seam, phi)
    fine = seam_angles(seam, pl.sample_spacing / FINE_FACTOR)
    near = [None if q is None else np.cumsum(np.asarray(q, float)[1:5])
            for q in (start_near, end_near)]
    # the search needs the feasible nodes only
    ladder = build_ladder(cfg, seam, complete=False, start_near=near[0], end_near=near[1])
    failure: InfeasiblePath | None = None
    for grid, cand in search_paths(cfg, seam, ladder):
        sigma = ladder.branches[cand.branch].sigma
        path, check = _smooth(cfg, seam, ladder, grid, cand, fine)
        if check.failure is None:
            break
        failure = failure or check.failure  # report the best candidate's failure
    else:
        raise failure if failure is not None else InfeasiblePath("no candidate path to smooth")
    sample = path.evaluate(phi)
    clear = path.clearances(phi)
    efforts = path.efforts(phi, planar_arm(cfg), seam_rate(cfg, seam))
    return WeldPath(
        phi=phi,
        q=sample.q,
        clearance=clear.pipe_min,
        pipe_clearance=clear.pipe,
        floor_clearance=clear.floor_min,
        plinth_clearance=clear.plinth_min,
        pair_slack=clear.pair_slack_min,
        efforts=efforts,
        peak_effort=np.abs(efforts).max(axis=0),
        weighted_peak=float(weighted_peak(efforts, effort_weights(cfg)).max()),
        grid_peaks=grid.peaks,
        branch="down" if sigma > 0 else "up",
        winding=cand.winding,
        max_tip_error=check.max_tip_error,
        max_tool_angle_error=check.max_tool_angle_error,
        max_joint_rate=check.max_joint_rate,
        min_fine_clearance=check.min_clearance,
        feasible=True,
        joint_path=path,
        ladder=ladder,
    )
