"""Gearboxes: the packaged catalogue ``pipeweld/data/gearboxes.yaml`` (SI units).

Planetary and strain-wave reducers, one entry per series, size and ratio. Each
names its datasheet and lists the fields that are estimates.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from importlib.resources import files
from typing import Any

import yaml


@dataclass(frozen=True)
class Gearbox:
    """A catalogue gearbox at one ratio.

    Attributes:
        name: ``<prefix><size>-<ratio>``, e.g. ``CSG-32-100``.
        series: e.g. ``Harmonic Drive CSG-2UH``.
        kind: ``strain_wave`` or ``planetary``.
        manufacturer: vendor.
        ratio: input turns per output turn [-].
        efficiency: at rated torque [-].
        mass: [kg].
        outer_diameter: housing diameter [m].
        length: housing length along the shaft [m].
        input_inertia: inertia at the input shaft [kg m^2].
        rated_torque: continuous (RMS) output torque [N m].
        peak_torque: repeated peak output torque [N m].
        backlash_arcmin: output backlash [arcmin].
        motor_frames: the motor frames its input adapter takes.
        datasheet: the datasheet the values refer to.
        price: list price [USD] (an estimate), or None when not known.
        estimates: names of the fields that are estimates.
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
    estimates: tuple[str, ...] = ()

    def fits(self, frame: str) -> bool:
        """True when a motor of NEMA ``frame`` mounts on this gearbox."""
        return frame in self.motor_frames


@cache
def _catalogue_text() -> str:
    return files("pipeweld").joinpath("data/gearboxes.yaml").read_text(encoding="utf-8")


def _size_entries(series: dict[str, Any], size: dict[str, Any]) -> list[Gearbox]:
    out = []
    eff_by_ratio = size.get("efficiency_by_ratio", {})
    price = size.get("price", series.get("price"))
    for ratio, (rated, peak) in size["ratios"].items():
        eff = eff_by_ratio.get(ratio, size.get("efficiency"))
        out.append(Gearbox(
            name=f"{series['prefix']}{size['size']}-{ratio:g}", series=str(series["series"]),
            kind=str(series["kind"]), manufacturer=str(series["manufacturer"]),
            ratio=float(ratio), efficiency=float(eff), mass=float(size["mass"]),
            outer_diameter=float(size["outer_diameter"]), length=float(size["length"]),
            input_inertia=float(size["input_inertia"]), rated_torque=float(rated),
            peak_torque=float(peak), backlash_arcmin=float(series["backlash_arcmin"]),
            motor_frames=tuple(str(f) for f in size["motor_frames"]),
            datasheet=str(series["datasheet"]),
            price=None if price is None else float(price),
            estimates=tuple(str(v) for v in series.get("estimates", ())),
        ))
    return out


@cache
def load_gearboxes() -> tuple[Gearbox, ...]:
    """The packaged gearboxes, sorted by peak output torque, then mass."""
    entries: list[Gearbox] = []
    for series in yaml.safe_load(_catalogue_text())["gearboxes"]:
        for size in series["sizes"]:
            entries.extend(_size_entries(series, size))
    return tuple(sorted(entries, key=lambda g: (g.peak_torque, g.mass, g.name)))


def gearboxes_by_name() -> dict[str, Gearbox]:
    """The packaged gearboxes by name."""
    return {g.name: g for g in load_gearboxes()}
