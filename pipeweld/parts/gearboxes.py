"""Gearboxes: the packaged catalogue ``pipeweld/data/gearboxes.yaml`` (SI units).

Planetary, strain-wave and cycloidal (RV) reducers, one entry per series, size and
ratio. Each names its datasheet and where its values were checked, and flags which of
its values are estimates, per size and, for the torques, per ratio
(:attr:`Gearbox.estimates`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from importlib.resources import files
from types import MappingProxyType
from typing import Any

import yaml

from pipeweld.exceptions import ConfigError

#: The per-size values that may be flagged as estimates (``estimates`` of a size or a series).
ESTIMABLE = ("mass", "outer_diameter", "length", "input_inertia", "efficiency",
             "rated_torque", "peak_torque", "momentary_torque", "backlash_arcmin",
             "motor_frames", "price")
#: The per-ratio values a size may override (``by_ratio``), e.g. the mass of a second stage.
BY_RATIO = ("mass", "length", "input_inertia", "efficiency")
#: The file, for the loader's messages.
CATALOGUE = "pipeweld/data/gearboxes.yaml"


@dataclass(frozen=True)
class Gearbox:
    """A catalogue gearbox at one ratio.

    Attributes:
        name: ``<prefix><size>-<ratio>``, e.g. ``CSG-32-100``.
        series: e.g. ``Harmonic Drive CSG-2UH``.
        kind: ``strain_wave``, ``planetary`` or ``cycloidal``.
        manufacturer: vendor.
        ratio: input turns per output turn [-].
        efficiency: at rated torque [-].
        mass: [kg].
        outer_diameter: housing diameter [m].
        length: housing length along the shaft [m].
        input_inertia: inertia at the input shaft [kg m^2].
        rated_torque: continuous (RMS) output torque [N m].
        peak_torque: repeated peak output torque, the acceleration/deceleration limit
            (Harmonic Drive: limit for repeated peak torque; Neugart: T2B; Nabtesco:
            allowable acceleration/deceleration torque) [N m].
        backlash_arcmin: output backlash [arcmin].
        motor_frames: the motor frames its input adapter takes.
        datasheet: the datasheet the values refer to.
        price: list price [USD] (an estimate), or None when not known.
        estimates: names of the fields whose values at this size and ratio are
            estimates (a subset of :data:`ESTIMABLE`); empty: every value re-checked.
        momentary_torque: momentary (emergency-stop, shock) peak output torque, never to
            be exceeded and only a limited number of times in the life [N m], or None
            when the catalogue does not know it.
        source: where this size's values were checked, beyond the datasheet.
    """

    name: str
    series: str
    kind: str
    manufacturer: str
    ratio: float
    efficiency: float
    mass: float
    outer_diameter: float
    length: float
    input_inertia: float
    rated_torque: float
    peak_torque: float
    backlash_arcmin: float
    motor_frames: tuple[str, ...]
    datasheet: str
    price: float | None = None
    estimates: frozenset[str] = frozenset()
    momentary_torque: float | None = None
    source: str = ""

    def fits(self, frame: str) -> bool:
        """True when a motor of ``frame`` mounts on this gearbox."""
        return frame in self.motor_frames

    def estimated(self, field: str) -> bool:
        """True when the value of ``field`` is an estimate, not a re-checked datasheet value."""
        return field in self.estimates


@cache
def _catalogue_text() -> str:
    return files("pipeweld").joinpath("data/gearboxes.yaml").read_text(encoding="utf-8")


def _estimates(where: str, flags: Any, ratio: float) -> frozenset[str]:
    """The fields flagged at ``ratio``: ``field`` (every ratio) or ``field@ratio``.

    Raises:
        ConfigError: naming ``<where>.estimates`` and the flag when it names no field
            of :data:`ESTIMABLE`.
    """
    out = set()
    for flag in flags or ():
        field, _, at = str(flag).partition("@")
        if field not in ESTIMABLE:
            raise ConfigError(f"{CATALOGUE} {where}.estimates", flag,
                              "one of " + ", ".join(ESTIMABLE) + ", optionally @<ratio>")
        if not at or float(at) == ratio:
            out.add(field)
    return frozenset(out)


def _torques(where: str, values: Any) -> tuple[float, float, float | None]:
    """(rated, repeated peak, momentary or None) from ``[rated, peak[, momentary]]``.

    Raises:
        ConfigError: naming the ratio's entry when it is not 2 or 3 increasing torques.
    """
    t = [float(v) for v in values] if isinstance(values, list) else []
    if len(t) not in (2, 3) or not 0.0 < t[0] <= t[1] or (len(t) == 3 and t[2] < t[1]):
        raise ConfigError(f"{CATALOGUE} {where}", values,
                          "[rated, repeated peak] or [rated, repeated peak, momentary] "
                          "output torques [N m], 0 < rated <= peak <= momentary")
    return t[0], t[1], (t[2] if len(t) == 3 else None)


def _size_entries(series: dict[str, Any], size: dict[str, Any]) -> list[Gearbox]:
    out = []
    price = size.get("price", series.get("price"))
    by_ratio = size.get("by_ratio", {})
    for ratio, values in size["ratios"].items():
        name = f"{series['prefix']}{size['size']}-{ratio:g}"
        rated, peak, momentary = _torques(f"{name} ratios", values)
        over = {**{f: size.get(f) for f in BY_RATIO}, **by_ratio.get(ratio, {})}
        flags = (_estimates(str(series["series"]), series.get("estimates"), float(ratio))
                 | _estimates(name, size.get("estimates"), float(ratio)))
        out.append(Gearbox(
            name=name, series=str(series["series"]),
            kind=str(series["kind"]), manufacturer=str(series["manufacturer"]),
            ratio=float(ratio), efficiency=float(over["efficiency"]), mass=float(over["mass"]),
            outer_diameter=float(size["outer_diameter"]), length=float(over["length"]),
            input_inertia=float(over["input_inertia"]), rated_torque=rated,
            peak_torque=peak, backlash_arcmin=float(series["backlash_arcmin"]),
            motor_frames=tuple(str(f) for f in size["motor_frames"]),
            datasheet=str(series["datasheet"]),
            price=None if price is None else float(price),
            estimates=flags, momentary_torque=momentary,
            source=" ".join(str(size.get("source", series.get("source", ""))).split()),
        ))
    return out


@cache
def load_gearboxes() -> tuple[Gearbox, ...]:
    """The packaged gearboxes, sorted by peak output torque, then mass.

    Raises:
        ConfigError: naming the entry and the value when a ratio's torques or an
            estimate flag is malformed (a defect of the packaged file).
    """
    entries: list[Gearbox] = []
    for series in (yaml.safe_load(_catalogue_text()) or {}).get("gearboxes") or ():  # none: empty
        for size in series["sizes"]:
            entries.extend(_size_entries(series, size))
    return tuple(sorted(entries, key=lambda g: (g.peak_torque, g.mass, g.name)))


@cache
def gearboxes_by_name() -> Mapping[str, Gearbox]:
    """The packaged gearboxes by name. (read-only; built once, as load_gearboxes is read once)."""
    return MappingProxyType({g.name: g for g in load_gearboxes()})
