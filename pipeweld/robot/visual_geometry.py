"""The robot's visual geometry for drawing: the URDF's boxes and their world poses.

The link boxes come from the visual elements of the robot URDF, read through
Pinocchio's ``GeometryModel``; marker spheres sit at every joint 2..6 and at the
electrode tip, each attached to the box of the link it moves with.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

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
    """The URDF's visual boxes and where the marker spheres sit on them.

    Attributes:
        model: ``pinocchio.Model`` built from the URDF.
        visual: ``pinocchio.GeometryModel`` of the visual boxes.
        names: meshcat node name of every visual geometry.
        moving: index of the geometries on a moving joint.
        markers: (geometry index, 4x4 pose in the geometry's frame, kind) of the
            joint and tip spheres.
    """

    model: pin.Model
    visual: pin.GeometryModel
    names: tuple[str, ...]
    moving: tuple[int, ...]
    markers: tuple[tuple[int, Array, str], ...]


def robot_geometry(urdf: str) -> RobotGeometry:
    """Read the visual geometry of the robot URDF.

    Raises:
        ModelError: when the URDF is not the pipeweld arm or has no visual box.
    """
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
    markers = []
    for jid in range(2, model.njoints):
        if jid in parents:
            i = parents.index(jid)
            local = (gdata.oMg[i].inverse() * data.oMi[jid]).homogeneous
            markers.append((i, local, "joint"))
    tip = model.getFrameId(TIP_FRAME)
    parent = model.frames[tip].parentJoint
    if parent in parents:
        i = parents.index(parent)
        markers.append((i, (gdata.oMg[i].inverse() * data.oMf[tip]).homogeneous, "tip"))
    moving = tuple(i for i, p in enumerate(parents) if p > 0)
    return RobotGeometry(model, visual, names, moving, tuple(markers))


def geometry_poses(robot: RobotGeometry, q: ArrayLike) -> Array:
    """World poses (F, G, 4, 4) of every visual geometry at each configuration (F, 6)."""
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
