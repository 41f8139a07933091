"""One design round: plan the weld with the mounted parts, then size the parts anew.

:func:`evaluate_round` builds the robot model of a configuration (its actuators'
housings and armature, its profiles' inertials), plans the least-torque weld path
(:func:`pipeweld.planning.planner.plan_weld_path`, whose objective uses the same
masses), computes the trajectory's dynamics and asks the sizing for the actuators
(:func:`pipeweld.sizing.actuator_selection.select_actuators`) and the link profiles
(:func:`pipeweld.sizing.profile_selection.select_profiles`) that these loads need.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from pipeweld.config.job_config import Config
from pipeweld.design.parts_choice import PartsChoice
from pipeweld.design.summary_types import BindingSummary
from pipeweld.motion.loaded_motion import LoadedMotion
from pipeweld.motion.time_law import time_law_from_config
from pipeweld.motion.trajectory import WeldTrajectory, joint_trajectory, weld_trajectory
from pipeweld.parts.actuators import parse_actuator
from pipeweld.parts.profiles import get_profile
from pipeweld.planning.planner import plan_weld_path
from pipeweld.robot.mass_properties import mass_properties
from pipeweld.robot.model import load_model
from pipeweld.sizing.actuator_selection import ActuatorSelection, select_actuators
from pipeweld.sizing.actuator_selection import Binding as ActuatorBinding
from pipeweld.sizing.profile_selection import ProfileSelection, select_profiles
from pipeweld.sizing.structural_limits import VARYING_DEFLECTION, Shortfall, StructuralLimits
from pipeweld.sizing.structure import StructureCheck, check_structure

if TYPE_CHECKING:
    import pinocchio as pin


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

    def to_dict(self) -> BindingSummary:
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
        binding: the constraint that fails by the largest factor, when not ``ok``.
        peak_efforts: (6,) peak |effort| of q1..q6 along the weld [N, N m].
        moving_mass: mass of the moving links and mounted parts of the model [kg].
        checks: the design criteria for ``picked``, name -> value (the keys of
            :func:`design_limits`, and the parts' masses ``actuators_mass``,
            ``profiles_mass`` [kg]).
        failures: every failing constraint (one per joint without a fitting actuator, and
            the profile search's), the binding one among them.
        trajectory: the round's weld trajectory, with its dynamics (None in tests).
        model: the round's ``pin.Model`` (its parts mounted; None in tests).
    """

    picked: PartsChoice
    ok: bool
    binding: Binding | None
    peak_efforts: tuple[float, ...]
    moving_mass: float
    checks: dict[str, float]
    failures: tuple[Binding, ...] = ()
    trajectory: WeldTrajectory | None = None
    model: pin.Model | None = None


def _off(b: Binding) -> float:
    return math.inf if b.shortfall is None else b.shortfall


def worst(failures: list[Binding]) -> Binding | None:
    """The failure that is off by the largest factor (one without a number first)."""
    return max(failures, key=_off) if failures else None


def mount_parts(cfg: Config, choice: PartsChoice) -> Config:
    """``cfg`` with ``choice`` mounted: its actuators, its profiles and their envelope.

    With profiles, ``robot.width`` x ``robot.thickness`` becomes the largest depth x the
    largest breadth of the five, the envelope the construction stacks and the planner
    clears (:func:`pipeweld.config.job_config.validate_derived` checks every profile fits in it).
    """
    overrides: dict[str, object] = dict(choice.overrides())
    if any(choice.profiles):
        profiles = [get_profile(name) for name in choice.profiles]
        overrides["robot.width"] = max(p.depth for p in profiles)
        overrides["robot.thickness"] = max(p.breadth for p in profiles)
    return cfg.replace(**overrides)


def actuator_mass(name: str) -> float:
    """An actuator's mass [kg] (motor and gearbox), by its ``robot.actuators`` name."""
    return parse_actuator(name).mass


def profile_mass(name: str) -> float:
    """A profile's mass per metre [kg/m]."""
    return get_profile(name).mass_per_metre


def parts_objective(cfg: Config) -> str:
    """How the sizing orders the parts: ``design.objective``, ``mass`` for ``pareto``.

    ``pareto`` is the optimiser's front over the designs; each candidate's loop picks the
    lightest parts.
    """
    return "mass" if cfg.design.objective == "pareto" else cfg.design.objective


def design_limits(cfg: Config) -> dict[str, float]:
    """The limit of each design criterion (the keys of the report's ``CRITERIA``).

    The structural ones are :meth:`StructuralLimits.thresholds`.
    """
    return {
        "motor_factor": cfg.motors.safety_factor,
        "gearbox_factor": 1.0,
        "inertia_ratio": cfg.motors.inertia_ratio_limit,
        **StructuralLimits.from_config(cfg).thresholds(),
    }


def _finite_min(values: ArrayLike) -> float:
    arr = np.asarray(values, dtype=float).reshape(-1)
    arr = arr[np.isfinite(arr)]
    return float(arr.min()) if arr.size else math.inf


def actuator_checks(sel: ActuatorSelection) -> dict[str, float]:
    """The actuator criteria of a selection: least factors, largest inertia ratio."""
    return {
        "motor_factor": _finite_min([j.motor_margin for j in sel.joints]),
        "gearbox_factor": _finite_min([min(j.gearbox_peak_margin, j.gearbox_rated_margin)
                                       for j in sel.joints]),
        "inertia_ratio": float(max(j.inertia_ratio for j in sel.joints)),
    }


