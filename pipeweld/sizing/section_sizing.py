"""Sizing the link section: buckling factors, and the smallest width or section scale.

The searches rebuild the loads of :func:`pipeweld.sizing.link_loads.link_loads` at
every trial section (heavier links carry more load; the motion's part,
:func:`~pipeweld.sizing.link_loads.arm_motion`, built once) and log-bisect on a metric
that decreases as the section grows: the peak von Mises stress (in-plane and
out-of-plane bending, axial force, shear and torsion), the peak tip deflection,
or minus the lowest buckling factor. To keep them cheap they run on the
samples that bound the metric (:func:`worst_samples`).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.parts.materials import Material
from pipeweld.sizing.beams import euler_buckling_load_of, lateral_buckling_moment_of
from pipeweld.sizing.link_loads import LinkLoads, arm_motion, link_loads
from pipeweld.sizing.out_of_plane import combined_stress

Array = NDArray[np.float64]


def buckling_factors(loads: LinkLoads, lengths: Array) -> tuple[Array, Array]:
    """(5,) lateral-torsional and (5,) Euler buckling factors of links 2..6 [-].

    Lateral: buckling moment / peak |M| over time and length
    (:func:`pipeweld.sizing.beams.lateral_buckling_moment_of` with the weak-axis E I_y
    and G J: narrow solids, and closed tubes, for which it is far above the other
    limits); Euler: buckling load (E I_min, the lesser of both axes) / peak axial
    compression (inf when a link is never compressed). The sections are those of
    ``loads``.
    """
    sec = loads.sections
    lateral = (lateral_buckling_moment_of(lengths, sec.youngs_modulus * sec.i_weak,
                                          sec.shear_modulus * sec.torsion_constant)
               / np.abs(loads.bending_moment).max(axis=(0, 2)))
    compression = np.maximum(0.0, -loads.axial_force.min(axis=(0, 2)))
    i_min = np.minimum(sec.i_strong, sec.i_weak)
    load = euler_buckling_load_of(lengths, sec.youngs_modulus * i_min)
    # compression may be -0.0 (axial force exactly 0, the tip of a hanging link): inf, not -inf
    euler = np.divide(load, compression, out=np.full(5, np.inf), where=compression > 0.0)
    return lateral, euler


def solve_width(metric: Callable[[float], float], limit: float, width: float,
                rel_tol: float = 1e-6) -> float:
    """Smallest width w with ``metric(w) <= limit``, for a metric that decreases with w.

    Log-bisection in [width/1000, width*1000], the loads recomputed at every
    width by ``metric``.

    Args:
        metric: function of the width [m] (e.g. peak stress [Pa]).
        limit: the value to reach.
        width: the current width [m], the centre of the bracket.
        rel_tol: relative tolerance on w.

    Returns:
        The width [m], or ``inf`` when even 1000 times the width does not reach the limit.
    """
    lo, hi = width / 1000.0, width * 1000.0
    if metric(hi) > limit:
        return math.inf
    if metric(lo) <= limit:
        return lo
    while hi / lo > 1.0 + rel_tol:
        mid = math.sqrt(lo * hi)
        lo, hi = (lo, mid) if metric(mid) <= limit else (mid, hi)
    return hi


def worst_samples(stress: Array, tip_norm: Array, keep: int = 64) -> NDArray[np.intp]:
    """Indices of the samples that bound the width search: worst per link and for the tip.

    The loads scale with w the same way at every sample (up to the torch mass and
    the small w^2 rotary-inertia term), so the worst samples at the current
    width stay the worst; a margin of ``keep`` samples per criterion guards that.

    Args:
        stress: (N, 5, S) section stress [Pa].
        tip_norm: (N,) tip deflection magnitude [m].
        keep: samples kept per criterion.

    Returns:
        Sorted unique sample indices.
    """
    per_link = stress.max(axis=2)  # (N, 5)
    idx = [np.argsort(per_link[:, j])[-keep:] for j in range(5)]
    idx.append(np.argsort(tip_norm)[-keep:])
    return np.unique(np.concatenate(idx))


def width_for_stress(q: Array, dq: Array, ddq: Array, cfg: Config, youngs_modulus: float,
                     limit: float) -> float:
    """Smallest width [m] (thickness kept) with the peak von Mises stress <= ``limit`` [Pa].

    The layers keep their places (the thickness, hence the axial pitch, is kept).
    """
    motion = arm_motion(q, dq, ddq, cfg)  # the same at every trial width

    def peak_stress(w: float) -> float:
        loads = link_loads(q, dq, ddq, cfg, w, youngs_modulus, motion=motion)
        return float(combined_stress(loads).von_mises.max())

    return solve_width(peak_stress, limit, cfg.robot.width)


def width_for_deflection(q: Array, dq: Array, ddq: Array, cfg: Config, youngs_modulus: float,
                         limit: float) -> float:
    """Smallest width [m] (thickness kept) with the peak tip deflection <= ``limit`` [m]."""
    motion = arm_motion(q, dq, ddq, cfg)

    def peak_tip_deflection(w: float) -> float:
        tip = link_loads(q, dq, ddq, cfg, w, youngs_modulus, stations=3,
                         motion=motion).tip_deflection_in_world
        return float(np.linalg.norm(tip, axis=-1).max())

    return solve_width(peak_tip_deflection, limit, cfg.robot.width)


def section_scale_for_stability(q: Array, dq: Array, ddq: Array, cfg: Config,
                                material: Material, target: float) -> float:
    """Smallest factor k on both w and t with both buckling factors >= ``target`` [-].

    The aspect of the section is kept and the loads recomputed at k w x k t;
    ``inf`` when even k = 1000 does not reach the target. (Buckling depends on the
    in-plane loads only, so the layers' axial places do not matter here.)
    """
    r = cfg.robot
    lengths = np.asarray(r.lengths)
    motion = arm_motion(q, dq, ddq, cfg)

    def instability(k: float) -> float:  # -(lowest buckling factor), decreases with k
        w, t = k * r.width, k * r.thickness
        loads = link_loads(q, dq, ddq, cfg, w, material.youngs_modulus, None, t, motion=motion)
        lateral, euler = buckling_factors(loads, lengths)
        return -float(min(lateral.min(), euler.min()))

    return solve_width(instability, -target, 1.0)
