"""Link profiles: the catalogue of standard sections and their section properties.

The catalogue is ``robot_description/config/profiles.yaml`` (the package
``pipeweld.robot_description``; the xacro template reads the same file by a relative
path): PMMA bars cut from standard sheet thicknesses, and 6063-T6 / 6061-T6 aluminium
square and rectangular tubes in stock sizes. Each entry gives its outer dimensions,
wall, material and source; :class:`Profile` computes the section properties from them
(square corners, SI units).

Axes: ``depth`` h is the outer size in the arm plane (the link bends about the joint
axis, the strong axis, with ``i_strong``), ``breadth`` b the outer size along the joint
axes (weak-axis bending ``i_weak``, out of the arm plane).

Ranges of validity:

* bars (solid rectangles): exact I; Saint-Venant torsion by Roark's closed forms
  (:func:`rectangle_torsion`, within 0.6 % of the exact series at any aspect);
* tubes (closed thin-walled rectangles): exact I of the square-cornered section;
  torsion by Bredt's formulas on the wall's median line,
  ``J = 4 A_m^2 t / p_m``, ``tau = T / (2 A_m t)``. Bredt is exact as t/b -> 0 and
  within a few per cent up to t / min(h, b) of about 0.15 (every catalogue tube is
  at most 0.15, :attr:`Profile.thin_wall_ratio`); beyond that it overestimates J;
* local buckling of the tube walls: :attr:`Profile.wall_slenderness` (flat width /
  t of the widest wall) against the EN 1999-1-1 Table 6.2 class 3 limit for internal
  parts of heat-treated alloys (class A), ``22 eps``, ``eps = sqrt(250 MPa / f_o)``
  (:func:`slender_wall_limit`): above it the wall buckles locally before the section
  yields (class 4) and the section properties here overestimate its strength.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from importlib.resources import files
from typing import Any

import yaml

from pipeweld.exceptions import ConfigError

#: EN 1999-1-1 Table 6.2: beta_3 / eps for internal parts, class A alloys, no welds.
CLASS3_INTERNAL_LIMIT = 22.0
#: The file in the description package (``robot_description/config``).
CATALOGUE_FILE = "config/profiles.yaml"


def rectangle_torsion(width: float, thickness: float) -> tuple[float, float]:
    """Saint-Venant coefficients (alpha, beta) of a solid a x b rectangle, a >= b [-].

    ``tau_max = T / (alpha a b^2)`` (at the middle of each longer side) and
    ``J = beta a b^3``, from the closed forms of Roark's Formulas for Stress and
    Strain (Young & Budynas, 7th ed., 2002), Table 10.7, case 4 (solid rectangular
    section, half-sides a/2 >= b/2):
    ``K = (a/2)(b/2)^3 [16/3 - 3.36 r (1 - r^4/12)]`` and
    ``tau_max = 3T / (8 (a/2)(b/2)^2) [1 + 0.6095 r + 0.8865 r^2 - 1.8023 r^3 + 0.91 r^4]``,
    r = b/a in (0, 1]. Valid for any aspect a/b >= 1 (within 0.6 % of the exact series
    of Timoshenko & Goodier, Theory of Elasticity, Sec. 109), in free-warping
    (Saint-Venant) torsion of a linear-elastic prismatic bar.

    Args:
        width: one side [m].
        thickness: the other side [m]; the longer side is taken as a.

    Returns:
        alpha (1/3 for a thin strip, 0.208 for a square) and beta (1/3 and 0.141).
    """
    a, b = max(width, thickness), min(width, thickness)
    r = b / a
    beta = (16.0 / 3.0 - 3.36 * r * (1.0 - r**4 / 12.0)) / 16.0
    shear = 1.0 + 0.6095 * r + 0.8865 * r**2 - 1.8023 * r**3 + 0.9100 * r**4
    return 1.0 / (3.0 * shear), beta


def slender_wall_limit(strength: float) -> float:
    """Largest flat width / wall of a non-slender (class 3) aluminium wall [-].

    EN 1999-1-1 Table 6.2, internal part in uniform compression (conservative for the
    webs, which are in bending), class A alloy without welds: ``22 eps``,
    ``eps = sqrt(250 / f_o)`` with f_o in MPa (here the material's strength).
    """
    return CLASS3_INTERNAL_LIMIT * math.sqrt(250e6 / strength)


@dataclass(frozen=True)
class Profile:
    """A link section: a solid rectangle (bar) or a closed rectangular tube (SI units).

    Attributes:
        name: catalogue key (``robot.profiles``).
        kind: ``bar`` or ``tube``.
        depth: h, outer size in the arm plane [m].
        breadth: b, outer size along the joint axes [m].
        wall: t, tube wall [m] (0 for a bar).
        material: key of ``pipeweld/data/materials.yaml``.
        density: of the material [kg/m^3].
        price_per_kg: estimated price [EUR/kg] (an estimate, not a quote), or None.
        source: where the size comes from.
    """

    name: str
    kind: str
    depth: float
    breadth: float
    wall: float
    material: str
    density: float
    price_per_kg: float | None
    source: str

    @property
    def closed(self) -> bool:
        """True for a tube (closed thin-walled section)."""
        return self.kind == "tube"

    def _inner(self) -> tuple[float, float]:
        if not self.closed:
            return 0.0, 0.0
        return self.depth - 2.0 * self.wall, self.breadth - 2.0 * self.wall

    @property
    def area(self) -> float:
        """Cross-section area [m^2]."""
        hi, bi = self._inner()
        return self.depth * self.breadth - hi * bi

    @property
    def mass_per_metre(self) -> float:
        """[kg/m]."""
        return self.density * self.area

    @property
    def price_per_metre(self) -> float | None:
        """Estimated price [EUR/m] (estimate), or None when the material has none."""
        return None if self.price_per_kg is None else self.price_per_kg * self.mass_per_metre

    @property
    def i_strong(self) -> float:
        """Second moment about the joint axis, bending in the arm plane [m^4]."""
        hi, bi = self._inner()
        return (self.breadth * self.depth**3 - bi * hi**3) / 12.0

    @property
    def i_weak(self) -> float:
        """Second moment about the in-plane normal, bending out of the arm plane [m^4]."""
        hi, bi = self._inner()
        return (self.depth * self.breadth**3 - hi * bi**3) / 12.0

    @property
    def z_strong(self) -> float:
        """Elastic section modulus, in-plane bending, I / (h/2) [m^3]."""
        return self.i_strong / (0.5 * self.depth)

    @property
    def z_weak(self) -> float:
        """Elastic section modulus, out-of-plane bending, I / (b/2) [m^3]."""
        return self.i_weak / (0.5 * self.breadth)

    def _median(self) -> tuple[float, float]:
        """Enclosed area A_m [m^2] and length p_m [m] of the wall's median line."""
        hm, bm = self.depth - self.wall, self.breadth - self.wall
        return hm * bm, 2.0 * (hm + bm)

    @property
    def torsion_constant(self) -> float:
        """Saint-Venant J [m^4]: Roark (bar), Bredt ``4 A_m^2 t / p_m`` (tube)."""
        if self.closed:
            am, pm = self._median()
            return 4.0 * am**2 * self.wall / pm
        a, b = max(self.depth, self.breadth), min(self.depth, self.breadth)
        return rectangle_torsion(a, b)[1] * a * b**3

    @property
    def torsion_modulus(self) -> float:
        """T / tau_max [m^3]: ``alpha a b^2`` (bar), ``2 A_m t`` (tube, Bredt)."""
        if self.closed:
            return 2.0 * self._median()[0] * self.wall
        a, b = max(self.depth, self.breadth), min(self.depth, self.breadth)
        return rectangle_torsion(a, b)[0] * a * b**2

    @property
    def shear_coefficient(self) -> float:
        """tau_max / V for the in-plane shear force V [1/m^2]: ``Q / (I s)`` at the axis.

        Q is the first moment of half the section about the joint axis, s the width cut
        there: b for a bar (1.5 / A), the two webs 2 t for a tube.
        """
        hi, bi = self._inner()
        q = (self.breadth * self.depth**2 - bi * hi**2) / 8.0
        cut = 2.0 * self.wall if self.closed else self.breadth
        return q / (self.i_strong * cut)

    @property
    def thin_wall_ratio(self) -> float:
        """T / min(h, b) of a tube (0 for a bar): Bredt's range is up to about 0.15 [-]."""
        return self.wall / min(self.depth, self.breadth) if self.closed else 0.0

    @property
    def wall_slenderness(self) -> float:
        """Flat width / t of the widest wall, (max(h, b) - 2 t) / t (0 for a bar) [-]."""
        return (max(self.depth, self.breadth) - 2.0 * self.wall) / self.wall if self.closed else 0.0


def solid_rectangle(depth: float, breadth: float, material: str, density: float) -> Profile:
    """A bar of any size (the paper's link: robot.width x robot.thickness)."""
    return Profile(name=f"solid {depth * 1e3:g}x{breadth * 1e3:g} mm", kind="bar", depth=depth,
                   breadth=breadth, wall=0.0, material=material, density=density,
                   price_per_kg=None, source="robot.width x robot.thickness")


@cache
def _catalogue_text() -> str:
    return files("pipeweld.robot_description").joinpath(CATALOGUE_FILE).read_text(
        encoding="utf-8")


def catalogue_data() -> dict[str, Any]:
    """The parsed catalogue file (``materials``, ``sources``, ``profiles``)."""
    data: dict[str, Any] = yaml.safe_load(_catalogue_text())
    return data


def load_profiles() -> dict[str, Profile]:
    """The catalogue by name, in file order (a new dict at each call)."""
    return {p.name: p for p in _profiles()}


@cache
def _profiles() -> tuple[Profile, ...]:
    data = catalogue_data()
    mats, sources = data["materials"], data["sources"]
    table = {}
    for e in data["profiles"]:
        m = mats[e["material"]]
        price = m.get("price_per_kg_estimate")
        table[str(e["name"])] = Profile(
            name=str(e["name"]), kind=str(e["kind"]), depth=float(e["depth_mm"]) * 1e-3,
            breadth=float(e["breadth_mm"]) * 1e-3, wall=float(e.get("wall_mm", 0.0)) * 1e-3,
            material=str(e["material"]), density=float(m["density"]),
            price_per_kg=None if price is None else float(price),
            source=" ".join(str(sources[e["source"]]).split()))
    return tuple(table.values())


def get_profile(name: str, field: str = "robot.profiles") -> Profile:
    """The profile ``name``.

    Raises:
        ConfigError: naming ``field`` when the name is not in the catalogue.
    """
    table = load_profiles()
    if name not in table:
        raise ConfigError(field, name, "a profile of robot_description/config/profiles.yaml, "
                          "e.g. " + ", ".join(list(table)[::20]))
    return table[name]
