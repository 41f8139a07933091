"""Clearance of the arm from its obstacles, and its winding about the pipe (vectorised).

Links are centre-line segments between consecutive joints, widened by half the
link width; clearances are body-surface distances (what a 3-D check such as
coal's measures). The obstacles, in the arm plane:

* the pipe: a disk of radius R about its centre, an obstacle to links 2..5
  (link 6 and the torch lie on a radius of the pipe and end short of it by
  construction: the nozzle at ``weld.standoff + torch.stickout``);
* the floor z = 0: an obstacle to every joint and link;
* the bodies that share a plane with each other (:mod:`pipeweld.geometry.construction`):
  links, the torch (its axis widened by its radius) and the plinth column (the
  segment x = 0, z in [0, q1] below joint 2, widened by half its width) when it
  stands in the links' planes.

Every function broadcasts over leading axes; points are (..., 2) arrays of
(x, z) in the world frame [m].
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.geometry.construction import arm_layout, torch_span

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


def segment_segment_distance(a: ArrayLike, b: ArrayLike, c: ArrayLike, d: ArrayLike) -> Array:
    """Distance [m] between 2-D segments a-b and c-d (0 where they intersect), shape (...)."""
    dist = np.minimum(
        np.minimum(point_segment_distance(a, c, d), point_segment_distance(b, c, d)),
        np.minimum(point_segment_distance(c, a, b), point_segment_distance(d, a, b)),
    )
    # A proper crossing has distance 0; touching and collinear overlaps have an end on the
    # other segment, so the ends' distances are 0 already (collinear apart: not crossing).
    return np.where(_segments_cross(a, b, c, d), 0.0, dist)


def _segments_cross(a: ArrayLike, b: ArrayLike, c: ArrayLike, d: ArrayLike) -> NDArray[np.bool_]:
    a, b, c, d = (np.asarray(v, dtype=float) for v in (a, b, c, d))
    d1 = _cross(b - a, c - a)
    d2 = _cross(b - a, d - a)
    d3 = _cross(d - c, a - c)
    d4 = _cross(d - c, b - c)
    return (d1 * d2 < 0.0) & (d3 * d4 < 0.0)


def subtended_angle(a: ArrayLike, b: ArrayLike, centre: ArrayLike) -> Array:
    """Signed angle [rad] in (-pi, pi] swept about ``centre`` going from point a to point b."""
    a, b, centre = (np.asarray(v, dtype=float) for v in (a, b, centre))
    ra, rb = a - centre, b - centre
    return np.arctan2(_cross(ra, rb), ra[..., 0] * rb[..., 0] + ra[..., 1] * rb[..., 1])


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


@dataclass(frozen=True)
class ObstacleModel:
    """What the arm is kept away from in its plane, and the margins of its in-plane pairs.

    Distances are body-surface distances, as a 3-D distance measures them: a link is
    its centre line widened by ``half_width``, the column the line x = 0, z in [0, q1]
    widened by ``column_half_width``, the torch its axis widened by ``torch_radius``.

    Attributes:
        pipe_centre: (2,) x, z of the pipe centre [m].
        pipe_radius: R [m].
        half_width: half the links' width in the arm plane [m].
        column_half_width: half the column's width in the arm plane [m].
        torch_radius: the torch body's radius [m].
        torch_span: distances from the tip back along link 6 to the nozzle and to the
            torch's back end [m]; link 6's bar ends at the back end.
        pairs: the pairs of bodies that share a plane (``column``, ``link2``..``link6``,
            ``torch``), from :func:`pipeweld.geometry.construction.arm_layout`.
        pair_margins: (P,) the surface margin of each pair [m].

    The margins to the pipe and the floor are the requirements'
    (:mod:`pipeweld.planning.requirements`).
    """

    pipe_centre: Array
    pipe_radius: float
    half_width: float
    column_half_width: float
    torch_radius: float
    torch_span: tuple[float, float]
    pairs: tuple[tuple[str, str], ...]
    pair_margins: Array

    def half_width_of(self, body: str) -> float:
        """In-plane half-width [m] of a body."""
        if body == "torch":
            return self.torch_radius
        return self.column_half_width if body == "column" else self.half_width


def obstacle_model(cfg: Config, pair_margin: Callable[[str, str], float]) -> ObstacleModel:
    """The obstacles of ``cfg``: pipe, floor, and the pairs its construction sets.

    Args:
        cfg: the configuration (pipe, link width, torch, construction).
        pair_margin: the surface margin [m] of two in-plane bodies, by name (the
            requirements': :mod:`pipeweld.planning.requirements.requirement_set`).
    """
    layout = arm_layout(cfg)
    margins = [pair_margin(a, b) for a, b in layout.in_plane_pairs]
    return ObstacleModel(
        pipe_centre=np.array([cfg.pipe.distance, cfg.pipe.centre_height]),
        pipe_radius=cfg.pipe.radius,
        half_width=0.5 * cfg.robot.width,
        column_half_width=layout.body("column").half_width,
        torch_radius=cfg.torch.radius,
        torch_span=torch_span(cfg),
        pairs=layout.in_plane_pairs,
        pair_margins=np.asarray(margins, dtype=float),
    )


def body_segments(
    points: Sequence[ArrayLike], torch: tuple[float, float]
) -> dict[str, tuple[Array, Array]]:
    """Centre-line segments of links 2..6 and the torch from joints 2..6 and the tip.

    Args:
        points: six (..., 2) arrays, joints 2..6 and the tip [m], broadcastable.
        torch: :attr:`ObstacleModel.torch_span` [m].

    Returns:
        Body name -> (start, end) arrays; link 6 ends where the torch begins.
    """
    j2, j3, j4, j5, j6, tip = (np.asarray(p, dtype=float) for p in points)
    axis = tip - j6
    norm = np.hypot(axis[..., 0], axis[..., 1])[..., None]
    axis = axis / np.where(norm > 0.0, norm, 1.0)
    nozzle, back = tip - torch[0] * axis, tip - torch[1] * axis
    return {
        "link2": (j2, j3), "link3": (j3, j4), "link4": (j4, j5), "link5": (j5, j6),
        "link6": (j6, back), "torch": (back, nozzle),
    }  # fmt: skip


def pair_clearances(
    model: ObstacleModel, segments: dict[str, tuple[Array, Array]], column_height: ArrayLike | None
) -> list[Array]:
    """Surface distance [m] of each in-plane pair, each at its own broadcast shape.

    Args:
        model: the obstacles.
        segments: from :func:`body_segments`.
        column_height: top of the column (q1) [m], needed when a pair holds the column.
    """
    out = []
    for a, b in model.pairs:
        widths = model.half_width_of(a) + model.half_width_of(b)
        if a == "column":
            if column_height is None:
                raise ValueError("the column height is needed for a column pair")
            dist = column_distance(*segments[b], column_height)
        else:
            dist = segment_segment_distance(*segments[a], *segments[b])
        out.append(dist - widths)
    return out


@dataclass(frozen=True)
class ChainClearance:
    """Surface clearances of one or many arm configurations.

    Attributes:
        pipe: (..., 4) distance of links 2..5 to the pipe surface [m] (negative inside).
        floor: (..., 6) height above the floor of the links at joints 2..6 and the tip,
            less the links' half-width [m] (the lowest point of a straight link is at
            one of its ends).
        pairs: (..., P) surface distance of each in-plane pair of
            :attr:`ObstacleModel.pairs` [m].
        pair_margins: (P,) their margins [m].
        column_pairs: (P,) True where the pair holds the plinth column.
    """

    pipe: Array
    floor: Array
    pairs: Array
    pair_margins: Array
    column_pairs: NDArray[np.bool_]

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
        """(...) smallest distance of a body to the plinth column [m] (+inf: none shares it)."""
        return _masked_min(self.pairs, self.column_pairs)

    @property
    def pair_slack_min(self) -> Array:
        """(...) least distance less margin of the pairs without the column [m] (+inf: none)."""
        return _masked_min(self.pairs - self.pair_margins, ~self.column_pairs)


def _masked_min(values: Array, mask: NDArray[np.bool_]) -> Array:
    if not mask.any():
        return np.full(values.shape[:-1], np.inf)
    return values[..., mask].min(axis=-1)


def chain_clearance(
    joints_in_world: ArrayLike, model: ObstacleModel, column_height: ArrayLike | None
) -> ChainClearance:
    """Clearances of the arm from the pipe, the floor and every body it shares a plane with.

    Args:
        joints_in_world: (..., 6, 2) joints 2..6 and the tip, as
            :attr:`pipeweld.geometry.kinematics.PlanarPose.joint_positions_in_world`.
        model: the obstacles (:func:`obstacle_model`).
        column_height: (...) or scalar height of the column top (= q1) [m]; needed when
            the column shares a plane with the arm.

    Returns:
        Per-body surface clearances.
    """
    pts = np.asarray(joints_in_world, dtype=float)
    pipe = pipe_distance(pts[..., 0:4, :], pts[..., 1:5, :], model.pipe_centre, model.pipe_radius)
    floor = pts[..., 1] - model.half_width
    points = [pts[..., k, :] for k in range(6)]
    h = None if column_height is None else np.broadcast_to(column_height, pts.shape[:-2])
    pairs = pair_clearances(model, body_segments(points, model.torch_span), h)
    shape = pts.shape[:-2] + (len(pairs),)
    stacked = np.stack(pairs, axis=-1) if pairs else np.zeros(shape)
    return ChainClearance(
        pipe=pipe - model.half_width,
        floor=floor,
        pairs=stacked,
        pair_margins=model.pair_margins,
        column_pairs=np.array([a == "column" for a, _ in model.pairs], dtype=bool),
    )


def chain_winding(joints_in_world: ArrayLike, pipe_centre_in_world: ArrayLike) -> Array:
    """Angle [rad] the chain joint 2 -> joint 6 sweeps about the pipe centre, shape (...).

    The sum of the signed angles each link 2..5 subtends at the centre. It is
    continuous while no link crosses the centre, and equals (angle of joint 6)
    - (angle of joint 2) modulo 2 pi. Its multiple of 2 pi counts how the arm is
    wound about the pipe.
    """
    pts = np.asarray(joints_in_world, dtype=float)
    return subtended_angle(pts[..., 0:4, :], pts[..., 1:5, :], pipe_centre_in_world).sum(axis=-1)
