"""Pinocchio model of the robot, built from the rendered URDF string.

Joints 1..6 of the Pinocchio model are ``joint1`` (prismatic along world z)
to ``joint6``; ``nq == nv == 6`` and ``q`` is ordered q1..q6 as in the paper.
The frame ``electrode_tip`` is the tool frame at L6 on link 6. Gravity is
``-9.81 z`` unless given.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from pipeweld.config.job_config import Config
from pipeweld.exceptions import ModelError
from pipeweld.robot.description import JOINT_NAMES, LINK_NAMES, TIP_FRAME, render_robot_urdf

if TYPE_CHECKING:
    import pinocchio as pin

STANDARD_GRAVITY = 9.81  # [m/s^2]


def build_model(
    urdf: str, gravity_in_world: ArrayLike = (0.0, 0.0, -STANDARD_GRAVITY)
) -> pin.Model:
    """Build a ``pinocchio.Model`` from a URDF string and check it is the pipeweld arm.

    Args:
        urdf: URDF text (from :func:`pipeweld.robot.description.render_robot_urdf`).
        gravity_in_world: linear gravity acceleration [m/s^2], world frame.

    Returns:
        The Pinocchio model, with ``nq == nv == 6``.

    Raises:
        ModelError: when the URDF lacks a joint or frame pipeweld needs.
    """
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    model = pin.buildModelFromXML(urdf)
    names = tuple(model.names[1:])
    if names != JOINT_NAMES or model.nq != 6 or model.nv != 6:
        raise ModelError(
            f"expected joints {JOINT_NAMES} with nq = nv = 6, got {names} "
            f"(nq = {model.nq}, nv = {model.nv})"
        )
    if not model.existFrame(TIP_FRAME):
        raise ModelError(f"URDF has no frame {TIP_FRAME!r}")
    model.gravity = pin.Motion(np.asarray(gravity_in_world, dtype=float), np.zeros(3))
    armature = np.zeros(model.nv)
    for joint, value in urdf_armature(urdf).items():
        if not model.existJointName(joint):
            raise ModelError(f"URDF transmission names an unknown joint {joint!r}")
        armature[model.idx_vs[model.getJointId(joint)]] = value
    model.armature = armature
    return model


#: XML namespace of Drake's URDF extensions (drake:rotor_inertia, drake:gear_ratio).
DRAKE_NS = "http://drake.mit.edu"


def urdf_armature(urdf: str) -> dict[str, float]:
    """Armature by joint name from the URDF's transmissions [kg m^2, kg for prismatic].

    Each ``<transmission>``'s ``<actuator>`` holds ``<drake:rotor_inertia value=J/>`` and
    ``<drake:gear_ratio value=G/>`` (Drake's convention); the joint's armature is G^2 J.

    Raises:
        ModelError: when a transmission's values are missing or not finite and >= 0.
    """
    out: dict[str, float] = {}
    for tr in ET.fromstring(urdf).iter("transmission"):
        joint, act = tr.find("joint"), tr.find("actuator")
        if joint is None or act is None:
            continue
        rotor = act.find(f"{{{DRAKE_NS}}}rotor_inertia")
        ratio = act.find(f"{{{DRAKE_NS}}}gear_ratio")
        if rotor is None or ratio is None:
            continue
        try:
            j, g = float(rotor.get("value", "")), float(ratio.get("value", ""))
        except ValueError:
            raise ModelError(f"transmission {tr.get('name')!r}: non-numeric rotor values") from None
        if not (math.isfinite(j) and math.isfinite(g) and j >= 0.0):
            raise ModelError(f"transmission {tr.get('name')!r}: rotor_inertia {j}, ratio {g}")
        out[str(joint.get("name"))] = j * g * g
    return out


@dataclass(frozen=True)
class RobotModel:
    """The robot of one configuration: its URDF and its Pinocchio model.

    Attributes:
        cfg: the configuration it was built from.
        urdf: the robot URDF text.
        model: ``pinocchio.Model`` (joints q1..q6, gravity -9.81 z by default).
        tip_frame_id: id of the ``electrode_tip`` frame in ``model``.
    """

    cfg: Config
    urdf: str
    model: pin.Model
    tip_frame_id: int

    @property
    def total_mass(self) -> float:
        """Total mass of the moving links 1..6 and the torch [kg]."""
        return float(sum(self.model.inertias[j].mass for j in range(1, self.model.njoints)))

    def neutral(self) -> np.ndarray:
        """The zero configuration with the plinth at the pipe-centre height, shape (6,)."""
        q = np.zeros(6)
        q[0] = self.cfg.pipe.centre_height
        return q


def pinocchio_model(model: pin.Model | RobotModel) -> pin.Model:
    """The ``pinocchio.Model`` of ``model``: itself, or the one a :class:`RobotModel` holds.

    Every pipeweld function that runs Pinocchio on a model takes either, through this.
    """
    return model.model if isinstance(model, RobotModel) else model


def load_model(
    cfg: Config, gravity_in_world: ArrayLike = (0.0, 0.0, -STANDARD_GRAVITY)
) -> RobotModel:
    """Render the URDF of ``cfg`` and build its Pinocchio model."""
    urdf = render_robot_urdf(cfg)
    model = build_model(urdf, gravity_in_world)
    return RobotModel(cfg=cfg, urdf=urdf, model=model, tip_frame_id=model.getFrameId(TIP_FRAME))


def model_summary(cfg: Config, urdf: str | None = None) -> str:
    """Return a human-readable summary of the robot: joints, link masses, layers, total mass.

    The masses and each link's centre-of-mass y (its layer; link 1's is the column's)
    are read back from the Pinocchio model built from ``urdf`` (rendered from ``cfg``
    when not given), so the summary shows what the URDF really holds.
    """
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    urdf = render_robot_urdf(cfg) if urdf is None else urdf
    model = build_model(urdf)
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    c, t = cfg.construction, cfg.torch
    lines = [
        f"pipeweld robot '{cfg.name}': {model.nq} joints, pipe D = {cfg.pipe.diameter:g} m "
        f"at x = {cfg.pipe.distance:g} m, z = {cfg.pipe.centre_height:g} m",
        f"construction: {c.kind}"
        + (f", each next link {cfg.robot.thickness + c.gap:g} m toward {c.side}"
           if c.kind == "stacked" else "")
        + f", column {'across the link layers' if c.column_in_plane else 'behind link 2'}",
        f"{'joint':8s} {'type':10s} {'link':6s} {'length [m]':>11s} {'mass [kg]':>10s} "
        f"{'COM y [m]':>10s}",
    ]
    lengths = (cfg.pipe.centre_height, *cfg.robot.link_lengths)
    for k, name in enumerate(JOINT_NAMES):
        jid = model.getJointId(name)
        kind = "prismatic" if k == 0 else "revolute"
        placement = data.oMi[jid]
        com_y = (placement.rotation @ model.inertias[jid].lever + placement.translation)[1]
        lines.append(
            f"{name:8s} {kind:10s} {LINK_NAMES[k]:6s} {lengths[k]:11.3f} "
            f"{model.inertias[jid].mass:10.4f} {com_y:10.4f}"
        )
    total = sum(model.inertias[j].mass for j in range(1, model.njoints))
    lines.append(f"torch payload at the tip: {cfg.robot.torch_mass:.4f} kg (included in link6)")
    lines.append(
        f"torch body: cylinder {t.length:g} m x radius {t.radius:g} m on link 6, "
        f"nozzle {t.stickout:g} m short of the tip (massless in the URDF)"
    )
    lines.append(f"total moving mass: {total:.4f} kg")
    return "\n".join(lines)
