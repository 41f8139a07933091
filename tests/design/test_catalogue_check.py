"""design/catalogue_check: a catalogue that leaves a slot no part is one line, exit 2."""

from __future__ import annotations

import re
from importlib.resources import files

import pytest

from pipeweld.design.catalogue_check import check_catalogues
from pipeweld.exceptions import ConfigError
from pipeweld.parts import actuators, gearboxes, motors, profiles
from tests.design.refusal_support import refused

#: The loaders whose results are cached: cleared when a catalogue's text is replaced.
CACHED = (profiles._profiles, profiles._profiles_by_name, motors.load_motors,
          motors.load_catalogue, motors.motors_by_name, gearboxes.load_gearboxes,
          gearboxes.gearboxes_by_name, actuators.all_actuators, actuators.parse_actuator)


def _clear() -> None:
    for fn in CACHED:
        fn.cache_clear()


@pytest.fixture
def catalogue(monkeypatch):
    """Replace a catalogue module's file text: ``catalogue(module, text)``."""
    def use(module, text: str) -> None:
        monkeypatch.setattr(module, "_catalogue_text", lambda: text)
        _clear()

    yield use
    _clear()  # the next load, after monkeypatch's undo, reads the packaged files again


def _gearbox_text() -> str:
    return files("pipeweld").joinpath("data/gearboxes.yaml").read_text(encoding="utf-8")


def test_the_packaged_catalogues_pass():
    check_catalogues("mass")
    check_catalogues("price")


EMPTY = [
    (profiles, "", "robot_description/config/profiles.yaml profiles"),
    (profiles, "materials: {}\nsources: {}\nprofiles: []\n",
     "robot_description/config/profiles.yaml profiles"),
    (motors, "", "pipeweld/data/motors.yaml motors"),
    (motors, "motors: []\n", "pipeweld/data/motors.yaml motors"),
    (gearboxes, "gearboxes:\n", "pipeweld/data/gearboxes.yaml gearboxes"),
]


@pytest.mark.parametrize(("module", "text", "field"), EMPTY)
def test_an_empty_catalogue_is_refused_naming_its_list(catalogue, module, text, field):
    catalogue(module, text)
    with pytest.raises(ConfigError) as err:
        check_catalogues()
    assert err.value.field == field and err.value.value == []


def test_gearboxes_that_take_no_listed_motor_leave_q2_to_q6_none(catalogue):
    """The filter (a gearbox that takes the motor's frame) leaves no actuator with one."""
    text, n = re.subn(r"motor_frames: \[[^\]]*\]", "motor_frames: [NEMA 99]", _gearbox_text())
    assert n > 10
    catalogue(gearboxes, text)
    assert gearboxes.load_gearboxes()  # the gearboxes are there, none fits
    with pytest.raises(ConfigError, match="q2..q6") as err:
        check_catalogues()
    assert err.value.field == "pipeweld/data/gearboxes.yaml gearboxes"


@pytest.mark.parametrize(("module", "text", "field"), EMPTY[::2])
@pytest.mark.parametrize("optimize", [False, True])
def test_the_design_command_refuses_it_in_one_line_writing_nothing(
        tmp_path, capsys, catalogue, module, text, field, optimize):
    catalogue(module, text)
    line = refused(tmp_path, capsys, optimize=optimize)
    assert field in line and "invalid value []" in line, line
