"""Tests of parts.actuators: names, masses, the housing estimate, the reflected inertia."""

from __future__ import annotations

import pytest

from pipeweld.exceptions import ConfigError
from pipeweld.parts.actuators import all_actuators, parse_actuator
from pipeweld.parts.gearboxes import gearboxes_by_name
from pipeweld.parts.motors import motors_by_name


def test_motor_plus_gearbox_by_name():
    a = parse_actuator("NEMA34-9.0Nm-CL+CSG-32-100")
    m, g = motors_by_name()["NEMA34-9.0Nm-CL"], gearboxes_by_name()["CSG-32-100"]
    assert a.name == "NEMA34-9.0Nm-CL+CSG-32-100"
    assert a.mass == pytest.approx(m.mass + g.mass, rel=1e-15)
    assert (a.gear_ratio, a.efficiency) == (100.0, g.efficiency)
    assert a.reflected_inertia == pytest.approx(100.0**2 * (m.rotor_inertia + g.input_inertia))
    # solid cylinder, radius the wider part (the gearbox), length motor + gearbox
    r, h = 0.5 * g.outer_diameter, m.body_length + g.length
    transverse, other, axial = a.housing_inertia
    assert transverse == other == pytest.approx(a.mass * (3 * r**2 + h**2) / 12.0)
    assert axial == pytest.approx(0.5 * a.mass * r**2)
    assert a.price is None  # the Harmonic Drive unit has no list price here


def test_motor_alone():
    a = parse_actuator("NEMA23-3.0Nm")
    m = motors_by_name()["NEMA23-3.0Nm"]
    assert (a.gearbox, a.mass, a.gear_ratio, a.efficiency) == (None, m.mass, 1.0, 1.0)
    assert a.reflected_inertia == m.rotor_inertia and a.price == m.price


@pytest.mark.parametrize("name, says", [
    ("NEMA99", "motor one of"),
    ("NEMA23-3.0Nm+XYZ-1", "a gearbox of"),
    ("NEMA17-0.59Nm+CSG-32-100", "takes a NEMA 17"),
])
def test_bad_names_name_the_field_and_value(name, says):
    with pytest.raises(ConfigError, match=says) as exc:
        parse_actuator(name, "robot.actuators[2]")
    assert exc.value.field == "robot.actuators[2]" and exc.value.value == name


def test_every_combination_fits_its_frame():
    combos = all_actuators()
    assert len({a.name for a in combos}) == len(combos)
    for a in combos:
        assert a.gearbox is None or a.gearbox.fits(a.motor.frame)
        assert parse_actuator(a.name) == a
