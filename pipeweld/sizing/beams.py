"""Closed forms for a link as a beam: cantilever end deflection, buckling.

The functions of rigidities (:func:`lateral_buckling_moment_of`,
:func:`euler_buckling_load_of`) serve any section of :mod:`pipeweld.robot.link_sections`;
the others are their solid-rectangle forms. The paper's link is a w x t rectangle
(w in the arm plane, the bending direction; t along
the joint axes), clamped at its inner joint and free at the outer end. In the
arm plane it bends about its strong axis (``I = t w^3 / 12``); out of the plane
it may buckle about its weak axis ``I_y = w t^3 / 12``: lateral-torsional
buckling under the in-plane bending moment, and Euler buckling under axial
compression. Out of the plane it also bends about the weak axis (``I_y = w t^3/12``,
``Z_y = w t^2 / 6``) and twists (Saint-Venant torsion of a solid rectangle,
:func:`pipeweld.parts.profiles.rectangle_torsion`). Arrays broadcast; SI units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.parts.materials import Material
from pipeweld.parts.profiles import rectangle_torsion

Array = NDArray[np.float64]

#: Timoshenko & Gere, lateral-torsional buckling of a narrow rectangular cantilever under
#: an end load at the centroid: P_cr = 4.013 sqrt(E I_y G J) / L^2 (12.85 / L^3 for the
#: total of a uniform load, which is less critical at the root): M_cr = P_cr L.
LATERAL_BUCKLING_COEFFICIENT = 4.013


@dataclass(frozen=True)
class CantileverDeflection:
    """Deflection and slope at the free end of a clamped beam (arrays broadcast).

    Attributes:
        deflection: end deflection along the beam normal [m].
        slope: end rotation [rad], positive about world -y.
    """

    deflection: Array
    slope: Array


def cantilever_end_deflection(
    length: ArrayLike,
    flexural_rigidity: ArrayLike,
    uniform_load: ArrayLike = 0.0,
    load_slope: ArrayLike = 0.0,
    distributed_moment: ArrayLike = 0.0,
    end_force: ArrayLike = 0.0,
    end_moment: ArrayLike = 0.0,
) -> CantileverDeflection:
    """Closed-form superposition for a cantilever clamped at s = 0, free at s = L.

    Normal load per metre ``q(s) = uniform_load + load_slope * s`` [N/m], a
    distributed moment [N m/m], an end force normal to the beam [N] and an end
    moment [N m]; each classic case: ``q L^4/8``, ``11 k L^5/120`` (k s load),
    ``m L^3/3``, ``P L^3/3``, ``M L^2/2`` over EI (and slopes ``q L^3/6``,
    ``k L^4/8``, ``m L^2/2``, ``P L^2/2``, ``M L``).

    Args:
        length: L [m].
        flexural_rigidity: E I [N m^2].
        uniform_load: q0 [N/m], toward the beam normal.
        load_slope: k [N/m^2], the load grows as k s.
        distributed_moment: m [N m/m].
        end_force: P [N], toward the beam normal.
        end_moment: M0 [N m].

    Returns:
        The end deflection [m] and slope [rad].
    """
    L = np.asarray(length, dtype=float)
    ei = np.asarray(flexural_rigidity, dtype=float)
    q0, k, m, p, m0 = (np.asarray(v, dtype=float) for v in (
        uniform_load, load_slope, distributed_moment, end_force, end_moment))
    defl = (q0 * L**4 / 8 + 11 * k * L**5 / 120 + m * L**3 / 3 + p * L**3 / 3 + m0 * L**2 / 2)
    slope = q0 * L**3 / 6 + k * L**4 / 8 + m * L**2 / 2 + p * L**2 / 2 + m0 * L
    return CantileverDeflection(deflection=defl / ei, slope=slope / ei)


def torsion_constant(width: float, thickness: float) -> float:
    """Saint-Venant torsion constant J = beta a b^3 of a solid rectangle [m^4].

    a, b are the longer and shorter sides (either order of width and thickness);
    :func:`pipeweld.parts.profiles.rectangle_torsion` gives beta and its source.
    """
    a, b = max(width, thickness), min(width, thickness)
    return rectangle_torsion(a, b)[1] * a * b**3


def lateral_buckling_moment(length: ArrayLike, width: float, thickness: float,
                            material: Material) -> Array:
    """Root bending moment [N m] at which a link buckles sideways (lateral-torsional).

    The link is a cantilever clamped at its inner joint against every motion but
    the joint rotation, free at the outer end, bent in the arm plane about its
    strong axis; it buckles out of the plane, bending about the weak axis
    (``I_y = w t^3 / 12``) and twisting (``G J``).
    """
    e = material.youngs_modulus
    g = e / (2.0 * (1.0 + material.poisson_ratio))
    iy = width * thickness**3 / 12.0
    return lateral_buckling_moment_of(length, e * iy, g * torsion_constant(width, thickness))


def lateral_buckling_moment_of(length: ArrayLike, weak_rigidity: ArrayLike,
                               torsional_rigidity: ArrayLike) -> Array:
    """Root moment [N m] of lateral-torsional buckling, ``4.013 sqrt(E I_y G J) / L``.

    Timoshenko & Gere's cantilever with an end load at the centroid, any section whose
    warping rigidity is negligible: exact for narrow solid rectangles, and for closed
    tubes, whose warping rigidity is negligible too (their G J is so large that LTB
    practically never governs them; Euler buckling or the wall's local buckling does).
    The formula leaves out the pre-buckling in-plane curvature, which raises the
    critical moment by ``1 / sqrt(1 - I_y / I_z)`` (Kirby & Nethercot): conservative
    for compact sections with I_y near I_z. Linear-elastic, free warping, load at the
    centroid (a load above it lowers M_cr).

    Args:
        length: L [m].
        weak_rigidity: E I_y about the in-plane normal [N m^2].
        torsional_rigidity: G J [N m^2].
    """
    L = np.asarray(length, dtype=float)
    ei = np.asarray(weak_rigidity, dtype=float)
    gj = np.asarray(torsional_rigidity, dtype=float)
    return LATERAL_BUCKLING_COEFFICIENT * np.sqrt(ei * gj) / L


def euler_buckling_load(length: ArrayLike, width: float, thickness: float,
                        material: Material) -> Array:
    """Axial compression [N] at which a fixed-free link buckles, pi^2 E I_min / (2 L)^2."""
    i_min = min(width * thickness**3, thickness * width**3) / 12.0
    return euler_buckling_load_of(length, material.youngs_modulus * i_min)


def euler_buckling_load_of(length: ArrayLike, least_rigidity: ArrayLike) -> Array:
    """Euler load [N] of a fixed-free column, ``pi^2 E I_min / (2 L)^2``, any section.

    Elastic, slender columns: valid while the critical stress P_cr / A stays below the
    proportional limit (about half the yield of aluminium; the links here are many
    metres long, slenderness 2 L / r in the hundreds, far in the elastic range).
    Short stocky links would need an inelastic (Johnson) column curve.

    Args:
        length: L [m].
        least_rigidity: E I_min [N m^2].
    """
    L = np.asarray(length, dtype=float)
    return math.pi**2 * np.asarray(least_rigidity, dtype=float) / (2.0 * L) ** 2
