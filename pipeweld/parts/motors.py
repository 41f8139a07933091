"""Stepper motors: the packaged catalogue ``pipeweld/data/motors.yaml`` (SI units).

Each entry names its datasheet; the pull-out curve says whether it was read off the
vendor's curve or estimated, and ``estimates`` lists the other fields that are
estimates (prices always are).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from importlib.resources import files

import numpy as np
import yaml
from numpy.typing import NDArray

Array = NDArray[np.float64]
RAD_S_TO_RPM = 60.0 / (2.0 * math.pi)


@dataclass(frozen=True)
class StepperMotor:
    """A catalogue stepper motor (see ``pipeweld/data/motors.yaml``).

    Attributes:
        name: short name, e.g. ``NEMA23-3.0Nm``.
        frame: NEMA frame size, e.g. ``NEMA 23``.
        manufacturer: vendor.
        part_number: vendor part number.
        holding_torque: nameplate holding torque [N m].
        rated_current: [A/phase].
        mass: [kg].
        driver_voltage: supply voltage of the pull-out curve [V].
        pullout_rpm: speeds of the pull-out curve [rpm], increasing.
        pullout_torque: pull-out torque at those speeds [N m].
        pullout_source: ``datasheet curve`` (read off the vendor's curve) or ``estimate``.
        datasheet: the datasheet the values refer to.
        rotor_inertia: rotor inertia about the shaft [kg m^2].
        body_length: flange face to the rear of the body (with its encoder) [m].
        body_width: square flange width [m].
        price: list price [USD] (an estimate), or None when not known.
        estimates: names of the fields that are estimates.
    """

    name: str
    frame: str
    manufacturer: str
    part_number: str
    holding_torque: float
    rated_current: float
    mass: float
    driver_voltage: float
    pullout_rpm: tuple[float, ...]
    pullout_torque: tuple[float, ...]
    pullout_source: str
    datasheet: str
    rotor_inertia: float = 0.0
    body_length: float = 0.0
    body_width: float = 0.0
    price: float | None = None
    estimates: tuple[str, ...] = ()

    def pullout_torque_at(self, speed: Array) -> Array:
        """Pull-out torque [N m] at motor speeds ``speed`` [rad/s]; 0 beyond the curve."""
        rpm = np.abs(np.asarray(speed, dtype=float)) * RAD_S_TO_RPM
        return np.interp(rpm, self.pullout_rpm, self.pullout_torque, right=0.0)


@cache
def _catalogue_text() -> str:
    return files("pipeweld").joinpath("data/motors.yaml").read_text(encoding="utf-8")


@cache
def load_catalogue() -> tuple[StepperMotor, ...]:
    """The packaged catalogue, sorted by holding torque (smallest first)."""
    data = yaml.safe_load(_catalogue_text())["motors"]
    motors = []
    for d in data:
        motors.append(StepperMotor(
            name=str(d["name"]), frame=str(d["frame"]), manufacturer=str(d["manufacturer"]),
            part_number=str(d["part_number"]), holding_torque=float(d["holding_torque"]),
            rated_current=float(d["rated_current"]), mass=float(d["mass"]),
            driver_voltage=float(d["driver_voltage"]),
            pullout_rpm=tuple(float(v) for v in d["pullout_rpm"]),
            pullout_torque=tuple(float(v) for v in d["pullout_torque"]),
            pullout_source=str(d["pullout_source"]),
            datasheet=str(d["datasheet"]),
            rotor_inertia=float(d["rotor_inertia"]),
            body_length=float(d["body_length"]),
            body_width=float(d["body_width"]),
            price=None if d.get("price") is None else float(d["price"]),
            estimates=tuple(str(v) for v in d.get("estimates", ())),
        ))
    return tuple(sorted(motors, key=lambda m: (m.holding_torque, m.mass)))


def motors_by_name() -> dict[str, StepperMotor]:
    """The packaged catalogue by motor name."""
    return {m.name: m for m in load_catalogue()}
