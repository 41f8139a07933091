"""Clearance of the arm from its obstacles, and its winding about the pipe (vectorised).

Links are the centre-line segments between consecutive joints (the margins
must cover the half-width of the links). The obstacles, in the arm plane:

* the pipe: a disk of radius R about its centre, an obstacle to links 2..5
  (link 6 lies on a radius of the pipe and ends at the standoff by construction);
* the floor z = 0: an obstacle to every joint and link;
* the plinth column: the segment x = 0, z in [0, q1] below joint 2, an obstacle
  to links 3..6 when it stands in the arm plane (``planner.plinth_obstacle``).

Every function broadcasts over leading axes; points are (..., 2) arrays of
(x, z) in the world frame [m].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]


def point_segment_distance(p: ArrayLike, a: ArrayLike, b: ArrayLike) -> Array:
    """Euclidean distance [m] from points ``p`` to segments ``a``-``b``, shape (...)."""
    p, a, b = (np.asarray(v, dtype=float) for v in (p, a, b))
    abx, abz = b[..., 0] - a[..., 0], b[..., 1] - a[..., 1]
    apx, apz = p[..., 0] - a[..., 0], p[..., 1] - a[..., 1]
    length2 = abx * abx + abz * abz
    return _offset_distance(apx, apz, abx, abz, np.where(length2 > 0.0, length2, 1.0))


def _offset_distance(apx: Array, apz: Array, abx: Array, abz: Array, den: Array) -> Array:
    """Distance [m] from points p to segments a-b, from their parts (shared by callers).

    Args:
        apx: x of p - a [m].
        apz: z of p - a [m].
        abx: x of b - a [m].
        abz: z of b - a [m].
        den: |b - a|^2 where positive, else 1 [m^2].
    """
    t = np.clip((apx * abx + apz * abz) / den, 0.0, 1.0)
    return np.hypot(apx - t * abx, apz - t * abz)


def _cross(u: Array, v: Array) -> Array:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def segments_intersect(a: ArrayLike, b: ArrayLike, c: ArrayLike, d: ArrayLike) -> NDArray[np.bool_]:
    """True where segment a-b crosses or touches segment c-d (2-D), shape (...)."""
    a, b, c, d = (np.asarray(v, dtype=float) for v in (a, b, c, d))
    d1 = _cross(b - a, c - a)
    d2 = _cross(b - a, d - a)
    d3 = _cross(d - c, a - c)
    d4 = _cross(d - c, b - c)
    return (d1 * d2 <= 0.0) & (d3 * d4 <= 0.0)


def segment_segment_distance(a: ArrayLike, b: ArrayLike, c: ArrayLike, d: ArrayLike) -> Array:
    """Distance [m] between 2-D segments a-b and c-d (0 where they intersect), shape (...)."""
    dist = np.minimum(
        np.minimum(point_segment_distance(a, c, d), point_segment_distance(b, c, d)),
        np.minimum(point_segment_distance(c, a, b), point_segment_distance(d, a, b)),
    )
    return np.where(segments_intersect(a, b, c, d), 0.0, dist)


def subtended_angle(a: ArrayLike, b: ArrayLike, centre: ArrayLike) -> Array:
    """Signed angle [rad] in (-pi, pi] swept about ``centre`` going from point a to point b."""
    a, b, centre = (np.asarray(v, dtype=float) for v in (a, b, centre))
    ra, rb = a - centre, b - centre
    return np.arctan2(_cross(ra, rb), ra[..., 0] * rb[..., 0] + ra[..., 1] * rb[..., 1])


@dataclass(frozen=True)
class ChainClearance:
    """Clearances of one or many arm configurations.

    Attributes:
        pipe: (..., 4) distance of links 2..5 to the pipe surface [m] (negative inside).
        floor: (..., 6) height above the floor of joints 2..6 and the tip [m]
            (the lowest point of a straight link is one of its ends).
        plinth: (..., 4) distance of links 3..6 to the plinth column [m]; +inf
            when the column is not an obstacle.
    """

    pipe: Array
    floor: Array
    plinth: Array

    @property
    def pipe_min(self) -> Array:
        """(...) smallest distance of links 2..5 to the pipe [m]."""
        return self.pipe.min(axis=-1)

    @property
    def floor_min(self) -> Array:
        """(...) lowest height of the arm above the floor [m]."""
        return self.floor.min(axis=-1)

    @property
    def plinth_min(self) -> Array:
        """(...) smallest distance of links 3..6 to the plinth column [m]."""
        return self.plinth.min(axis=-1)


def pipe_distance(a: ArrayLike, b: ArrayLike, centre: ArrayLike, radius: float) -> Array:
    """Distance [m] of segments a-b to the surface of the disk (negative if they cut it)."""
    return point_segment_distance(centre, a, b) - radius


def column_point_distance(p: ArrayLike, column_height: ArrayLike) -> Array:
    """Distance [m] of points ``p`` to the plinth column x = 0, z in [0, column_height].

    ``column_height`` [m] broadcasts against the points' leading shape.
    """
    p = np.asarray(p, dtype=float)
    pz = p[..., 1]
    return np.hypot(p[..., 0], pz - np.clip(pz, 0.0, np.asarray(column_height, dtype=float)))


def column_distance(
    a: ArrayLike,
    b: ArrayLike,
    column_height: ArrayLike,
    end_distances: tuple[ArrayLike, ArrayLike] | None = None,
) -> Array:
    """Distance [m] of segments a-b to the plinth column x = 0, z in [0, column_height].

    ``column_height`` [m] broadcasts against the segments' leading shape.

    Specialised segment-to-segment distance for the vertical column: zero where
    the segment crosses x = 0 within the column, else the least of the ends'
    distances to the column and the column ends' distances to the segment.

    Args:
        a: (..., 2) first ends [m].
        b: (..., 2) second ends [m].
        column_height: top of the column [m].
        end_distances: :func:`column_point_distance` of a and of b, broadcastable to the
            segments' shape, when the caller has them (consecutive links share a joint);
            None: computed here.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    h = np.asarray(column_height, dtype=float)  # broadcastable to the segments' shape
    ax, az, bx, bz = a[..., 0], a[..., 1], b[..., 0], b[..., 1]
    if end_distances is None:
        da, db = column_point_distance(a, h), column_point_distance(b, h)
    else:
        da, db = (np.asarray(d, dtype=float) for d in end_distances)
    # The column ends (0, h) and (0, 0) to the segment, as point_segment_distance
    # computes them, with the segment's terms computed once for both ends.
    abx, abz = bx - ax, bz - az
    length2 = abx * abx + abz * abz
    den = np.where(length2 > 0.0, length2, 1.0)
    apx = 0.0 - ax
    dt = _offset_distance(apx, h - az, abx, abz, den)
    d0 = _offset_distance(apx, 0.0 - az, abx, abz, den)
    dist = np.minimum(np.minimum(da, db), np.minimum(dt, d0))
    crosses = (ax * bx <= 0.0) & (abx != 0.0)
    t = np.where(abx != 0.0, -ax / np.where(abx != 0.0, abx, 1.0), 0.0)
    zc = az + t * abz
    inside = crosses & (zc >= 0.0) & (zc <= h)
    return np.where(inside, 0.0, dist)


