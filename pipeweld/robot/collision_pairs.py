"""Which bodies of the workcell the 3-D collision check keeps apart, and by how much.

The bodies are the arm's (:data:`pipeweld.geometry.construction.ARM_BODIES`: the plinth
column = URDF ``link1``, links 2..6 and the torch) and the workcell's fixed ``pipe`` and
``floor``. Every pair of them is checked except the pairs that touch by design: those
joined at a joint or rigidly (:data:`pipeweld.geometry.construction.JOINED`), the column
standing on the floor, and the pipe and floor, which do not move.

Each pair's margin is a body-surface distance (what coal measures):

* with the pipe: ``planner.clearance_margin``, or ``planner.torch_margin`` for the torch;
* with the floor: ``planner.floor_margin``;
* two arm bodies that share a plane (:attr:`ArmLayout.in_plane_pairs`): the column and a
  link ``planner.plinth_margin``, the column and the torch the larger of
  ``planner.plinth_margin`` and ``planner.torch_margin`` (the planner's own rule,
  :func:`~pipeweld.geometry.construction.in_plane_margin`), the torch and a link
  ``planner.torch_margin``, two links ``planner.link_margin``;
* two arm bodies in different layers: ``construction.gap``, the axial gap between
  neighbouring layers, or the axial clearance the layout leaves between the two bodies
  when that is smaller (a torch wider than a layer); a distance below it means a body is
  not in its layer.
"""

from __future__ import annotations

from dataclasses import dataclass

from pipeweld.config.job_config import Config
from pipeweld.geometry.construction import (
    ARM_BODIES,
    JOINED,
    ArmLayout,
    arm_layout,
    in_plane_margin,
)

#: The checked bodies, in report order.
BODIES = (*ARM_BODIES, "pipe", "floor")
#: The URDF link of each body (the plinth column is link 1, the plinth carriage).
BODY_LINKS = {"column": "link1", **{b: b for b in BODIES if b != "column"}}
#: Pairs that touch by design and are never checked (in :data:`BODIES` order).
UNCHECKED = JOINED | {("column", "floor"), ("pipe", "floor")}


@dataclass(frozen=True)
class PairSpec:
    """A pair of bodies to keep apart.

    Attributes:
        a: first body (earlier in :data:`BODIES`).
        b: second body.
        margin: smallest allowed surface distance [m].
        source: where the margin comes from (a config key, or a rule of them).
        in_plane: True when the construction puts both bodies in one plane (or either
            is the pipe or the floor).
    """

    a: str
    b: str
    margin: float
    source: str
    in_plane: bool


def _axial_clearance(layout: ArmLayout, a: str, b: str) -> float:
    """Clearance [m] between two arm bodies' extents along y (the joint axes)."""
    ea, eb = layout.body(a), layout.body(b)
    return abs(ea.y_centre - eb.y_centre) - ea.half_depth - eb.half_depth


def _arm_margin(cfg: Config, layout: ArmLayout, a: str, b: str) -> tuple[float, str, bool]:
    """Margin [m], its source and in-plane flag for two arm bodies (a before b)."""
    if (a, b) not in layout.in_plane_pairs:
        gap, axial = cfg.construction.gap, _axial_clearance(layout, a, b)
        if axial < gap:
            return axial, "axial clearance of the layers (< construction.gap)", False
        return gap, "construction.gap (different layers)", False
    margin, source = in_plane_margin(cfg, a, b)
    return margin, source, True


def pair_spec(cfg: Config, layout: ArmLayout, a: str, b: str) -> PairSpec:
    """The :class:`PairSpec` of bodies ``a`` and ``b`` (a before b in :data:`BODIES`)."""
    pl = cfg.planner
    if b == "floor":
        return PairSpec(a, b, pl.floor_margin, "planner.floor_margin", True)
    if b == "pipe":
        if a == "torch":
            return PairSpec(a, b, pl.torch_margin, "planner.torch_margin", True)
        return PairSpec(a, b, pl.clearance_margin, "planner.clearance_margin", True)
    margin, source, in_plane = _arm_margin(cfg, layout, a, b)
    return PairSpec(a, b, margin, source, in_plane)


def collision_pairs(cfg: Config) -> tuple[PairSpec, ...]:
    """Every checked pair of :data:`BODIES` with its margin, in :data:`BODIES` order."""
    layout = arm_layout(cfg)
    return tuple(
        pair_spec(cfg, layout, a, b)
        for i, a in enumerate(BODIES)
        for b in BODIES[i + 1:]
        if (a, b) not in UNCHECKED
    )
