"""Motors: the packaged catalogue ``pipeweld/data/motors.yaml`` (SI units).

Two kinds: 2-phase hybrid steppers (their pull-out curve) and AC servo motors (their
continuous-duty torque-speed curve in the same fields, so every check made against a
stepper's pull-out curve holds a servo to its continuous rating, and their intermittent
curve in ``peak_rpm`` / ``peak_torque``). :func:`load_catalogue` is the steppers the
stepper sizing chooses from; :func:`load_motors` and :func:`motors_by_name` are all.

Each entry names its datasheet and where its values were re-checked; the pull-out curve
says whether it was read off the vendor's curve or estimated, and ``estimates`` flags each
other value of the motor that is an estimate (prices always are).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from importlib.resources import files
from types import MappingProxyType

import numpy as np
import yaml
from numpy.typing import NDArray

from pipeweld.exceptions import ConfigError

Array = NDArray[np.float64]
RAD_S_TO_RPM = 60.0 / (2.0 * math.pi)
#: The values of a motor that may be flagged as estimates (``estimates`` of an entry).
ESTIMABLE = ("mass", "rotor_inertia", "body_length", "body_width", "holding_torque",
             "rated_current", "driver_voltage", "price")


@dataclass(frozen=True)
class StepperMotor:
    """A catalogue motor, a stepper or a servo (see ``pipeweld/data/motors.yaml``).

    Attributes:
        name: short name, e.g. ``NEMA23-3.0Nm``.
        frame: the flange, e.g. ``NEMA 23`` or ``Servo 60 mm`` (what a gearbox takes).
        manufacturer: vendor.
        part_number: vendor part number.
        holding_torque: nameplate holding torque [N m] (a servo: its continuous stall
            torque, which it holds at rest indefinitely).
        rated_current: [A/phase].
        mass: [kg].
        driver_voltage: supply voltage of the pull-out curve [V].
        pullout_rpm: speeds of the pull-out curve [rpm], increasing (a servo: of its
            continuous-duty curve).
        pullout_torque: pull-out torque at those speeds [N m] (a servo: continuous).
        pullout_source: ``datasheet curve`` (read off the vendor's curve) or ``estimate``.
        datasheet: the datasheet the values refer to.
        rotor_inertia: rotor inertia about the shaft [kg m^2].
        body_length: flange face to the rear of the body (with its encoder) [m].
        body_width: square flange width [m].
        price: list price [USD] (an estimate), or None when not known.
        estimates: names of the fields whose values are estimates (a subset of
            :data:`ESTIMABLE`; the pull-out curve: :attr:`pullout_source`).
        source: where the values were re-checked beyond the datasheet, or empty.
        kind: ``stepper`` or ``servo``.
        peak_rpm: speeds of a servo's intermittent (peak) torque-speed curve [rpm]
            (empty for a stepper).
        peak_torque: the intermittent torque at those speeds [N m] (empty for a stepper).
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
    estimates: frozenset[str] = frozenset()
    source: str = ""
    kind: str = "stepper"
    peak_rpm: tuple[float, ...] = ()
    peak_torque: tuple[float, ...] = ()

    def estimated(self, field: str) -> bool:
        """True when the value of ``field`` is an estimate (the curve: ``pullout_source``)."""
        if field in ("pullout_rpm", "pullout_torque"):
            return self.pullout_source == "estimate"
        return field in self.estimates

    def pullout_torque_at(self, speed: Array) -> Array:
        """Pull-out torque [N m] at motor speeds ``speed`` [rad/s]; 0 beyond the curve."""
        rpm = np.abs(np.asarray(speed, dtype=float)) * RAD_S_TO_RPM
        return np.interp(rpm, self.pullout_rpm, self.pullout_torque, right=0.0)

    def peak_torque_at(self, speed: Array) -> Array:
        """A servo's intermittent torque [N m] at ``speed`` [rad/s] (a stepper: pull-out)."""
        if not self.peak_rpm:
            return self.pullout_torque_at(speed)
        rpm = np.abs(np.asarray(speed, dtype=float)) * RAD_S_TO_RPM
        return np.interp(rpm, self.peak_rpm, self.peak_torque, right=0.0)


@cache
def _catalogue_text() -> str:
    return files("pipeweld").joinpath("data/motors.yaml").read_text(encoding="utf-8")


def _estimates(name: str, flags: object) -> frozenset[str]:
    """The flagged fields of motor ``name``.

    Raises:
        ConfigError: naming ``<name>.estimates`` and the flag when it is no field of
            :data:`ESTIMABLE`.
    """
    out = frozenset(str(f) for f in (flags if isinstance(flags, list) else ()))
    unknown = sorted(out - set(ESTIMABLE))
    if unknown:
        raise ConfigError(f"pipeweld/data/motors.yaml {name}.estimates", unknown[0],
                          "one of " + ", ".join(ESTIMABLE))
    return out


@cache
def load_catalogue() -> tuple[StepperMotor, ...]:
    """The packaged steppers, sorted by holding torque (smallest first).

    The stepper sizing (:mod:`pipeweld.sizing.motors`) chooses from these.
    """
    return tuple(m for m in load_motors() if m.kind == "stepper")


@cache
def load_motors() -> tuple[StepperMotor, ...]:
    """Every packaged motor, steppers and servos, sorted by holding torque, then mass.

    Raises:
        ConfigError: naming the entry and the flag when an estimate flag names no field.
    """
    data = (yaml.safe_load(_catalogue_text()) or {}).get("motors") or ()  # none listed: empty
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
            estimates=_estimates(str(d["name"]), d.get("estimates")),
            source=str(d.get("source", "")), kind=str(d.get("kind", "stepper")),
            peak_rpm=tuple(float(v) for v in d.get("peak_rpm", ())),
            peak_torque=tuple(float(v) for v in d.get("peak_torque", ())),
        ))
    return tuple(sorted(motors, key=lambda m: (m.holding_torque, m.mass)))


@cache
def motors_by_name() -> Mapping[str, StepperMotor]:
    """Every packaged motor by name. (read-only; built once, as load_motors is read once)."""
    return MappingProxyType({m.name: m for m in load_motors()})
