"""Actuators: a catalogue motor (stepper or servo), alone or with a gearbox on its flange.

An actuator is named ``<motor>`` or ``<motor>+<gearbox>``, e.g.
``NEMA34-9.0Nm-CL+CSG-32-100`` (:func:`parse_actuator`). Its mass is the motor's plus
the gearbox's; its housing (everything but the rotor's spin about its own axis) is
estimated as a solid cylinder of that mass, coaxial with the joint, as long as the motor
body plus the gearbox and as wide as the wider of the two (an estimate: the real parts
are a square motor and a round gearbox, hollow in places). The rotor side, motor rotor
plus gearbox input, is seen at the joint as the armature ``G^2 (J_rotor + J_gear_input)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

from pipeweld.exceptions import ConfigError
from pipeweld.parts.gearboxes import Gearbox, gearboxes_by_name, load_gearboxes
from pipeweld.parts.motors import StepperMotor, load_motors, motors_by_name

#: Separator of the motor and the gearbox in an actuator's name.
SEPARATOR = "+"


@dataclass(frozen=True)
class Actuator:
    """A motor and its optional gearbox.

    Attributes:
        motor: the stepper motor.
        gearbox: the gearbox on its flange, or None (motor alone, e.g. on q1's screw).
    """

    motor: StepperMotor
    gearbox: Gearbox | None = None

    @property
    def name(self) -> str:
        """``<motor>`` or ``<motor>+<gearbox>``."""
        if self.gearbox is None:
            return self.motor.name
        return f"{self.motor.name}{SEPARATOR}{self.gearbox.name}"

    @property
    def mass(self) -> float:
        """Motor plus gearbox mass [kg]."""
        return self.motor.mass + (0.0 if self.gearbox is None else self.gearbox.mass)

    @property
    def gear_ratio(self) -> float:
        """Motor turns per output turn [-] (1 without a gearbox)."""
        return 1.0 if self.gearbox is None else self.gearbox.ratio

    @property
    def efficiency(self) -> float:
        """Gearbox efficiency [-] (1 without a gearbox)."""
        return 1.0 if self.gearbox is None else self.gearbox.efficiency

    @property
    def rotor_inertia(self) -> float:
        """Inertia turning at motor speed: rotor plus gearbox input [kg m^2]."""
        return self.motor.rotor_inertia + (
            0.0 if self.gearbox is None else self.gearbox.input_inertia)

    @property
    def reflected_inertia(self) -> float:
        """G^2 (J_rotor + J_gear_input): the armature at the gearbox output [kg m^2]."""
        return self.gear_ratio**2 * self.rotor_inertia

    @property
    def housing_length(self) -> float:
        """Motor body plus gearbox length along the axis [m]."""
        return self.motor.body_length + (0.0 if self.gearbox is None else self.gearbox.length)

    @property
    def housing_radius(self) -> float:
        """Half the wider of the motor flange and the gearbox diameter [m]."""
        gear = 0.0 if self.gearbox is None else self.gearbox.outer_diameter
        return 0.5 * max(self.motor.body_width, gear)

    @property
    def housing_inertia(self) -> tuple[float, float, float]:
        """Solid-cylinder estimate about the COM: (transverse, transverse, axial) [kg m^2]."""
        m, r, h = self.mass, self.housing_radius, self.housing_length
        transverse = m * (3.0 * r * r + h * h) / 12.0
        return (transverse, transverse, 0.5 * m * r * r)

    @property
    def price(self) -> float | None:
        """Motor plus gearbox list price [USD] (an estimate), None when one is unknown."""
        if self.motor.price is None:
            return None
        if self.gearbox is None:
            return self.motor.price
        return None if self.gearbox.price is None else self.motor.price + self.gearbox.price


@cache
def parse_actuator(name: str, field: str = "robot.actuators") -> Actuator:
    """The actuator named ``<motor>`` or ``<motor>+<gearbox>``.

    Raises:
        ConfigError: naming ``field`` and the value when a part is unknown or the
            gearbox does not take the motor's frame.
    """
    motor_name, _, gear_name = str(name).partition(SEPARATOR)
    motors = motors_by_name()
    if motor_name not in motors:
        raise ConfigError(field, name, "<motor>[+<gearbox>], motor one of "
                          + ", ".join(sorted(motors)) + " (pipeweld/data/motors.yaml)")
    motor = motors[motor_name]
    if not gear_name:
        return Actuator(motor)
    gears = gearboxes_by_name()
    if gear_name not in gears:
        raise ConfigError(field, name, f"a gearbox of pipeweld/data/gearboxes.yaml after "
                          f"'{SEPARATOR}' (e.g. CSG-32-100, PLE120-100), not {gear_name!r}")
    gear = gears[gear_name]
    if not gear.fits(motor.frame):
        raise ConfigError(field, name, f"a gearbox that takes a {motor.frame} motor "
                          f"({gear_name} takes {', '.join(gear.motor_frames)})")
    return Actuator(motor, gear)


@cache
def all_actuators() -> tuple[Actuator, ...]:
    """Every catalogue motor (stepper or servo) alone and with each gearbox that takes it."""
    out = []
    for motor in load_motors():
        out.append(Actuator(motor))
        out.extend(Actuator(motor, g) for g in load_gearboxes() if g.fits(motor.frame))
    return tuple(out)
