"""Link materials: the packaged table ``pipeweld/data/materials.yaml`` (SI units).

Each entry gives the density, Young's modulus, Poisson's ratio and the strength
the structural check (:mod:`pipeweld.sizing.structure`) measures its safety factor
against, with the source of the values.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from importlib.resources import files
from typing import Any

import yaml

from pipeweld.exceptions import ConfigError


@dataclass(frozen=True)
class Material:
    """A link material (SI units).

    Attributes:
        name: key in ``pipeweld/data/materials.yaml``.
        label: human-readable name.
        density: [kg/m^3].
        youngs_modulus: E [Pa].
        strength: the stress the safety factor is measured against [Pa].
        strength_kind: which strength that is (tensile strength, yield strength).
        poisson_ratio: nu [-].
        source: where the values come from.
    """

    name: str
    label: str
    density: float
    youngs_modulus: float
    strength: float
    strength_kind: str
    poisson_ratio: float
    source: str


@cache
def _materials_text() -> str:
    return files("pipeweld").joinpath("data/materials.yaml").read_text(encoding="utf-8")


def load_materials() -> dict[str, Material]:
    """Return the packaged material table ``pipeweld/data/materials.yaml`` by name.

    Parsed once per process (the section, link-load and mass models ask for it many
    times per design round); each call gets its own dict of the frozen entries.
    """
    return dict(_material_table())


@cache
def _material_table() -> tuple[tuple[str, Material], ...]:
    data = yaml.safe_load(_materials_text())
    numeric = ("density", "youngs_modulus", "strength", "poisson_ratio")
    table = {}
    for k, d in data.items():
        # Parsed YAML: the fields are dynamic until Material checks their names.
        fields: dict[str, Any] = {f: float(v) if f in numeric else str(v) for f, v in d.items()}
        table[k] = Material(name=k, **fields)
    return tuple(table.items())


def get_material(name: str) -> Material:
    """Return the material ``name``.

    Raises:
        ConfigError: naming ``structure.material`` when the name is unknown.
    """
    table = load_materials()
    if name not in table:
        raise ConfigError("structure.material", name, "one of " + ", ".join(table))
    return table[name]
