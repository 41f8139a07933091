"""Which bodies of the workcell the 3-D collision check keeps apart, and by how much.

The bodies are the arm's (:data:`pipeweld.geometry.construction.ARM_BODIES`: the plinth
column = URDF ``link1``, links 2..6 and the torch) and the workcell's fixed ``pipe`` and
``floor``. Every pair of them is checked except the pairs that touch by design: those
joined at a joint or rigidly (:data:`pipeweld.geometry.construction.JOINED`), the column
standing on the floor, and the pipe and floor, which do not move.

Each pair's margin is a body-surface distance (what coal measures):

* with the pipe, with the floor, and between two arm bodies that share a plane
  (:attr:`ArmLayout.in_plane_pairs`): the margin the caller gives for the pair, the
  weld requirements' (:func:`pipeweld.planning.requirements.requirement_set.workcell_pairs`);
* two arm bodies in different layers: ``construction.gap``, the axial gap between
  neighbouring layers, or the axial clearance the layout leaves between the two bodies
  when that is smaller (a torch wider than a layer); a distance below it means a body is
  not in its layer.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from pipeweld.config.job_config import Config
from pipeweld.geometry.construction import (
    ARM_BODIES,
    JOINED,
    ArmLayout,
    arm_layout,
)

#: The margin [m] of two bodies that share a plane (or of a body and the pipe or the
#: floor), and the config key(s) it comes from.
PairMargin = Callable[[str, str], tuple[float, str]]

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


def _layer_margin(cfg: Config, layout: ArmLayout, a: str, b: str) -> tuple[float, str]:
    """Margin [m] and its source for two arm bodies in different layers (a before b)."""
    gap, axial = cfg.construction.gap, _axial_clearance(layout, a, b)
    if axial < gap:
        return axial, "axial clearance of the layers (< construction.gap)"
    return gap, "construction.gap (different layers)"


def pair_spec(cfg: Config, layout: ArmLayout, a: str, b: str, margin_of: PairMargin) -> PairSpec:
    """The :class:`PairSpec` of bodies ``a`` and ``b`` (a before b in :data:`BODIES`).

    Args:
        cfg: the configuration (construction).
        layout: its arm layout.
        a: first body.
        b: second body.
        margin_of: the margin of a pair in one plane or with the pipe or the floor.
    """
    if b in ("pipe", "floor") or (a, b) in layout.in_plane_pairs:
        margin, source = margin_of(a, b)
        return PairSpec(a, b, margin, source, True)
    margin, source = _layer_margin(cfg, layout, a, b)
    return PairSpec(a, b, margin, source, False)


def collision_pairs(cfg: Config, margin_of: PairMargin) -> tuple[PairSpec, ...]:
    """Every checked pair of :data:`BODIES` with its margin, in :data:`BODIES` order.

    Args:
        cfg: the configuration (construction).
        margin_of: the margin of a pair in one plane or with the pipe or the floor.
    """
    layout = arm_layout(cfg)
    return tuple(
        pair_spec(cfg, layout, a, b, margin_of)
        for i, a in enumerate(BODIES)
        for b in BODIES[i + 1:]
        if (a, b) not in UNCHECKED
    )
