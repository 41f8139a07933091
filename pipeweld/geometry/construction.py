"""The arm's construction along the joint axes: which bodies share a plane.

Every joint axis is parallel to world y, so the arm moves in x-z planes; the
construction (``construction`` section) decides at which y each body lies.

* ``stacked`` (default): link 2 is mounted on the side of the plinth column, and
  link k+1 on the side of link k, each offset along the joint axis by the link
  thickness plus ``construction.gap``, toward ``construction.side``. Link k lies
  in layer k - 2 (y = s (k - 2) p, p = thickness + gap, s = +-1). The column is
  behind link 2 (layer -1, y = -s p) unless ``construction.column: in_plane``,
  where it spans every layer.
* ``coplanar``: every body in the plane y = 0.

The torch is a cylinder coaxial with link 6 (so in its layer, with its radius
along y), ending at the nozzle, ``torch.stickout`` short of the electrode tip;
the seam plane (the pipe's weld plane) is the plane of link 6.

Two bodies can touch only where their extents along y overlap. Those pairs
(:attr:`ArmLayout.in_plane_pairs`), apart from bodies joined at a joint, are the
ones the planner must keep apart in the plane, each with its margin (the requirements',
:mod:`pipeweld.planning.requirements`). Margins are body-surface distances (what a 3-D distance
such as coal's measures); the planner works on centre lines, so it subtracts the
bodies' in-plane half-widths (:mod:`pipeweld.geometry.clearance`).
"""

from __future__ import annotations

from dataclasses import dataclass

from pipeweld.config.job_config import Config

#: The bodies of the arm that can collide, in chain order (the torch rides on link 6).
ARM_BODIES = ("column", "link2", "link3", "link4", "link5", "link6", "torch")
#: Pairs joined at a joint or rigidly: they touch by design and are never checked.
JOINED = frozenset(
    {
        ("column", "link2"),
        ("link2", "link3"),
        ("link3", "link4"),
        ("link4", "link5"),
        ("link5", "link6"),
        ("link6", "torch"),
    }
)


@dataclass(frozen=True)
class BodyExtent:
    """Where a body lies across the arm plane, and its half-width within it.

    Attributes:
        name: one of :data:`ARM_BODIES`.
        y_centre: world y of its mid-plane [m].
        half_depth: half its extent along y (the joint axes) [m].
        half_width: half its width in the arm plane, about its centre line [m].
    """

    name: str
    y_centre: float
    half_depth: float
    half_width: float

    def overlaps(self, other: BodyExtent) -> bool:
        """True when the two bodies' extents along y overlap (they can touch in 3-D)."""
        return abs(self.y_centre - other.y_centre) < self.half_depth + other.half_depth


@dataclass(frozen=True)
class ArmLayout:
    """The construction's layout of the arm's bodies along the joint axes.

    Attributes:
        kind: 'stacked' or 'coplanar'.
        pitch: axial distance between neighbouring link layers [m] (0 when coplanar).
        side: +1 or -1, the world-y direction in which the layers follow each other.
        bodies: the extents, in :data:`ARM_BODIES` order.
        in_plane_pairs: pairs of body names that share a plane and are not joined,
            in :data:`ARM_BODIES` order: the pairs the planner keeps apart in the plane.
    """

    kind: str
    pitch: float
    side: float
    bodies: tuple[BodyExtent, ...]
    in_plane_pairs: tuple[tuple[str, str], ...]

    def body(self, name: str) -> BodyExtent:
        """The extent of body ``name``."""
        for b in self.bodies:
            if b.name == name:
                return b
        raise KeyError(name)

    @property
    def seam_y(self) -> float:
        """World y of the electrode tip and of the seam (the plane of link 6) [m]."""
        return self.body("link6").y_centre

    def joint_axial_offset(self, link: int) -> float:
        """World-y offset [m] of link ``link`` (2..6) from the previous link (link 1 = plinth).

        Link 2 lies on joint 2's plane (offset 0); each next link one pitch further.
        """
        return 0.0 if link == 2 else self.side * self.pitch

    def link_pairs(self) -> tuple[tuple[int, int], ...]:
        """The in-plane pairs of links, as (k, j) link numbers with k < j."""
        return tuple(
            (int(a[4:]), int(b[4:]))
            for a, b in self.in_plane_pairs
            if a.startswith("link") and b.startswith("link")
        )


def arm_layout(cfg: Config) -> ArmLayout:
    """Lay out the arm's bodies along the joint axes as the construction says.

    Args:
        cfg: the configuration (``construction``, ``torch`` and the link section).

    Returns:
        The layout; y is measured from the plane of joint 2 (link 2's mid-plane).
    """
    c, r, t = cfg.construction, cfg.robot, cfg.torch
    side = 1.0 if c.side == "+y" else -1.0
    pitch = r.thickness + c.gap if c.kind == "stacked" else 0.0
    half_t = 0.5 * r.thickness
    links = [
        BodyExtent(f"link{k}", side * (k - 2) * pitch, half_t, 0.5 * r.width) for k in range(2, 7)
    ]
    if c.column_in_plane:
        lo, hi = sorted((links[0].y_centre, links[-1].y_centre))
        column = BodyExtent("column", 0.5 * (lo + hi), 0.5 * (hi - lo) + half_t, 0.5 * r.width)
    else:
        behind = -side * max(pitch, r.thickness + c.gap)
        column = BodyExtent("column", behind, half_t, 0.5 * r.width)
    torch = BodyExtent("torch", links[-1].y_centre, t.radius, t.radius)
    bodies = (column, *links, torch)
    pairs = tuple(
        (a.name, b.name)
        for i, a in enumerate(bodies)
        for b in bodies[i + 1 :]
        if (a.name, b.name) not in JOINED and a.overlaps(b)
    )
    return ArmLayout(kind=c.kind, pitch=pitch, side=side, bodies=bodies, in_plane_pairs=pairs)


def torch_span(cfg: Config) -> tuple[float, float]:
    """Distances [m] from the electrode tip back along link 6 to the torch's nozzle and end."""
    t = cfg.torch
    return t.stickout, t.stickout + t.length


def link6_body_length(cfg: Config) -> float:
    """Length [m] of link 6's bar, from joint 6 to the back of the torch (> 0 for valid configs)."""
    return cfg.robot.link_lengths[4] - torch_span(cfg)[1]
