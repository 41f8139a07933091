"""The procedure's refusals that need the groove's geometry and the pipe.

:func:`pipeweld.config.procedure_sections.procedure_from_dict` has checked what the
``procedure:`` section alone decides (types, ranges, pass order, sectors). These checks
add the pipe and the groove (:mod:`pipeweld.procedure.groove`): the wall within the pipe,
the beads that fill the groove, layers that rise from pass to pass and stay outside the
bore, and one bead per layer (the planar arm cannot lay beads side by side).
"""

from __future__ import annotations

from pipeweld.config.job_config import Config
from pipeweld.config.procedure_sections import ProcedureConfig
from pipeweld.exceptions import ConfigError
from pipeweld.procedure.groove import (
    cap_width,
    groove_width,
    layer_heights,
    pass_bead_areas,
    pass_radii,
    reinforcement_area,
    total_area,
)

#: Least share of the groove's area (with the reinforcement) the beads must deposit [-].
MIN_FILL = 0.9
_MM2 = 1e6  # [mm^2 / m^2]


def check_procedure(cfg: Config) -> None:
    """Refuse a procedure whose beads do not fit the groove or the arm.

    Nothing to check without ``cfg.procedure``.

    Raises:
        ConfigError: naming ``procedure.joint.wall_thickness`` when the wall is as thick
            as the pipe's radius; ``procedure.passes`` when the beads deposit less than
            90 % of the groove and reinforcement area (both in mm^2); ``procedure.passes[k]``
            when a pass's electrode radius lies inside the bore or not above the pass
            below it, when its layer is wider than ``procedure.max_bead_width``, or when
            the torch nozzle would enter the groove (:func:`check_nozzle_outside_groove`).
    """
    proc = cfg.procedure
    if proc is None:
        return
    t, radius = proc.joint.wall_thickness, cfg.pipe.radius
    if t >= radius:
        raise ConfigError(
            "procedure.joint.wall_thickness", t,
            f"< pipe.radius = {radius:g} m (a pipe with a bore)",
        )
    _check_fill(proc)
    radii = pass_radii(cfg, proc)
    check_pass_radii(radii, radius - t)
    _check_layer_widths(proc)
    check_nozzle_outside_groove(cfg, radii)


def _check_fill(proc: ProcedureConfig) -> None:
    """The beads deposit at least MIN_FILL of the groove's area with the reinforcement."""
    deposit, needed = sum(pass_bead_areas(proc)), total_area(proc.joint)
    if deposit < MIN_FILL * needed:
        raise ConfigError(
            "procedure.passes", [p.name for p in proc.passes],
            f"beads that fill the groove: they deposit {deposit * _MM2:.4g} mm^2 of its "
            f"{needed * _MM2:.4g} mm^2 (with {reinforcement_area(proc.joint) * _MM2:.4g} mm^2 "
            f"of cap reinforcement), at least {MIN_FILL:.0%}",
        )


def check_pass_radii(radii: tuple[float, ...], bore: float) -> None:
    """Each pass's electrode radius outside the bore and above the pass below it.

    Args:
        radii: the electrode tip's radius of each pass, root first [m].
        bore: the bore's radius, R - t [m].

    Raises:
        ConfigError: naming ``procedure.passes[k]`` and its radius.
    """
    for k, r in enumerate(radii):
        where = f"procedure.passes[{k}]"
        if r <= bore:
            raise ConfigError(where, r, f"an electrode radius outside the bore, > {bore:.6g} m")
        if k > 0 and r <= radii[k - 1]:
            raise ConfigError(
                where, r,
                f"an electrode radius above the pass below it ({radii[k - 1]:.6g} m): the "
                "beads below the cap already fill the groove and its reinforcement",
            )


def _check_layer_widths(proc: ProcedureConfig) -> None:
    """Each layer (its top's width; the cap's w_cap) within one bead's width."""
    j = proc.joint
    heights = layer_heights(j, pass_bead_areas(proc))
    for k, (p, h) in enumerate(zip(proc.passes, heights, strict=True)):
        is_cap = k == len(proc.passes) - 1
        width = cap_width(j) if is_cap or h > j.wall_thickness else groove_width(j, h)
        if width > proc.max_bead_width:
            raise ConfigError(
                f"procedure.passes[{k}]", p.name,
                f"a layer at most procedure.max_bead_width = {proc.max_bead_width * 1e3:.4g} mm "
                f"wide: it is {width * 1e3:.4g} mm wide and needs beads side by side, which the "
                "planar arm cannot lay (no weld head yet)",
            )


def check_nozzle_outside_groove(cfg: Config, radii: tuple[float, ...]) -> None:
    """Each pass's torch nozzle ``planner.torch_margin`` outside the groove and its beads.

    The torch points at the pipe axis, so its nozzle is ``torch.stickout`` behind the tip,
    at the radius ``r_k + stickout``. It must clear the pipe's outer surface R (the
    groove's edges) and the top of the layer it welds (``r_k - standoff``) by the margin:
    ``r_k + stickout >= max(R, r_k - standoff) + torch_margin``.

    Args:
        cfg: the configuration (pipe radius, weld.standoff, torch.stickout, margin).
        radii: the electrode tip's radius of each pass, root first [m].

    Raises:
        ConfigError: naming ``procedure.passes[k]`` and its nozzle radius.
    """
    outer, stickout = cfg.pipe.radius, cfg.torch.stickout
    margin = cfg.planner.torch_margin
    for k, r in enumerate(radii):
        nozzle, surface = r + stickout, max(outer, r - cfg.weld.standoff)
        if nozzle < surface + margin:
            raise ConfigError(
                f"procedure.passes[{k}]", nozzle,
                f"a torch nozzle radius >= {surface + margin:.6g} m (planner.torch_margin = "
                f"{margin:g} m outside the groove): the tip at {r:.6g} m plus torch.stickout "
                f"= {stickout:g} m puts the nozzle in the groove; a longer stickout or a "
                "shallower pass",
            )
