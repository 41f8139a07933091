"""Cheap lower bounds on the distance between collision shapes, over many poses at once.

The 3-D collision check (:mod:`pipeweld.robot.collision`) asks coal for the exact
distance of a pair of bodies only at the samples where it can matter: where a lower
bound says the pair may be within its margin, or closer than the closest exact distance
found so far. The bounds here are vectorised over the samples and hold for every pose:

* the distance between the shapes' world axis-aligned bounding boxes (tight for flat
  bodies in parallel planes, e.g. links in different layers, and for the floor);
* the distance between enclosing capsules: the shape's long axis as a segment, and the
  radius of the smallest disk about it that holds its cross-section (tight for bars and
  cylinders at any angle, e.g. a link against the pipe).

A shape's AABB and capsule contain it, so each distance is at most the shapes' own;
the larger of the two is the bound. Only coal's ``Box`` and ``Cylinder`` (local z axis)
are bounded; any other shape gets ``-inf`` (always evaluated exactly).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

#: Subtracted from every bound [m], so that rounding never lifts it above the exact distance.
BOUND_SLACK = 1e-9


@dataclass(frozen=True)
class ShapeBound:
    """What the bounds need of a shape, in its own frame.

    Attributes:
        kind: 'box', 'cylinder' or 'other' (unbounded).
        half_extents: (3,) half sizes along the local axes of a box [m].
        radius: cylinder radius [m] (0 for a box).
        half_length: cylinder half length along local z [m] (0 for a box).
    """

    kind: str
    half_extents: Array
    radius: float = 0.0
    half_length: float = 0.0

    def capsule(self) -> tuple[int, float, float]:
        """The enclosing capsule: (local axis index, half length [m], radius [m])."""
        if self.kind == "cylinder":
            return 2, self.half_length, self.radius
        axis = int(np.argmax(self.half_extents))
        others = np.delete(self.half_extents, axis)
        return axis, float(self.half_extents[axis]), float(np.hypot(*others))


def shape_bound(geometry: Any) -> ShapeBound:
    """The :class:`ShapeBound` of a coal shape (``Box``, ``Cylinder``; others unbounded)."""
    name = type(geometry).__name__
    if name == "Box":
        return ShapeBound("box", np.asarray(geometry.halfSide, dtype=float).copy())
    if name == "Cylinder":
        radius, half = float(geometry.radius), float(geometry.halfLength)
        return ShapeBound("cylinder", np.array([radius, radius, half]), radius, half)
    return ShapeBound("other", np.zeros(3))


def world_aabb(shape: ShapeBound, rotation: Array, position: Array) -> tuple[Array, Array]:
    """World AABB (lower, upper corners), each (N, 3) [m], of the shape at N placements.

    Args:
        shape: the shape.
        rotation: (N, 3, 3) shape-to-world rotations.
        position: (N, 3) shape origins in world [m].
    """
    if shape.kind == "cylinder":
        axis = np.abs(rotation[:, :, 2])  # (N, 3) world components of the local z axis
        half = axis * shape.half_length + shape.radius * np.sqrt(np.clip(1.0 - axis**2, 0, 1))
    else:
        n = len(rotation)
        half = (np.abs(rotation).reshape(3 * n, 3) @ shape.half_extents).reshape(n, 3)
    return position - half, position + half


def aabb_distance(lo1: Array, hi1: Array, lo2: Array, hi2: Array) -> Array:
    """Euclidean distance [m] between axis-aligned boxes, (N,) (0 where they overlap)."""
    gap = np.maximum(np.maximum(lo2 - hi1, lo1 - hi2), 0.0)
    return np.sqrt(np.einsum("ni,ni->n", gap, gap))


def segment_distance_3d(a1: Array, b1: Array, a2: Array, b2: Array) -> Array:
    """Distance [m] between 3-D segments a1-b1 and a2-b2, (N,) (Ericson, sec. 5.1.9).

    Segments of zero length are points; parallel segments are handled.
    """
    d1, d2, r = b1 - a1, b2 - a2, a1 - a2
    a = np.einsum("ni,ni->n", d1, d1)
    e = np.einsum("ni,ni->n", d2, d2)
    f = np.einsum("ni,ni->n", d2, r)
    c = np.einsum("ni,ni->n", d1, r)
    b = np.einsum("ni,ni->n", d1, d2)
    a_ = np.where(a > 0.0, a, 1.0)
    e_ = np.where(e > 0.0, e, 1.0)
    denom = a * e - b * b
    s = np.where(denom > 1e-12 * a_ * e_, np.clip((b * f - c * e) / np.where(
        denom > 0.0, denom, 1.0), 0.0, 1.0), 0.0)
    s = np.where(a > 0.0, s, 0.0)
    t = np.where(e > 0.0, (b * s + f) / e_, 0.0)
    low, high = (t < 0.0) | (e <= 0.0), t > 1.0
    t = np.clip(t, 0.0, 1.0)
    s = np.where(high, np.clip((b - c) / a_, 0.0, 1.0), s)
    s = np.where(low, np.clip(-c / a_, 0.0, 1.0), s)
    s = np.where(a > 0.0, s, 0.0)
    gap = (a1 + s[:, None] * d1) - (a2 + t[:, None] * d2)
    return np.sqrt(np.einsum("ni,ni->n", gap, gap))


def world_capsule(
    shape: ShapeBound, rotation: Array, position: Array
) -> tuple[Array, Array, float]:
    """The enclosing capsule at N placements: segment ends (N, 3), (N, 3) [m], radius [m]."""
    axis, half, radius = shape.capsule()
    offset = rotation[:, :, axis] * half
    return position - offset, position + offset, radius


@dataclass(frozen=True)
class WorldBounds:
    """A shape's enclosing AABB and capsule at N placements (world frame).

    Attributes:
        bounded: False for a shape that is not bounded (its bounds are -inf).
        lower: (N, 3) AABB lower corners [m].
        upper: (N, 3) AABB upper corners [m].
        start: (N, 3) capsule segment starts [m].
        end: (N, 3) capsule segment ends [m].
        radius: capsule radius [m].
    """

    bounded: bool
    lower: Array
    upper: Array
    start: Array
    end: Array
    radius: float


def world_bounds(shape: ShapeBound, rotation: Array, position: Array) -> WorldBounds:
    """The :class:`WorldBounds` of ``shape`` at rotations (N, 3, 3) and positions (N, 3)."""
    if shape.kind == "other":
        empty = np.zeros((0, 3))
        return WorldBounds(False, empty, empty, empty, empty, 0.0)
    lower, upper = world_aabb(shape, rotation, position)
    start, end, radius = world_capsule(shape, rotation, position)
    return WorldBounds(True, lower, upper, start, end, radius)


def distance_lower_bound(one: WorldBounds, other: WorldBounds, n: int) -> Array:
    """A lower bound [m] on the distance of two shapes at each of N placements, (N,).

    Returns:
        max(AABB distance, capsule distance) - :data:`BOUND_SLACK`; ``-inf`` when a shape
        is not bounded. Never above the exact distance (negative when they may overlap).
    """
    if not (one.bounded and other.bounded):
        return np.full(n, -np.inf)
    box = aabb_distance(one.lower, one.upper, other.lower, other.upper)
    capsule = segment_distance_3d(one.start, one.end, other.start, other.end)
    return np.maximum(box, capsule - one.radius - other.radius) - BOUND_SLACK
