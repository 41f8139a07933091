"""The robot's visual geometry for drawing: the URDF's shapes and their world poses.

The link boxes (each in its layer along the joint axes, the column's at the
column's y) and the torch cylinder come from the visual elements of the robot
URDF, read through Pinocchio's ``GeometryModel``. Markers sit at every joint
2..6 and at the electrode tip, each attached to the box of the link it moves
with: a joint's marker is an axle along the joint axis through the two boxes it
joins (the parent's and the child's, read from the URDF: so it shows the links'
layers), the tip's a sphere.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.exceptions import ModelError
from pipeweld.robot.description import TIP_FRAME
from pipeweld.robot.model import build_model

if TYPE_CHECKING:
    import pinocchio as pin

Array = NDArray[np.float64]


@dataclass(frozen=True)
class RobotGeometry:
    """The URDF's visual shapes (boxes, the torch cylinder) and where the markers sit.

    Attributes:
        model: ``pinocchio.Model`` built from the URDF.
        visual: ``pinocchio.GeometryModel`` of the visual shapes.
        names: meshcat node name of every visual geometry.
        moving: index of the geometries on a moving joint.
        markers: (geometry index, 4x4 pose in the geometry's frame, kind) of the
            joint axles and the tip sphere; a joint's pose is at the middle of its
            axle, with local z along the joint axis.
        marker_lengths: length [m] of each marker's axle along the joint axis,
            spanning the two boxes it joins (0 for the tip).
    """

    model: pin.Model
    visual: pin.GeometryModel
    names: tuple[str, ...]
    moving: tuple[int, ...]
    markers: tuple[tuple[int, Array, str], ...]
    marker_lengths: tuple[float, ...]


def _box_span(placement: Any, half_sides: Array, origin: Array, axis: Array) -> Array:
    """Lowest and highest coordinate [m] of a box along ``axis`` measured from ``origin``."""
    rot = np.asarray(placement.rotation)
    centre = float((np.asarray(placement.translation) - origin) @ axis)
    half = float(np.abs(rot.T @ axis) @ half_sides)
    return np.array([centre - half, centre + half])


def _axle(gdata: Any, visual: Any, data: Any, jid: int, boxes: list[int]) -> tuple[Array, float]:
    """Pose (in world, 4x4) and length [m] of joint ``jid``'s axle through the ``boxes``."""
    frame = data.oMi[jid]
    origin, axis = np.asarray(frame.translation), np.asarray(frame.rotation)[:, 2]
    spans = []
    for i in boxes:
        shape = visual.geometryObjects[i].geometry
        if hasattr(shape, "halfSide"):
            spans.append(_box_span(gdata.oMg[i], np.asarray(shape.halfSide), origin, axis))
    lo, hi = (min(s[0] for s in spans), max(s[1] for s in spans)) if spans else (0.0, 0.0)
    pose = np.array(frame.homogeneous)
    pose[:3, 3] = origin + 0.5 * (lo + hi) * axis
    return pose, float(hi - lo)


def robot_geometry(urdf: str) -> RobotGeometry:
    """Read the visual geometry of the robot URDF.

    Raises:
        ModelError: when the URDF is not the pipeweld arm or has no visual geometry.
    """
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    model = build_model(urdf)
    visual = pin.buildGeomFromUrdfString(model, urdf, pin.GeometryType.VISUAL)
    if visual.ngeoms == 0:
        raise ModelError("the robot URDF has no visual geometry to draw")
    data = model.createData()
    gdata = pin.GeometryData(visual)
    q0 = pin.neutral(model)
    pin.forwardKinematics(model, data, q0)
    pin.updateFramePlacements(model, data)
    pin.updateGeometryPlacements(model, data, visual, gdata)
    names = tuple(g.name for g in visual.geometryObjects)
    parents = [g.parentJoint for g in visual.geometryObjects]
    markers: list[tuple[int, Array, str]] = []
    lengths: list[float] = []
    for jid in range(2, model.njoints):
        if jid in parents:
            i = parents.index(jid)
            joined = [i] + ([parents.index(model.parents[jid])]
                            if model.parents[jid] in parents else [])
            pose, length = _axle(gdata, visual, data, jid, joined)
            local = np.asarray(np.linalg.solve(gdata.oMg[i].homogeneous, pose), dtype=float)
            markers.append((i, local, "joint"))
            lengths.append(length)
    tip = model.getFrameId(TIP_FRAME)
    parent = model.frames[tip].parentJoint
    if parent in parents:
        i = parents.index(parent)
        markers.append((i, (gdata.oMg[i].inverse() * data.oMf[tip]).homogeneous, "tip"))
        lengths.append(0.0)
    moving = tuple(i for i, p in enumerate(parents) if p > 0)
    return RobotGeometry(model, visual, names, moving, tuple(markers), tuple(lengths))


def geometry_poses(robot: RobotGeometry, q: ArrayLike) -> Array:
    """World poses (F, G, 4, 4) of every visual geometry at each configuration (F, 6)."""
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    q = np.atleast_2d(np.asarray(q, dtype=float))
    data = robot.model.createData()
    gdata = pin.GeometryData(robot.visual)
    out = np.empty((q.shape[0], robot.visual.ngeoms, 4, 4))
    for f, qf in enumerate(q):
        pin.forwardKinematics(robot.model, data, qf)
        pin.updateGeometryPlacements(robot.model, data, robot.visual, gdata)
        for i in range(robot.visual.ngeoms):
            out[f, i] = gdata.oMg[i].homogeneous
    return out
