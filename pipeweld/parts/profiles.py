"""Link profiles: the catalogue of standard sections and their section properties.

The catalogue is ``robot_description/config/profiles.yaml`` (the package
``pipeweld.robot_description``; the xacro template reads the same file by a relative
path): PMMA bars cut from standard sheet thicknesses, 6063-T6 / 6061-T6 aluminium
square and rectangular tubes, S355 steel hollow sections (EN 10219) and carbon-fibre
tubes in stock sizes. Each entry gives its outer dimensions, wall, corner radii,
material and source; :class:`Profile` computes the section properties from them (SI
units).

Axes: ``depth`` h is the outer size in the arm plane (the link bends about the joint
axis, the strong axis, with ``i_strong``), ``breadth`` b the outer size along the joint
axes (weak-axis bending ``i_weak``, out of the arm plane).

Ranges of validity:

* bars (solid rectangles): exact I; Saint-Venant torsion by Roark's closed forms
  (:func:`rectangle_torsion`, within 0.6 % of the exact series at any aspect);
* tubes (closed thin-walled rectangles with rounded corners, outer radius r_o and
  inner r_i, :func:`rounded_rectangle`): exact A, I and first moment Q of the outer
  rounded rectangle minus the inner one; torsion by Bredt's formulas on the wall's
  median line (a rounded rectangle of radius (r_o + r_i)/2),
  ``J = 4 A_m^2 t / p_m``, ``tau = T / (2 A_m t)``. Bredt is exact as t/b -> 0 and
  within a few per cent up to t / min(h, b) of about 0.15 (every catalogue tube is
  at most 0.15, :attr:`Profile.thin_wall_ratio`); beyond that it overestimates J;
* local buckling of the tube walls: :attr:`Profile.wall_slenderness` (h - 2 t over t
  of the widest wall, conservative: the flat part between the corner radii is
  shorter) against the EN 1999-1-1 Table 6.2 class 3 limit for internal parts of
  heat-treated alloys (class A), ``22 eps``, ``eps = sqrt(250 MPa / f_o)``
  (:func:`slender_wall_limit`): above it the wall buckles locally before the section
  yields (class 4) and the section properties here overestimate its strength.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache, cached_property
from importlib.resources import files
from types import MappingProxyType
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


def rounded_rectangle(depth: float, breadth: float, radius: float) -> tuple[float, float, float]:
    """Area, second moment and half-section first moment of a solid rounded rectangle.

    The h x b rectangle with its four corners rounded to ``radius`` r, split into the
    full-breadth middle b x (h - 2r), two end strips (b - 2r) x r and four quarter discs
    of radius r centred r in from the corners (centroid 4r / (3 pi) out from the centre):

    * ``A = b h - (4 - pi) r^2``;
    * ``I = b (h - 2r)^3 / 12 + 2 [(b - 2r) r^3 / 12 + (b - 2r) r (h/2 - r/2)^2]
      + 4 [(pi/16 - 4/(9 pi)) r^4 + (pi r^2 / 4) (h/2 - r + 4r/(3 pi))^2]``, about the
      centroidal axis along b (bending in the h direction);
    * ``Q`` = first moment of the half above that axis.

    Exact for any 0 <= r <= min(h, b)/2 (r = 0: the sharp rectangle).

    Args:
        depth: h, the size across the bending axis [m].
        breadth: b, the size along it [m].
        radius: r, the corner radius [m].

    Returns:
        (A [m^2], I [m^4], Q [m^3]).
    """
    h, b, r = depth, breadth, radius
    if h <= 0.0 or b <= 0.0:
        return 0.0, 0.0, 0.0
    c = 0.5 * h - r + 4.0 * r / (3.0 * math.pi)  # quarter discs' centroid from the axis
    quarter = 0.25 * math.pi * r * r
    area = b * h - (4.0 - math.pi) * r * r
    inertia = (b * (h - 2.0 * r) ** 3 / 12.0
               + 2.0 * ((b - 2.0 * r) * r**3 / 12.0 + (b - 2.0 * r) * r * (0.5 * (h - r)) ** 2)
               + 4.0 * ((math.pi / 16.0 - 4.0 / (9.0 * math.pi)) * r**4 + quarter * c * c))
    first = 0.5 * b * (0.5 * h - r) ** 2 + (b - 2.0 * r) * r * 0.5 * (h - r) + 2.0 * quarter * c
    return area, inertia, first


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
        outer_radius: r_o, the tube's outer corner radius [m] (0: sharp; 0 for a bar).
        inner_radius: r_i, the tube's inner corner radius [m] (0: sharp; 0 for a bar).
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
    outer_radius: float = 0.0
    inner_radius: float = 0.0

    @property
    def closed(self) -> bool:
        """True for a tube (closed thin-walled section)."""
        return self.kind == "tube"

    def _inner(self) -> tuple[float, float]:
        if not self.closed:
            return 0.0, 0.0
        return self.depth - 2.0 * self.wall, self.breadth - 2.0 * self.wall

    def _section(self, strong: bool) -> tuple[float, float, float]:
        """(A, I, Q) about the joint axis (``strong``) or the in-plane normal, computed once."""
        return self._sections[0 if strong else 1]

    @cached_property
    def _sections(self) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        """(A, I, Q) about the joint axis and about the in-plane normal.

        The profile is frozen, so they are computed on first use and kept.
        """
        return self._section_about(True), self._section_about(False)

    def _section_about(self, strong: bool) -> tuple[float, float, float]:
        """(A, I, Q) of the outer rounded rectangle minus the hole, about one axis."""
        hi, bi = self._inner()
        h, b = (self.depth, self.breadth) if strong else (self.breadth, self.depth)
        hi, bi = (hi, bi) if strong else (bi, hi)
        outer = rounded_rectangle(h, b, self.outer_radius)
        hole = rounded_rectangle(hi, bi, self.inner_radius)
        return outer[0] - hole[0], outer[1] - hole[1], outer[2] - hole[2]

    @property
    def area(self) -> float:
        """Cross-section area [m^2]."""
        return self._section(True)[0]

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
        return self._section(True)[1]

    @property
    def i_weak(self) -> float:
        """Second moment about the in-plane normal, bending out of the arm plane [m^4]."""
        return self._section(False)[1]

    @property
    def z_strong(self) -> float:
        """Elastic section modulus, in-plane bending, I / (h/2) [m^3]."""
        return self.i_strong / (0.5 * self.depth)

    @property
    def z_weak(self) -> float:
        """Elastic section modulus, out-of-plane bending, I / (b/2) [m^3]."""
        return self.i_weak / (0.5 * self.breadth)

    def _median(self) -> tuple[float, float]:
        """Enclosed area A_m [m^2] and length p_m [m] of the wall's median line.

        The median line is the rounded rectangle (h - t) x (b - t) of corner radius
        r_m = (r_o + r_i) / 2: ``A_m = h_m b_m - (4 - pi) r_m^2``,
        ``p_m = 2 (h_m + b_m) - (8 - 2 pi) r_m``.
        """
        hm, bm = self.depth - self.wall, self.breadth - self.wall
        rm = 0.5 * (self.outer_radius + self.inner_radius)
        return (hm * bm - (4.0 - math.pi) * rm * rm,
                2.0 * (hm + bm) - (8.0 - 2.0 * math.pi) * rm)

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
        q = self._section(True)[2]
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
    """The parsed catalogue file (``materials``, ``sources``, ``profiles``; {} when empty)."""
    data: dict[str, Any] = yaml.safe_load(_catalogue_text()) or {}
    return data


def load_profiles() -> dict[str, Profile]:
    """The catalogue by name, in file order (a new dict at each call)."""
    return {p.name: p for p in _profiles()}


def _check_radii(entry: dict[str, Any]) -> None:
    """Refuse corner radii a tube cannot have (the hole's corner outside the wall).

    Raises:
        ConfigError: naming the entry's ``outer_radius_mm`` and the value when the radii
            are not 0 <= r_i, r_o - t <= r_i <= r_o <= min(h, b)/2 (a tube) or not 0 (a bar).
    """
    ro, ri = float(entry.get("outer_radius_mm", 0.0)), float(entry.get("inner_radius_mm", 0.0))
    t = float(entry.get("wall_mm", 0.0))
    half = 0.5 * min(float(entry["depth_mm"]), float(entry["breadth_mm"]))
    ok = (ro == ri == 0.0) or (entry["kind"] == "tube" and 0.0 <= max(ro - t, 0.0) <= ri <= ro
                                <= half)
    if not ok:
        raise ConfigError(f"{CATALOGUE_FILE} {entry['name']}.outer_radius_mm", [ro, ri],
                          "[r_o, r_i] [mm] with r_o - t <= r_i <= r_o <= min(h, b)/2 (tubes)")


@cache
def _profiles() -> tuple[Profile, ...]:
    data = catalogue_data()
    mats, sources = data.get("materials") or {}, data.get("sources") or {}
    table = {}
    for e in data.get("profiles") or ():  # none listed: an empty catalogue
        m = mats[e["material"]]
        price = m.get("price_per_kg_estimate")
        _check_radii(e)
        table[str(e["name"])] = Profile(
            name=str(e["name"]), kind=str(e["kind"]), depth=float(e["depth_mm"]) * 1e-3,
            breadth=float(e["breadth_mm"]) * 1e-3, wall=float(e.get("wall_mm", 0.0)) * 1e-3,
            material=str(e["material"]), density=float(m["density"]),
            price_per_kg=None if price is None else float(price),
            source=" ".join(str(sources[e["source"]]).split()),
            outer_radius=float(e.get("outer_radius_mm", 0.0)) * 1e-3,
            inner_radius=float(e.get("inner_radius_mm", 0.0)) * 1e-3)
    return tuple(table.values())


@cache
def _profiles_by_name() -> Mapping[str, Profile]:
    """The catalogue by name, read-only, built once (as :func:`_profiles` is read once)."""
    return MappingProxyType({p.name: p for p in _profiles()})


def get_profile(name: str, field: str = "robot.profiles") -> Profile:
    """The profile ``name``.

    Raises:
        ConfigError: naming ``field`` when the name is not in the catalogue.
    """
    table = _profiles_by_name()
    if name not in table:
        raise ConfigError(field, name, "a profile of robot_description/config/profiles.yaml, "
                          "e.g. " + ", ".join(list(table)[::20]))
    return table[name]
