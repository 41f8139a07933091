"""Compiled (numba) measures of links 4 and 5 at the ladder's nodes, node by node.

The planner's ladder evaluates links 4 and 5 at some hundred thousand nodes per elbow
branch (:func:`pipeweld.planning.nodes.evaluate_nodes`); as array code, their pipe
distances and the angles they subtend at the pipe centre take a dozen passes over the
nodes. This kernel computes them in one, with the operations of
:func:`pipeweld.geometry.clearance.pipe_distance` (the centre's distance to a segment:
the projection clipped to the segment, then ``hypot``, less the radius) and
:func:`pipeweld.geometry.clearance.subtended_angle` (``atan2`` of the cross and the dot
product of the ends about the centre) in the same order, so the values agree with
the array code to the last bit (``tests/planning/test_nodes.py`` holds the nodes it
gives to the array evaluation's).

Compiled on first use and cached on disk (``cache=True``), as
:mod:`pipeweld.simulation.chain_kernels`; importing this module compiles nothing.
"""

from __future__ import annotations

import math

import numba
import numpy as np


@numba.njit(cache=True)
def _centre_distance(cx, cz, ax, az, bx, bz):
    """Distance [m] of the point (cx, cz) to the segment a-b (point_segment_distance)."""
    abx, abz = bx - ax, bz - az
    apx, apz = cx - ax, cz - az
    length2 = abx * abx + abz * abz
    den = length2 if length2 > 0.0 else 1.0
    t = min(max((apx * abx + apz * abz) / den, 0.0), 1.0)
    return math.hypot(apx - t * abx, apz - t * abz)


@numba.njit(cache=True)
def _subtended(cx, cz, ax, az, bx, bz):
    """Signed angle [rad] swept about (cx, cz) from a to b (subtended_angle)."""
    rax, raz, rbx, rbz = ax - cx, az - cz, bx - cx, bz - cz
    return math.atan2(rax * rbz - raz * rbx, rax * rbx + raz * rbz)


@numba.njit(cache=True)
def links45_measures(p4, j5, p6, centre, radius, winding23):
    """Pipe distance and winding of links 4 and 5 at K nodes.

    Args:
        p4: (K, 2) joint 4 [m].
        j5: (K, 2) joint 5 [m].
        p6: (K, 2) joint 6 [m].
        centre: (2,) pipe centre [m].
        radius: pipe radius [m].
        winding23: (K,) angle links 2 and 3 subtend at the centre [rad].

    Returns:
        (K,) the smaller distance of links 4 and 5 to the pipe surface [m] (negative where
        a link cuts it), and (K,) the angle links 2..5 subtend at the centre [rad]
        (``winding23`` plus link 4's plus link 5's, in that order).
    """
    k = p4.shape[0]
    pipe = np.empty(k)
    wind = np.empty(k)
    cx, cz = centre[0], centre[1]
    for i in range(k):
        ax, az, bx, bz, ex, ez = p4[i, 0], p4[i, 1], j5[i, 0], j5[i, 1], p6[i, 0], p6[i, 1]
        d4 = _centre_distance(cx, cz, ax, az, bx, bz) - radius
        d5 = _centre_distance(cx, cz, bx, bz, ex, ez) - radius
        pipe[i] = min(d4, d5)
        wind[i] = (winding23[i] + _subtended(cx, cz, ax, az, bx, bz)) + _subtended(
            cx, cz, bx, bz, ex, ez
        )
    return pipe, wind