def chain_clearance(
    joints_in_world: ArrayLike,
    pipe_centre_in_world: ArrayLike,
    pipe_radius: float,
    column_height: ArrayLike | None,
) -> ChainClearance:
    """Clearances of the arm from the pipe, the floor and (optionally) the plinth column.

    Args:
        joints_in_world: (..., 6, 2) joints 2..6 and the tip, as
            :attr:`pipeweld.geometry.kinematics.PlanarPose.joint_positions_in_world`.
        pipe_centre_in_world: (2,) x, z of the pipe centre [m].
        pipe_radius: R [m].
        column_height: (...) or scalar height of the column top (= q1) [m], or
            None when the column is not an obstacle.

    Returns:
        Per-link clearances.
    """
    pts = np.asarray(joints_in_world, dtype=float)
    centre = np.asarray(pipe_centre_in_world, dtype=float)
    pipe = pipe_distance(pts[..., 0:4, :], pts[..., 1:5, :], centre, pipe_radius)
    floor = pts[..., 1].copy()
    if column_height is None:
        plinth = np.full(pts.shape[:-2] + (4,), np.inf)
    else:
        h = np.broadcast_to(np.asarray(column_height, dtype=float), pts.shape[:-2])
        plinth = column_distance(pts[..., 1:5, :], pts[..., 2:6, :], h[..., None])
    return ChainClearance(pipe=pipe, floor=floor, plinth=plinth)


def chain_winding(joints_in_world: ArrayLike, pipe_centre_in_world: ArrayLike) -> Array:
    """Angle [rad] the chain joint 2 -> joint 6 sweeps about the pipe centre, shape (...).

    The sum of the signed angles each link 2..5 subtends at the centre. It is
    continuous while no link crosses the centre, and equals (angle of joint 6)
    - (angle of joint 2) modulo 2 pi. Its multiple of 2 pi counts how the arm is
    wound about the pipe.
    """
    pts = np.asarray(joints_in_world, dtype=float)
    return subtended_angle(pts[..., 0:4, :], pts[..., 1:5, :], pipe_centre_in_world).sum(axis=-1)
