"""The arm's mass model: the link bars, the actuator housings and the rotor armatures.

One source for every consumer: the URDF (:mod:`pipeweld.robot.description` passes the
housings to the xacro), the planner's closed-form efforts
(:func:`pipeweld.dynamics.planar_effort.planar_arm`), the link loads of the structural
check (:mod:`pipeweld.sizing.link_loads`) and the motor sizing.

* Link k (2..6) is a uniform bar of its section (:func:`link_bar`): the paper's solid
  ``width x thickness`` of ``density``, or the catalogue profile of ``robot.profiles``
  (:mod:`pipeweld.robot.link_sections`).
* The actuator of joint k (``robot.actuators[k-1]``, :mod:`pipeweld.parts.actuators`) is
  mounted on the link that carries it, at J_k: joint k's (3..6) on link k-1 at its far
  end, joint 2's on the carriage link 1 at the top of the column, q1's on the fixed base
  (it never moves). Its housing is a solid cylinder coaxial with the joint (an estimate,
  :attr:`~pipeweld.parts.actuators.Actuator.housing_inertia`), its centre on the joint
  axis in the carrying link's plane (an offset along the axis leaves the torques about
  the axes unchanged).
* The rotor side (rotor plus gearbox input) turns G times faster than the joint: the
  joint sees the armature ``G^2 (J_rotor + J_gear_input)`` [kg m^2]; for the plinth's
  lead screw of lead l, ``G_joint = 2 pi G / l`` [rad/m] and the armature is in kg.
* A gearbox's ratio and efficiency replace ``motors.gear_ratios`` and
  ``motors.efficiencies`` at its joint (:func:`joint_gearing`); a motor alone keeps them
  (an unlisted reducer, massless here).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.parts.actuators import Actuator, parse_actuator
from pipeweld.robot.link_sections import LinkSections, link_sections

Array = NDArray[np.float64]


@dataclass(frozen=True)
class BarProperties:
    """Link k's bar, in its link frame (x along the link, z along the joint axis).

    Attributes:
        link: 2..6.
        length: L_k [m].
        mass: [kg].
        com: distance of the centre of mass from J_k along the link [m].
        inertia: (ixx, iyy, izz) about the centre of mass, link axes [kg m^2]; izz is
            normal to the arm plane.
    """

    link: int
    length: float
    mass: float
    com: float
    inertia: tuple[float, float, float]


def link_bar(cfg: Config, k: int, sections: LinkSections | None = None) -> BarProperties:
    """Link k's (2..6) bar: a uniform bar of its section (:mod:`pipeweld.robot.link_sections`).

    Mass ``mu L``; about the centre of mass, with ``rho = mu / A``:
    ``ixx = rho L (I_strong + I_weak)``, ``iyy = m L^2 / 12 + rho L I_weak`` and
    ``izz = m L^2 / 12 + rho L I_strong`` (for the solid w x t box these are the box's
    ``m (w^2 + t^2) / 12``, ``m (L^2 + t^2) / 12`` and ``m (L^2 + w^2) / 12``), as the
    xacro writes them.

    Args:
        cfg: the configuration.
        k: the link, 2..6.
        sections: the links' sections (default: :func:`link_sections` of ``cfg``).
    """
    sec = link_sections(cfg) if sections is None else sections
    i = k - 2
    length = float(cfg.robot.link_lengths[i])
    m = float(sec.mass_per_length[i]) * length
    rho_l = float(sec.mass_per_length[i] / sec.area[i]) * length
    i_strong, i_weak = float(sec.i_strong[i]), float(sec.i_weak[i])
    inertia = (rho_l * (i_strong + i_weak), m * length**2 / 12.0 + rho_l * i_weak,
               m * length**2 / 12.0 + rho_l * i_strong)
    return BarProperties(link=k, length=length, mass=m, com=0.5 * length, inertia=inertia)


@dataclass(frozen=True)
class HousingProperties:
    """The actuator mounted at joint k.

    Attributes:
        joint: 1..6.
        actuator: its name (``robot.actuators``).
        carried_by: the link it is mounted on (0: the fixed base, 1: the carriage, k-1).
        mass: motor plus gearbox [kg].
        transverse_inertia: housing inertia about a diameter through its centre [kg m^2].
        axial_inertia: housing inertia about the joint axis [kg m^2].
        rotor_inertia: rotor plus gearbox input inertia [kg m^2].
        joint_ratio: motor radians per joint radian (q1: per metre) [-, rad/m].
        armature: rotor_inertia * joint_ratio^2 [kg m^2, q1 kg].
    """

    joint: int
    actuator: str
    carried_by: int
    mass: float
    transverse_inertia: float
    axial_inertia: float
    rotor_inertia: float
    joint_ratio: float
    armature: float


def mounted_actuators(cfg: Config) -> tuple[Actuator | None, ...]:
    """The actuators of q1..q6 (None where none is mounted)."""
    names = cfg.robot.actuators or ("",) * 6
    return tuple(
        parse_actuator(n, f"robot.actuators[{i}]") if n else None for i, n in enumerate(names)
    )


def joint_gearing(cfg: Config, joint: int) -> tuple[float, float]:
    """(gear ratio, efficiency) of joint 1..6: the mounted gearbox's, else ``cfg.motors``'."""
    act = mounted_actuators(cfg)[joint - 1]
    if act is not None and act.gearbox is not None:
        return act.gear_ratio, act.efficiency
    return cfg.motors.gear_ratios[joint - 1], cfg.motors.efficiencies[joint - 1]


def joint_ratio(cfg: Config, joint: int) -> float:
    """Motor radians per joint radian (q1: per metre of plinth travel)."""
    ratio, _ = joint_gearing(cfg, joint)
    return 2.0 * math.pi * ratio / cfg.motors.screw_lead if joint == 1 else ratio


def housing(cfg: Config, joint: int) -> HousingProperties | None:
    """The housing of joint 1..6's actuator, or None when none is mounted."""
    act = mounted_actuators(cfg)[joint - 1]
    if act is None:
        return None
    transverse, _, axial = act.housing_inertia
    g = joint_ratio(cfg, joint)
    return HousingProperties(
        joint=joint, actuator=act.name, carried_by=max(joint - 1, 0), mass=act.mass,
        transverse_inertia=transverse, axial_inertia=axial, rotor_inertia=act.rotor_inertia,
        joint_ratio=g, armature=act.rotor_inertia * g * g,
    )