def profile_checks(sel: ProfileSelection) -> dict[str, float]:
    """The structural criteria of a selection: least factors, the varying deflection."""
    return sel.factors.values()


def actuator_binding(b: ActuatorBinding) -> Binding:
    """The actuator sizing's binding as a design binding (what it needs, which part offers what).

    The catalogue's best part when none meets the criterion on its own; else the closest
    actuator, which meets the others less well (no actuator meets every criterion at once).
    """
    closest = (None if b.candidate is None else
               f"the closest actuator, {b.candidate}: others meet this, none every criterion")
    if b.criterion == "inertia_ratio":
        return Binding(f"q{b.joint} load-to-rotor inertia ratio", b.available, b.required,
                       "-", False, closest or "the best actuator of the catalogue")
    if b.criterion == "motor_safety_factor":
        return Binding(f"q{b.joint} motor safety factor", b.available, b.required, "-", True,
                       closest or "the best motor and gearbox of the catalogue")
    unit = "N" if b.joint == 1 else "N m"
    what = "peak" if b.criterion == "gearbox_peak_torque" else "rated"
    return Binding(f"q{b.joint} gearbox {what} output torque", b.available, b.required, unit,
                   True, closest or "the largest rating in the catalogue against the load")


def shortfall_binding(s: Shortfall, detail: str) -> Binding:
    """A structural criterion's shortfall as a design binding."""
    return Binding(s.constraint, s.achieved, s.required, s.unit, s.at_least, detail)


def profile_binding(b: Shortfall) -> Binding:
    """The profile sizing's binding: what misses, and the best the search reaches."""
    return shortfall_binding(b, "the stiffest arm the greedy profile search reaches"
                             if b.criterion == VARYING_DEFLECTION
                             else "the strongest catalogue profile")


def planned_trajectory(cfg: Config, model: pin.Model) -> WeldTrajectory:
    """The least-torque weld of ``cfg`` planned and timed, with its dynamics on ``model``.

    The round's trajectory (:func:`evaluate_round`); deterministic, so that a round whose
    trajectory was dropped (:func:`~pipeweld.design.candidate.light_outcome`) gets the
    same one again.

    Raises:
        InfeasiblePath: when the planner finds no path.
    """
    path = plan_weld_path(cfg)
    law = time_law_from_config(cfg)
    joints = joint_trajectory(path.joint_path, law, law.sample_times(cfg.weld.dt))
    return weld_trajectory(joints, model, cfg)


def evaluate_round(cfg: Config) -> RoundEvaluation:
    """Plan the weld of ``cfg`` (its parts mounted) and size the parts for its loads.

    Raises:
        InfeasiblePath: when the planner finds no path.
    """
    robot = load_model(cfg)
    traj = planned_trajectory(cfg, robot.model)
    loaded = LoadedMotion.of_weld(traj)
    objective = parts_objective(cfg)
    actuators = select_actuators(loaded, cfg, robot.model, objective)
    profiles = select_profiles(loaded, cfg, objective)
    failures = [actuator_binding(j.binding) for j in actuators.joints if j.binding is not None]
    if profiles.binding is not None:
        failures.append(profile_binding(profiles.binding))
    failures.sort(key=_off, reverse=True)
    checks = {**actuator_checks(actuators), **profile_checks(profiles),
              "actuators_mass": actuators.total_mass, "profiles_mass": profiles.total_mass}
    return RoundEvaluation(
        picked=PartsChoice(actuators.names, profiles.names),
        ok=actuators.ok and profiles.ok,
        binding=worst(failures),
        failures=tuple(failures),
        peak_efforts=tuple(float(v) for v in traj.dynamics.peak_effort),
        moving_mass=robot.total_mass,
        checks=checks,
        trajectory=traj,
        model=robot.model,
    )


def structure_failures(structure: StructureCheck) -> list[Binding]:
    """The structural criteria the mounted links miss (:meth:`StructuralLimits.shortfalls`)."""
    return [shortfall_binding(s, "the mounted profiles")
            for s in structure.limits.shortfalls(structure.factors)]


def verify_mounted(cfg: Config, ev: RoundEvaluation) -> RoundEvaluation:
    """Check the parts ``cfg`` mounts on the loads of their own round ``ev``.

    The actuators are checked as the sizing checks a candidate
    (:func:`~pipeweld.sizing.actuator_selection.select_actuators` with ``only``), the
    profiles by the weld job's structural check
    (:func:`~pipeweld.sizing.structure.check_structure`) of those very links.

    Raises:
        ValueError: when ``ev`` holds no trajectory and model (a test's stand-in).
    """
    if ev.trajectory is None or ev.model is None:
        raise ValueError("verify_mounted needs the round's trajectory and model")
    loaded, mounted = LoadedMotion.of_weld(ev.trajectory), tuple(cfg.robot.actuators)
    actuators = select_actuators(loaded, cfg, ev.model, parts_objective(cfg), only=mounted)
    structure = check_structure(loaded, cfg)
    checks = {
        **actuator_checks(actuators),
        **structure.factors.values(),
        "actuators_mass": actuators.total_mass,
        "profiles_mass": float(sum(b.mass for b in mass_properties(cfg).bars)),
    }
    failures = [actuator_binding(j.binding) for j in actuators.joints if j.binding is not None]
    failures += structure_failures(structure)
    failures.sort(key=_off, reverse=True)
    picked = PartsChoice(mounted, tuple(cfg.robot.profiles))
    return dataclasses.replace(ev, picked=picked, ok=not failures, binding=worst(failures),
                               failures=tuple(failures), checks=checks)
