"""One design round: plan the weld with the mounted parts, then size the parts anew.

:func:`evaluate_round` builds the robot model of a configuration (its actuators'
housings and armature, its profiles' inertials), plans the least-torque weld path
(:func:`pipeweld.planning.planner.plan_weld_path`, whose objective uses the same
masses), computes the trajectory's dynamics and asks the sizing for the actuators
(:func:`pipeweld.sizing.actuator_selection.select_actuators`) and the link profiles
(:func:`pipeweld.sizing.profile_selection.select_profiles`) that these loads need.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pipeweld.design.parts_choice import PartsChoice


@dataclass(frozen=True)
class Binding:
    """The constraint that binds, and how far off it is.

    Attributes:
        constraint: what binds, e.g. ``"q2 motor safety factor at speed"``.
        achieved: the best value the catalogue reaches (None when not a number).
        required: the limit (None when not a number).
        unit: unit of both, e.g. ``"-"`` or ``"m"``.
        at_least: True when ``achieved`` must be >= ``required``, False when <=.
        detail: what else to say (the part, the planner's reason ...).
    """

    constraint: str
    achieved: float | None
    required: float | None
    unit: str
    at_least: bool
    detail: str = ""

    @property
    def shortfall(self) -> float | None:
        """How far off, as the factor by which ``achieved`` misses ``required`` (>= 1)."""
        a, r = self.achieved, self.required
        if a is None or r is None:
            return None
        if self.at_least:
            return r / a if a > 0.0 else math.inf
        return a / r if r > 0.0 else math.inf

    def message(self) -> str:
        """One line: the constraint, the values and the factor."""
        text = self.constraint
        if self.achieved is not None and self.required is not None:
            sign = "<" if self.at_least else ">"
            off = self.shortfall
            factor = "" if off is None or not math.isfinite(off) else f", off by {off:.3g}x"
            text += (f": {self.achieved:.4g} {sign} {self.required:.4g}"
                     f"{'' if self.unit in ('', '-') else ' ' + self.unit} required{factor}")
        return text + (f" ({self.detail})" if self.detail else "")

    def to_dict(self) -> dict[str, object]:
        """Plain data for design.json (finite numbers or None)."""
        off = self.shortfall
        return {"constraint": self.constraint, "achieved": self.achieved,
                "required": self.required, "unit": self.unit, "at_least": self.at_least,
                "shortfall": off if off is not None and math.isfinite(off) else None,
                "detail": self.detail, "message": self.message()}


@dataclass(frozen=True)
class RoundEvaluation:
    """What one round's plan and sizing found.

    Attributes:
        picked: the parts the sizing picks for this round's loads.
        ok: every check passes with ``picked`` (for this round's loads).
        binding: the constraint that fails, when not ``ok``.
        peak_efforts: (6,) peak |effort| of q1..q6 along the weld [N, N m].
        moving_mass: mass of the moving links and mounted parts of the model [kg].
        checks: the design criteria for ``picked``, name -> value (e.g.
            ``min_motor_factor``, ``min_link_factor``, ``varying_tip_deflection``).
    """

    picked: PartsChoice
    ok: bool
    binding: Binding | None
    peak_efforts: tuple[float, ...]
    moving_mass: float
    checks: dict[str, float]
