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


def _times(rotations: Array, matrix: Array) -> Array:
    """(N, 3, k) rotations (N, 3, 3) times a fixed (3, k) matrix, as one matrix product."""
    n = len(rotations)
    return (rotations.reshape(3 * n, 3) @ matrix).reshape(n, 3, -1)


def _after_joint(rot: Array, pos: Array, kind: str, axis: int, q: Array) -> tuple[Array, Array]:
    """The placement (rot (N, 3, 3), pos (N, 3)) followed by joint motion M(q), in place."""
    if kind == "P":
        return rot, pos + q[:, None] * rot[:, :, axis]
    i, j = (axis + 1) % 3, (axis + 2) % 3
    c, s = np.cos(q)[:, None], np.sin(q)[:, None]
    col_i, col_j = rot[:, :, i].copy(), rot[:, :, j].copy()
    rot[:, :, i] = c * col_i + s * col_j
    rot[:, :, j] = c * col_j - s * col_i
    return rot, pos


def batch_geometry_placements(
    model: Any, geometry: Any, q: Array
) -> tuple[Array, Array] | None:
    """World placements of every geometry object at the N rows of ``q``.

    Args:
        model: a ``pin.Model`` (its joint 0 is the universe).
        geometry: a ``pin.GeometryModel`` of it.
        q: (N, nq) configurations.

    Returns:
        Rotations (N, G, 3, 3) and positions (N, G, 3) [m] of the G geometry objects,
        or None when the model has a joint other than R/P X/Y/Z.
    """
    n = len(q)
    frames = [(np.broadcast_to(np.eye(3), (n, 3, 3)), np.zeros((n, 3)))]
    for j in range(1, model.njoints):
        joint = model.joints[j]
        name = joint.shortname()
        if len(name) != len("JointModelRX") or name[:10] != "JointModel" or name[10] not in "RP" \
                or name[11] not in _AXES:
            return None
        rot_p, pos_p = frames[model.parents[j]]
        fixed = model.jointPlacements[j]
        rot = _times(rot_p, fixed.rotation)
        pos = pos_p + _times(rot_p, fixed.translation[:, None])[:, :, 0]
        frames.append(_after_joint(rot, pos, name[10], _AXES[name[11]], q[:, joint.idx_q]))
    rotations = np.empty((n, geometry.ngeoms, 3, 3))
    positions = np.empty((n, geometry.ngeoms, 3))
    for g, obj in enumerate(geometry.geometryObjects):
        rot_p, pos_p = frames[obj.parentJoint]
        rotations[:, g] = _times(rot_p, obj.placement.rotation)
        positions[:, g] = pos_p + _times(rot_p, obj.placement.translation[:, None])[:, :, 0]
    return rotations, positions
