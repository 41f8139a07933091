"""Closed forms for a link as a rectangular beam: cantilever end deflection, buckling.

A link is a w x t rectangle (w in the arm plane, the bending direction; t along
the joint axes), clamped at its inner joint and free at the outer end. In the
arm plane it bends about its strong axis (``I = t w^3 / 12``); out of the plane
it may buckle about its weak axis ``I_y = w t^3 / 12``: lateral-torsional
buckling under the in-plane bending moment, and Euler buckling under axial
compression. Arrays broadcast; SI units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.materials import Material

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
    """Saint-Venant torsion constant J of a w x t rectangle, t <= w [m^4] (Roark, thin-wall)."""
    a, b = max(width, thickness), min(width, thickness)
    return a * b**3 / 3.0 * (1.0 - 0.63 * b / a + 0.052 * (b / a) ** 5)


def lateral_buckling_moment(length: ArrayLike, width: float, thickness: float,
                            material: Material) -> Array:
    """Root bending moment [N m] at which a link buckles sideways (lateral-torsional).

    The link is a cantilever clamped at its inner joint against every motion but
    the joint rotation, free at the outer end, bent in the arm plane about its
    strong axis; it buckles out of the plane, bending about the weak axis
    (``I_y = w t^3 / 12``) and twisting (``G J``).
    """
    L = np.asarray(length, dtype=float)
    e = material.youngs_modulus
    g = e / (2.0 * (1.0 + material.poisson_ratio))
    iy = width * thickness**3 / 12.0
    gj = g * torsion_constant(width, thickness)
    return LATERAL_BUCKLING_COEFFICIENT * np.sqrt(e * iy * gj) / L


def euler_buckling_load(length: ArrayLike, width: float, thickness: float,
                        material: Material) -> Array:
    """Axial compression [N] at which a fixed-free link buckles, pi^2 E I_min / (2 L)^2."""
    L = np.asarray(length, dtype=float)
    i_min = min(width * thickness**3, thickness * width**3) / 12.0
    return math.pi**2 * material.youngs_modulus * i_min / (2.0 * L) ** 2
