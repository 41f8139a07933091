"""World placements of a model's geometry objects at many configurations at once (numpy).

What ``pin.forwardKinematics`` followed by ``pin.updateGeometryPlacements`` gives at one
q, for N samples in one vectorised pass: oMi[j] = oMi[parent] * jointPlacement[j] *
M_j(q_j), oMg = oMi[parentJoint] * placement. Only joints about or along a frame axis
(Pinocchio's ``JointModelR{X,Y,Z}`` and ``JointModelP{X,Y,Z}``) are handled;
:func:`batch_geometry_placements` returns None for any other model, and the caller falls
back to Pinocchio sample by sample. The tests compare both.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

_AXES = {"X": 0, "Y": 1, "Z": 2}


def _joint_motions(kind: str, axis: int, q: Array) -> Array:
    """(N, 4, 4) joint transforms of a revolute ('R') or prismatic ('P') joint."""
    out = np.zeros((len(q), 4, 4))
    out[:, 3, 3] = 1.0
    if kind == "P":
        out[:, 0, 0] = out[:, 1, 1] = out[:, 2, 2] = 1.0
        out[:, axis, 3] = q
        return out
    i, j = (axis + 1) % 3, (axis + 2) % 3
    c, s = np.cos(q), np.sin(q)
    out[:, axis, axis] = 1.0
    out[:, i, i], out[:, i, j], out[:, j, i], out[:, j, j] = c, -s, s, c
    return out


def batch_geometry_placements(model: Any, geometry: Any, q: Array) -> Array | None:
    """(N, G, 4, 4) world placements of every geometry object at the N rows of ``q``.

    Args:
        model: a ``pin.Model`` (its joint 0 is the universe).
        geometry: a ``pin.GeometryModel`` of it.
        q: (N, nq) configurations.

    Returns:
        The placements, or None when the model has a joint other than R/P X/Y/Z.
    """
    n = len(q)
    frames = [np.broadcast_to(np.eye(4), (n, 4, 4))]
    for j in range(1, model.njoints):
        joint = model.joints[j]
        name = joint.shortname()
        if len(name) != len("JointModelRX") or name[:10] != "JointModel" or name[10] not in "RP" \
                or name[11] not in _AXES:
            return None
        motion = _joint_motions(name[10], _AXES[name[11]], q[:, joint.idx_q])
        fixed = model.jointPlacements[j].homogeneous
        frames.append(frames[model.parents[j]] @ fixed @ motion)
    out = np.empty((n, geometry.ngeoms, 4, 4))
    for g, obj in enumerate(geometry.geometryObjects):
        out[:, g] = frames[obj.parentJoint] @ obj.placement.homogeneous
    return out
