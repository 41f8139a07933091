"""The torch lifted off the seam: poses with the tip ``d`` farther out along the radial.

Touch-down, lift-off and the unwind move the torch normal to the seam, off it by up to
``cycle.lift``. A lifted pose keeps the plinth (q1) and the tool direction (radial, in
the weld pose's own turns) and moves the tip to ``seam.radius + d`` from the pipe
centre. Joints 2..6 are redundant (five joints, three task coordinates): the pose is
the Gauss-Newton solution started at the weld pose, each step the least-norm joint
change of the task error (``J^T (J J^T)^-1 e``), so the lifted pose is the one nearest
the weld pose and depends smoothly on the seam angle and on ``d``. All poses are solved
together (vectorised); a fixed number of steps keeps them smooth functions of their inputs.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.kinematics import task_jacobian, tip_pose

Array = NDArray[np.float64]

#: Gauss-Newton steps (quadratic convergence: machine precision after about 5).
NEWTON_STEPS = 12
#: Damping of the Gauss-Newton step (keeps a stretched arm's step finite) [m^2].
DAMPING = 1e-12
#: Largest task error [m, rad] of a solved pose.
POSE_TOLERANCE = 1e-9


def lifted_poses(
    q_on_seam: ArrayLike, phi: ArrayLike, lift: ArrayLike, centre: ArrayLike, radius: float,
    link_lengths: ArrayLike, field: str = "cycle.lift",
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
    for _ in range(NEWTON_STEPS):
        error = target - tip_pose(q, link_lengths)
        jac = task_jacobian(q, link_lengths)[:, :, 1:]
        gram = jac @ np.swapaxes(jac, 1, 2) + DAMPING * np.eye(3)  # solvable when stretched
        step = np.swapaxes(jac, 1, 2) @ np.linalg.solve(gram, error[:, :, None])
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
