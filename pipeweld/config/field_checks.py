"""Checks of single configuration values, and the field declaration that carries one.

Each check takes a value and returns None when it is valid, else a short text of
what is valid (``"a finite number > 0"``); :func:`pipeweld.config.job_config.config_from_dict`
turns that text into a :class:`~pipeweld.exceptions.ConfigError` naming the field.
:func:`spec` declares a dataclass field with its default, check and doc.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import field
from typing import Any

from pipeweld.exceptions import ConfigError
from pipeweld.parts.actuators import parse_actuator
from pipeweld.parts.materials import load_materials
from pipeweld.parts.profiles import load_profiles

Check = Callable[[Any], "str | None"]


def positive(value: float) -> str | None:
    """Check a strictly positive finite number."""
    return None if value > 0.0 and math.isfinite(value) else "a finite number > 0"


def non_negative(value: float) -> str | None:
    """Check a finite number >= 0."""
    return None if value >= 0.0 and math.isfinite(value) else "a finite number >= 0"


def finite(value: float) -> str | None:
    """Check a finite number."""
    return None if math.isfinite(value) else "a finite number"


def in_range(lo: float, hi: float, low_open: bool = False) -> Check:
    """Return a check of a finite number in [lo, hi] (in (lo, hi] when ``low_open``)."""

    def check(value: float) -> str | None:
        above = value > lo if low_open else value >= lo
        ok = above and value <= hi and math.isfinite(value)
        return None if ok else f"a number in {'(' if low_open else '['}{lo:.6g}, {hi:.6g}]"

    return check


def at_least(lo: float) -> Check:
    """Return a check of a finite number >= lo."""

    def check(value: float) -> str | None:
        return None if value >= lo and math.isfinite(value) else f"a finite number >= {lo:.6g}"

    return check


def one_of(*choices: str) -> Check:
    """Return a check of a string among ``choices``."""

    def check(value: str) -> str | None:
        return None if value in choices else "one of " + ", ".join(repr(c) for c in choices)

    return check


def each(check: Check, length: int | None = None) -> Check:
    """Return a check applied to every element of a list (of a given length).

    The returned check carries ``element``, the check of one element, so that
    validation names the failing element (``robot.link_lengths[0]``).
    """

    def check_all(values: tuple) -> str | None:
        if length is not None and len(values) != length:
            return f"a list of {length} values"
        if len(values) == 0:
            return "a non-empty list"
        for v in values:
            err = check(v)
            if err is not None:
                return "a list of " + err.removeprefix("a ").removeprefix("an ")
        return None

    check_all.element = check  # type: ignore[attr-defined]
    check_all.length = length  # type: ignore[attr-defined]
    return check_all


def each_or_empty(check: Check, length: int) -> Check:
    """Return a check of an empty list (meaning "derive it") or of ``length`` valid values."""
    full = each(check, length)

    def check_list(values: tuple) -> str | None:
        if len(values) == 0:
            return None
        err = full(values)
        return None if err is None else f"[] or {err}"

    check_list.element = check  # type: ignore[attr-defined]
    check_list.length = length  # type: ignore[attr-defined]
    return check_list


def known_material(name: str) -> str | None:
    """Check a material name against the packaged table pipeweld/data/materials.yaml."""
    names = load_materials()
    return None if name in names else "one of " + ", ".join(repr(n) for n in names)


def known_actuator(name: str) -> str | None:
    """Check an actuator name (``<motor>[+<gearbox>]`` of the packaged catalogues) or ""."""
    if name == "":
        return None
    try:
        parse_actuator(name)
    except ConfigError as exc:
        return exc.expected
    return None


def known_profile(name: str) -> str | None:
    """Check a profile name against the catalogue robot_description/config/profiles.yaml."""
    names = load_profiles()
    if name in names:
        return None
    return "a profile of robot_description/config/profiles.yaml, e.g. " + ", ".join(
        repr(n) for n in list(names)[::20])


def spec(default: Any, check: Check | None = None, doc: str = "") -> Any:
    """Declare a config field with its default, its check and a doc string with the unit."""
    if isinstance(default, (list, tuple)):
        value = tuple(default)
        return field(default_factory=lambda: value, metadata={"check": check, "doc": doc})
    return field(default=default, metadata={"check": check, "doc": doc})
