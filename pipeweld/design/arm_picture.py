"""plots/best_arm.png of the design folder: the configured arm and the design at their worst poses.

:func:`round_panel` takes a round's weld samples for the figure
(:func:`pipeweld.plots.best_arm.best_arm_figure`): its trajectory's joint coordinates,
efforts and seam angles. A round of ``design --optimize`` comes back from its worker
without its trajectory (:func:`~pipeweld.design.candidate.light_outcome`); its weld is then
planned again from the round's configuration (the planner is deterministic: the same
path). A round the planner refused has no samples: its panel says why.
"""

from __future__ import annotations

from pipeweld.design.evaluation import planned_trajectory
from pipeweld.design.fixed_point import DesignRound
from pipeweld.exceptions import InfeasiblePath
from pipeweld.motion.trajectory import WeldTrajectory
from pipeweld.plots.best_arm import ArmPanel, best_arm_figure
from pipeweld.plots.rendering import figure_bytes
from pipeweld.robot.model import load_model

__all__ = [
    "best_arm_png",
    "round_panel",
    "round_trajectory",
]


def round_trajectory(r: DesignRound) -> WeldTrajectory | str:
    """The round's weld trajectory (planned again when it was dropped), or why there is none."""
    ev = r.evaluation
    if ev is None:
        return f"the planner finds no path: {r.refusal}"
    if ev.trajectory is not None:
        return ev.trajectory
    try:
        return planned_trajectory(r.cfg, load_model(r.cfg).model)
    except InfeasiblePath as exc:  # pragma: no cover - the round planned this very path
        return f"the planner finds no path: {exc}"


def round_panel(title: str, r: DesignRound) -> ArmPanel:
    """The figure's panel of round ``r``: its weld's samples, or the planner's reason."""
    traj = round_trajectory(r)
    if isinstance(traj, str):
        return ArmPanel(title, r.cfg, note=traj)
    return ArmPanel(title, r.cfg, traj.q, traj.dynamics.effort, traj.phi)


def best_arm_png(configured: DesignRound, design: DesignRound) -> bytes:
    """plots/best_arm.png: round 1 of the configured arm beside the design's last round."""
    fig = best_arm_figure(round_panel("configured arm", configured),
                          round_panel("design", design))
    return figure_bytes(fig)
