"""A chain of 1-DoF joints read from a Pinocchio model, in joint-aligned frames.

The constants that the Newton-Euler recursion of :mod:`pipeweld.dynamics.newton_euler`
needs, read once from a ``pinocchio.Model``: joint types and axes, joint
placements and link inertias. Nothing here depends on q.

Frames. Every joint gets a *joint-aligned* frame i': the Pinocchio joint frame
rotated by a constant ``B_i`` so that the joint axis is +z, Craig's Ẑ. The
rotation from parent' to child' is then ``C_i Rz(q_i)`` (revolute) or ``C_i``
(prismatic), with ``C_i`` constant. Rounding noise in the constants (e.g.
cos(pi/2) = 6e-17 from a URDF rpy) is snapped to exact 0 and +-1 so that the
components a planar arm cannot have come out exactly zero.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from pipeweld.exceptions import ModelError
from pipeweld.robot.model import RobotModel, pinocchio_model

if TYPE_CHECKING:
    import pinocchio as pin

Array = NDArray[np.float64]

#: Constants smaller than this, relative to their vector's or matrix's size, are
#: snapped to exactly 0 (and rotation entries this close to +-1 to +-1): they are
#: rounding noise, e.g. cos(pi/2) = 6e-17 from a URDF rpy; with exact zeros, what is
#: zero by symmetry comes out exactly zero. The change in the results is below 1e-14
#: relative.
SNAP_TOLERANCE = 1e-14

_REVOLUTE_AXES = {"JointModelRX": 0, "JointModelRY": 1, "JointModelRZ": 2}
_PRISMATIC_AXES = {"JointModelPX": 0, "JointModelPY": 1, "JointModelPZ": 2}
_UNALIGNED = {"JointModelRevoluteUnaligned": True, "JointModelPrismaticUnaligned": False}


@dataclass(frozen=True)
class ChainJoint:
    """Constants of one joint and its child link, in the joint-aligned frames.

    Attributes:
        name: joint name in the model.
        parent: index of the parent joint in the chain's joint list, -1 = the base.
        revolute: True for a revolute joint (q [rad]), False for prismatic (q [m]).
        idx_v: index of the joint's coordinate in q, q̇, q̈.
        basis: B (3, 3): columns are the aligned frame's axes in the Pinocchio
            joint frame; column 2 is the joint axis.
        rotation_from_parent: C (3, 3): parent' to child' rotation at q = 0.
        origin_in_parent: (3,) joint origin in the parent' frame at q = 0 [m].
        axis_in_parent: (3,) joint axis in the parent' frame, ``C[:, 2]``.
        mass: link mass [kg].
        com: (3,) centre of mass in the child' frame [m].
        inertia: (3, 3) rotational inertia about the COM, child' axes [kg m^2].
        armature: rotor inertia added to the effort as armature * q̈ [kg m^2 or kg].
    """

    name: str
    parent: int
    revolute: bool
    idx_v: int
    basis: Array
    rotation_from_parent: Array
    origin_in_parent: Array
    axis_in_parent: Array
    mass: float
    com: Array
    inertia: Array
    armature: float


@dataclass(frozen=True)
class Chain:
    """A serial chain (or tree) of 1-DoF joints read from a Pinocchio model.

    Attributes:
        joints: one :class:`ChainJoint` per model joint 1..njoints-1, in model order.
        nv: number of coordinates (= nq).
        gravity_in_world: (3,) gravity acceleration [m/s^2].
    """

    joints: tuple[ChainJoint, ...]
    nv: int
    gravity_in_world: Array


def _snap(x: Array, rotation: bool = False) -> Array:
    """Copy of ``x`` with rounding noise snapped to 0 (and to +-1 for a rotation)."""
    x = np.array(x, dtype=float)
    mag = np.abs(x)
    scale = 1.0 if rotation else float(mag.max())
    x[mag <= SNAP_TOLERANCE * scale] = 0.0
    if rotation:
        ones = np.abs(mag - 1.0) <= SNAP_TOLERANCE
        x[ones] = np.copysign(1.0, x[ones])
    return x


#: Aligned bases of the +x, +y, +z axes: columns (e_{k+1}, e_{k+2}, e_k), right-handed.
_PERMUTATION_BASES = (
    ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
    ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0)),
    ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
)


def _aligned_basis(axis: Array) -> Array:
    """A right-handed orthonormal basis whose third column is the unit ``axis``."""
    k = int(np.argmax(np.abs(axis)))
    if abs(axis[k]) == 1.0:  # +-x, +-y or +-z: a signed cyclic permutation, exact
        b = np.array(_PERMUTATION_BASES[k])
        b[:, 1:] *= axis[k]
        return b
    z = axis / np.linalg.norm(axis)
    helper = np.eye(3)[int(np.argmin(np.abs(z)))]
    x = helper - (helper @ z) * z
    x /= np.linalg.norm(x)
    return _snap(np.column_stack([x, np.cross(z, x), z]), rotation=True)


def _joint_axis(jmodel: pin.JointModel, name: str) -> tuple[bool, Array]:
    """(revolute?, unit axis in the Pinocchio joint frame) of a supported joint."""
    kind = jmodel.shortname()
    if kind in _REVOLUTE_AXES:
        return True, np.eye(3)[_REVOLUTE_AXES[kind]]
    if kind in _PRISMATIC_AXES:
        return False, np.eye(3)[_PRISMATIC_AXES[kind]]
    if kind in _UNALIGNED:
        axis = np.array(jmodel.extract().axis, dtype=float)
        return _UNALIGNED[kind], axis / np.linalg.norm(axis)
    raise ModelError(
        f"joint {name!r} is a {kind}; the Newton-Euler recursion handles only "
        "revolute (RX, RY, RZ, RevoluteUnaligned) and prismatic (PX, PY, PZ, "
        "PrismaticUnaligned) joints"
    )


def chain_from_model(robot_model: pin.Model | RobotModel) -> Chain:
    """Read the joint constants of a Pinocchio model into a :class:`Chain`.

    Args:
        robot_model: ``pinocchio.Model`` (or the :class:`RobotModel` holding it) whose
            joints are all 1-DoF revolute or prismatic.

    Returns:
        The chain, in joint-aligned frames.

    Raises:
        ModelError: on an unsupported joint type or when nq != nv.
    """
    model = pinocchio_model(robot_model)
    bases = [np.eye(3)]  # the universe frame is the world frame
    joints = []
    for j in range(1, model.njoints):
        name = model.names[j]
        revolute, axis = _joint_axis(model.joints[j], name)
        basis = _aligned_basis(axis)
        placement = model.jointPlacements[j]
        parent = int(model.parents[j])
        b_parent = bases[parent]
        c = _snap(b_parent.T @ placement.rotation @ basis, rotation=True)
        inertia = model.inertias[j]
        joints.append(
            ChainJoint(
                name=name,
                parent=parent - 1,
                revolute=revolute,
                idx_v=int(model.idx_vs[j]),
                basis=basis,
                rotation_from_parent=c,
                origin_in_parent=_snap(b_parent.T @ placement.translation),
                axis_in_parent=c[:, 2].copy(),
                mass=float(inertia.mass),
                com=_snap(basis.T @ inertia.lever),
                inertia=_snap(basis.T @ inertia.inertia @ basis),
                armature=float(model.armature[model.idx_vs[j]]),
            )
        )
        bases.append(basis)
    if model.nq != model.nv:  # e.g. a continuous joint parsed as (cos, sin)
        raise ModelError(f"model has nq = {model.nq} != nv = {model.nv}")
    gravity = np.array(model.gravity.linear, dtype=float)
    return Chain(joints=tuple(joints), nv=model.nv, gravity_in_world=gravity)