@dataclass(frozen=True)
class ArmMassProperties:
    """Bars of links 2..6, housings of q1..q6, the tip payload.

    Attributes:
        bars: links 2..6.
        housings: q1..q6, None where no actuator is mounted.
        tip_mass: point mass at the electrode tip [kg].
    """

    bars: tuple[BarProperties, ...]
    housings: tuple[HousingProperties | None, ...]
    tip_mass: float

    @property
    def armature(self) -> Array:
        """(6,) armature of q1..q6 [kg, kg m^2]."""
        return np.array([0.0 if h is None else h.armature for h in self.housings])

    @property
    def housing_masses(self) -> Array:
        """(6,) housing masses of q1..q6 [kg]."""
        return np.array([0.0 if h is None else h.mass for h in self.housings])

    @property
    def housing_axial_inertias(self) -> Array:
        """(6,) housing inertias about the joint axes of q1..q6 [kg m^2]."""
        return np.array([0.0 if h is None else h.axial_inertia for h in self.housings])

    @property
    def moving_mass(self) -> float:
        """Links 2..6, the housings of q2..q6 and the tip [kg] (not the carriage)."""
        return (sum(b.mass for b in self.bars) + float(self.housing_masses[1:].sum())
                + self.tip_mass)


def mass_properties(cfg: Config, sections: LinkSections | None = None) -> ArmMassProperties:
    """The arm's mass model from the configuration.

    Args:
        cfg: the configuration.
        sections: the links' sections (default: :func:`link_sections` of ``cfg``; a
            caller that has them, e.g. a profile search's trial, passes its own).
    """
    sections = link_sections(cfg) if sections is None else sections
    return ArmMassProperties(
        bars=tuple(link_bar(cfg, k, sections) for k in range(2, 7)),
        housings=tuple(housing(cfg, j) for j in range(1, 7)),
        tip_mass=cfg.robot.torch_mass,
    )
