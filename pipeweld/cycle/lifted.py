"""The torch lifted off the seam: poses with the tip ``d`` farther out along the radial.

Touch-down, lift-off and the unwind move the torch normal to the seam, off it by up to
``cycle.lift``. A lifted pose keeps the plinth (q1) and the tool direction (radial, in
the weld pose's own turns) and moves the tip to ``seam.radius + d`` from the pipe
centre. Joints 2..6 are redundant (five joints, three task coordinates): the pose is
the Gauss-Newton solution started at the weld pose, each step the least-norm joint
change of the task error (``J^T (J J^T)^-1 e``), so the lifted pose is the one nearest
the weld pose and depends smoothly on the seam angle and on ``d``. All poses are solved
together (vectorised); a fixed number of steps keeps them smooth functions of their inputs.

**Keeping the clearances.** Given the obstacles, the step is the least change in the
metric ``M = I + sum_c w_c g_c g_c^T`` instead (``M^-1 J^T (J M^-1 J^T)^-1 e``), where
``g_c`` is the gradient of clearance c (links 2..5 to the pipe, every point to the
floor, the in-plane pairs, above their margins) and ``w_c`` grows as clearance c nears
its margin at the pose of the step (zero beyond :data:`KEEP_REACH`). The redundancy then moves
the links that are near something along it, not toward it: lifting the torch of a pose
whose link 4 binds the pipe clearance at its margin keeps link 4's clearance (the
least-norm lift takes 14 mm of it for a 30 mm lift on the 5G example's root pass).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.clearance import chain_clearance
from pipeweld.geometry.kinematics import forward_kinematics, task_jacobian, tip_pose
from pipeweld.planning.requirements.floor_clearance import FloorClearance
from pipeweld.planning.requirements.pipe_clearance import PipeClearance
from pipeweld.planning.requirements.requirement_set import requirement_set

Array = NDArray[np.float64]

#: Gauss-Newton steps (quadratic convergence: machine precision after about 5).
NEWTON_STEPS = 12
#: Gauss-Newton steps of a lift that keeps the clearances (its metric varies with q: the
#: convergence is linear: the paper's 1 m park lift needs about 30, 1.6 mm off after 12).
KEEP_NEWTON_STEPS = 60
#: Damping of the Gauss-Newton step (keeps a stretched arm's step finite) [m^2].
DAMPING = 1e-12
#: Largest task error [m, rad] of a solved pose.
POSE_TOLERANCE = 1e-9
#: A clearance within this of its margin on the weld pose is kept by the lift [m].
KEEP_REACH = 0.25
#: Weight of a clearance at its margin in the lift's metric [1/m^2 per (m/rad)^2].
KEEP_WEIGHT = 1.0e4
#: Joint step of the clearances' finite-difference gradient [rad].
GRADIENT_STEP = 1e-7


#: The clearances of poses (N, 6) above their margins, (N, C) [m].
Slack = Callable[[Array], Array]


def clearance_slack(cfg: Config) -> Slack:
    """``cfg``'s clearances above their margins: links 2..5 to the pipe, the floor, pairs."""
    reqs = requirement_set(cfg)
    pipe, floor = reqs.of(PipeClearance).margin, reqs.of(FloorClearance).margin
    lengths = cfg.robot.lengths

    def slack(q: Array) -> Array:
        pts = forward_kinematics(q, lengths).joint_positions_in_world
        c = chain_clearance(pts, reqs.obstacles, q[:, 0])
        return np.concatenate([c.pipe - pipe, c.floor - floor, c.pairs - c.pair_margins],
                              axis=-1)

    return slack


def _gradient(q: Array, slack: Slack) -> tuple[Array, Array]:
    """(N, C) the slacks at q and (N, C, 5) their gradient d slack / d q2..q6 [m/rad]."""
    base = slack(q)
    grad = np.empty(base.shape + (5,))
    for j in range(5):
        moved = q.copy()
        moved[:, 1 + j] += GRADIENT_STEP
        grad[..., j] = (slack(moved) - base) / GRADIENT_STEP
    return base, grad


def lifted_poses(
    q_on_seam: ArrayLike, phi: ArrayLike, lift: ArrayLike, centre: ArrayLike, radius: float,
    link_lengths: ArrayLike, field: str = "cycle.lift", keep: Slack | None = None,
) -> Array:
    """Joint positions with the tip ``lift`` farther from the pipe than on the seam.

    Args:
        q_on_seam: (N, 6) weld poses (tip on the seam circle, tool radial) [m, rad].
        phi: (N,) their seam angles [rad].
        lift: (N,) or scalar radial lift of the tip [m], >= 0.
        centre: (2,) x, z of the pipe centre [m].
        radius: seam radius R + standoff [m].
        link_lengths: L2..L6 [m].
        field: the setting the lift comes from, named when it is out of reach.
        keep: the clearances the lift keeps (the metric above; :func:`clearance_slack`);
            None: the least-norm lift.

    Returns:
        (N, 6) the lifted poses (q1 as given).

    Raises:
        InfeasiblePath: when a lifted pose is out of the arm's reach from the weld pose.
    """
    q = np.array(q_on_seam, dtype=float, ndmin=2)
    phi = np.atleast_1d(np.asarray(phi, dtype=float))
    d = np.broadcast_to(np.asarray(lift, dtype=float), phi.shape)
    radial = np.stack([np.cos(phi), np.sin(phi)], axis=-1)
    tool = tip_pose(q, link_lengths)[:, 2]
    target = np.column_stack([np.asarray(centre, dtype=float) + (radius + d)[:, None] * radial,
                              tool])
    for _ in range(NEWTON_STEPS if keep is None else KEEP_NEWTON_STEPS):
        error = target - tip_pose(q, link_lengths)
        jac = task_jacobian(q, link_lengths)[:, :, 1:]
        lever = np.swapaxes(jac, 1, 2)  # M^-1 J^T, M = I for the least-norm lift
        if keep is not None:
            slack, g = _gradient(q, keep)
            weight = KEEP_WEIGHT * np.clip(1.0 - slack / KEEP_REACH, 0.0, 1.0) ** 2
            metric = np.eye(5) + np.einsum("nc,nci,ncj->nij", weight, g, g)
            lever = np.linalg.solve(metric, lever)
        gram = jac @ lever + DAMPING * np.eye(3)  # solvable when stretched
        step = lever @ np.linalg.solve(gram, error[:, :, None])
        q[:, 1:] += step[:, :, 0]
    residual = np.abs(target - tip_pose(q, link_lengths)).max(axis=1)
    bad = ~(residual <= POSE_TOLERANCE)
    if bad.any():
        i = int(np.argmax(bad))
        raise InfeasiblePath("the torch cannot be lifted off the seam here (out of reach)",
                             phi=float(phi[i]), value=float(residual[i]),
                             valid=f"a lifted pose within {POSE_TOLERANCE:g} m (a smaller "
                             f"{field})")
    return q
