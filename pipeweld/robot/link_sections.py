"""The sections of links 2..6: mass per metre, inertia and strength, from robot.profiles.

One place for what every model of the links uses: the URDF's inertials (the xacro
computes the same formulas from the same catalogue, tests/robot/test_description.py
compares), the closed-form dynamics (:func:`pipeweld.dynamics.planar_effort.planar_arm`),
the section loads (:mod:`pipeweld.sizing.link_loads`) and the structural check.

* ``robot.profiles`` empty: every link is the paper's solid rectangle, ``robot.width``
  (in the arm plane) x ``robot.thickness`` (along the joint axes), of density
  ``robot.density``, with E, Poisson's ratio and strength of ``structure.material``.
* ``robot.profiles`` named: link k is catalogue profile k-2
  (:mod:`pipeweld.parts.profiles`); the profile's material sets its density, E, nu
  and strength (``robot.density`` and ``structure.material`` then apply to the
  carriage, link 1, only), and ``robot.width`` x ``robot.thickness`` is only the
  envelope that the construction stacks and the planner clears. The carriage (link 1)
  stays a solid box of that envelope (robot.density x L1 x width x thickness, in the
  URDF and the q1 effort alike), so its mass grows with the envelope.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.parts.materials import Material, get_material
from pipeweld.parts.profiles import Profile, get_profile, slender_wall_limit, solid_rectangle

Array = NDArray[np.float64]


@dataclass(frozen=True)
class LinkSections:
    """Section properties of links 2..6, each (5,) (SI units).

    Attributes:
        profiles: the five profiles (solid rectangles when robot.profiles is []).
        depth: h, outer size in the arm plane [m].
        breadth: b, outer size along the joint axes [m].
        area: [m^2].
        mass_per_length: mu = rho A [kg/m].
        i_strong: second moment about the joint axis (in-plane bending) [m^4].
        i_weak: second moment about the in-plane normal (out-of-plane bending) [m^4].
        torsion_constant: J [m^4].
        torsion_modulus: T / tau_max [m^3].
        shear_coefficient: tau_max / V of the in-plane shear force [1/m^2].
        youngs_modulus: E [Pa].
        shear_modulus: G = E / (2 (1 + nu)) [Pa].
        strength: what the safety factor is measured against [Pa].
        closed: True for closed (tube) sections.
        wall_slenderness: flat width / wall of the widest wall (0 for a bar) [-].
        slender_limit: its EN 1999-1-1 class 3 limit (inf for a bar) [-].
    """

    profiles: tuple[Profile, ...]
    depth: Array
    breadth: Array
    area: Array
    mass_per_length: Array
    i_strong: Array
    i_weak: Array
    torsion_constant: Array
    torsion_modulus: Array
    shear_coefficient: Array
    youngs_modulus: Array
    shear_modulus: Array
    strength: Array
    closed: NDArray[np.bool_]
    wall_slenderness: Array
    slender_limit: Array

    @property
    def names(self) -> tuple[str, ...]:
        """The profile names."""
        return tuple(p.name for p in self.profiles)

    @property
    def z_strong(self) -> Array:
        """In-plane elastic section modulus I / (h/2) [m^3]."""
        return self.i_strong / (0.5 * self.depth)

    @property
    def z_weak(self) -> Array:
        """Out-of-plane elastic section modulus I / (b/2) [m^3]."""
        return self.i_weak / (0.5 * self.breadth)

    @property
    def rotary_inertia_per_length(self) -> Array:
        """Rho I_strong: inertia per metre about the joint axis through the centroid [kg m]."""
        return self.mass_per_length * self.i_strong / self.area

    @property
    def slender_walls(self) -> NDArray[np.bool_]:
        """True where a tube wall is slender (class 4): it buckles locally before yield."""
        return self.wall_slenderness > self.slender_limit


def sections_of(profiles: tuple[Profile, ...],
                materials: dict[str, Material] | None = None) -> LinkSections:
    """The section properties of profiles (five: links 2..6), each field one per profile.

    Args:
        profiles: links 2..6 (or any profiles, for a table of them).
        materials: the material table (:func:`pipeweld.parts.materials.load_materials`), to
            spare re-reading it in a search; default read here.
    """
    mats = [get_material(p.material) if materials is None else materials[p.material]
            for p in profiles]

    def col(values: list[float]) -> Array:
        return np.asarray(values, dtype=float)

    e = col([m.youngs_modulus for m in mats])
    nu = col([m.poisson_ratio for m in mats])
    return LinkSections(
        profiles=tuple(profiles),
        depth=col([p.depth for p in profiles]), breadth=col([p.breadth for p in profiles]),
        area=col([p.area for p in profiles]),
        mass_per_length=col([p.mass_per_metre for p in profiles]),
        i_strong=col([p.i_strong for p in profiles]), i_weak=col([p.i_weak for p in profiles]),
        torsion_constant=col([p.torsion_constant for p in profiles]),
        torsion_modulus=col([p.torsion_modulus for p in profiles]),
        shear_coefficient=col([p.shear_coefficient for p in profiles]),
        youngs_modulus=e, shear_modulus=e / (2.0 * (1.0 + nu)),
        strength=col([m.strength for m in mats]),
        closed=np.asarray([p.closed for p in profiles], dtype=bool),
        wall_slenderness=col([p.wall_slenderness for p in profiles]),
        slender_limit=col([slender_wall_limit(m.strength) if p.closed else np.inf
                           for p, m in zip(profiles, mats, strict=True)]),
    )


def link_sections(cfg: Config, width: float | None = None,
                  thickness: float | None = None) -> LinkSections:
    """The sections of links 2..6 of ``cfg`` (see the module docstring).

    Args:
        cfg: the configuration.
        width: a solid section's width instead of robot.width [m] (the width searches);
            only with ``robot.profiles`` empty.
        thickness: likewise for robot.thickness [m].

    Raises:
        ConfigError: for an unknown profile or material.
        ValueError: when a width or thickness is given with profiles named.
    """
    r = cfg.robot
    if r.profiles:
        if width is not None or thickness is not None:
            raise ValueError("a width or thickness override needs robot.profiles = []")
        return sections_of(tuple(get_profile(n, f"robot.profiles[{i}]")
                                 for i, n in enumerate(r.profiles)))
    w = float(r.width if width is None else width)
    t = float(r.thickness if thickness is None else thickness)
    bar = solid_rectangle(w, t, cfg.structure.material, r.density)
    return sections_of((bar,) * 5)
