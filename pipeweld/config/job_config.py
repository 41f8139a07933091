"""Configuration of a pipeweld job, loaded from YAML, validated field by field.

The YAML file (``robot_description/config/paper.yaml`` holds the paper's
robot) has one section per concern. Every value is in SI units. Each section
is a frozen dataclass below; each field declares its check, so that a bad
value fails with a :class:`~pipeweld.exceptions.ConfigError` that names the
dotted field and the value. Every number has a range (docs/configuration.md, "Input limits")
that keeps what is derived from it finite and the geometry meaningful.

:func:`config_from_dict`, which every loaded or overridden configuration passes,
then checks across fields: the pipe within the plinth's travel, finite link
masses, and the work the configuration implies (:mod:`pipeweld.config.workload`:
trajectory samples, RK4 steps, memory, the seam-angle step per sample and RK4's
stability), all before anything is allocated.

Overrides use dotted keys, as on the CLI: ``--set robot.density=1180``.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, get_type_hints

from pipeweld.config.check_sections import (
    DesignConfig,
    JobConfig,
    MotorsConfig,
    StructureConfig,
    VerifyConfig,
)
from pipeweld.config.motion_sections import CycleConfig, ExportConfig, PlannerConfig, WeldConfig
from pipeweld.config.procedure_sections import (
    ProcedureConfig,
    arc_work_bound,
    procedure_from_dict,
)
from pipeweld.config.section_parsing import section_from_dict, section_to_dict
from pipeweld.config.workcell_sections import (
    MAX_TIP_MASS,
    ConstructionConfig,
    PipeConfig,
    RobotConfig,
    TorchConfig,
)
from pipeweld.config.workload import (
    WorkEstimate,
    WorkInputs,
    WorkLimits,
    check_rk4_step,
    check_work,
    estimate_work,
)
from pipeweld.exceptions import ConfigError
from pipeweld.parts.profiles import get_profile


@dataclass(frozen=True)
class Config:
    """A whole pipeweld job configuration."""

    robot: RobotConfig = field(default_factory=RobotConfig)
    pipe: PipeConfig = field(default_factory=PipeConfig)
    weld: WeldConfig = field(default_factory=WeldConfig)
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    construction: ConstructionConfig = field(default_factory=ConstructionConfig)
    torch: TorchConfig = field(default_factory=TorchConfig)
    motors: MotorsConfig = field(default_factory=MotorsConfig)
    structure: StructureConfig = field(default_factory=StructureConfig)
    verify: VerifyConfig = field(default_factory=VerifyConfig)
    export: ExportConfig = field(default_factory=ExportConfig)
    cycle: CycleConfig = field(default_factory=CycleConfig)
    job: JobConfig = field(default_factory=JobConfig)
    design: DesignConfig = field(default_factory=DesignConfig)
    #: The weld procedure (WPS) of a multi-pass weld; None: the single pass of ``weld``.
    procedure: ProcedureConfig | None = None
    name: str = "config"

    @property
    def seam_radius(self) -> float:
        """Radius of the circle traced by the electrode tip, R + standoff [m]."""
        return self.pipe.radius + self.weld.standoff

    def to_dict(self) -> dict[str, Any]:
        """Return the configuration as plain YAML-able data (lists, floats, strings).

        ``procedure`` is included (as nested mappings and lists) only when it is set, so
        that a configuration without one keeps its config.yaml and its digest.
        """
        out: dict[str, Any] = {}
        for f in dataclasses.fields(self):
            if f.name in ("name", "procedure"):
                continue
            section = getattr(self, f.name)
            out[f.name] = {
                g.name: list(v) if isinstance(v := getattr(section, g.name), tuple) else v
                for g in dataclasses.fields(section)
            }
        if self.procedure is not None:
            out["procedure"] = section_to_dict(self.procedure)
        return out

    def replace(self, **overrides: Any) -> Config:
        """Return a copy with dotted-key overrides applied, e.g. ``{"robot.density": 1180}``."""
        data = self.to_dict()
        apply_overrides(data, overrides)
        return config_from_dict(data, name=self.name)


PIPE_PLACEMENTS = ("keep-surface", "keep-centre")


def resize_pipe(cfg: Config, diameter: float, placement: str = "keep-surface") -> Config:
    """Return ``cfg`` for a pipe of another outer diameter.

    What a new pipe size changes (the project's decision): the pipe body's radius,
    and with ``placement="keep-surface"`` (the default) its placement: the pipe
    is laid on the same stand against the same stop, so its bottom and its near
    side keep their place and the centre moves by the change of radius dR, up
    (``pipe.centre_height``) and away from the plinth (``pipe.distance``). The
    plinth height q1 follows the centre height. That keeps the gap between the
    plinth axis and the pipe surface, so ``distance > R + standoff + L6`` stays
    true if it was. ``placement="keep-centre"`` keeps the pipe axis where it is.
    Link lengths never change here; scale them explicitly if wanted.

    Raises:
        ConfigError: on a bad diameter or placement.
    """
    if not (isinstance(diameter, (int, float)) and math.isfinite(diameter) and diameter > 0):
        raise ConfigError("pipe.diameter", diameter, "a finite number > 0")
    if placement not in PIPE_PLACEMENTS:
        raise ConfigError("placement", placement, "one of " + ", ".join(PIPE_PLACEMENTS))
    overrides: dict[str, Any] = {"pipe.diameter": float(diameter)}
    if placement == "keep-surface":
        d_radius = 0.5 * float(diameter) - cfg.pipe.radius
        overrides["pipe.centre_height"] = cfg.pipe.centre_height + d_radius
        overrides["pipe.distance"] = cfg.pipe.distance + d_radius
    return cfg.replace(**overrides)


# --------------------------------------------------------------------------- loading
def config_from_dict(data: Any, name: str = "config") -> Config:
    """Build and validate a :class:`Config` from plain data (as parsed from YAML).

    Missing sections and keys take their defaults; unknown keys are errors. The
    ``procedure`` section is optional: without it ``Config.procedure`` is None.

    Raises:
        ConfigError: on an unknown key or a bad value.
    """
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise ConfigError("<top level>", data, "a mapping of sections")
    sections = {f.name: f for f in dataclasses.fields(Config) if f.name != "name"}
    for key in data:
        if key not in sections:
            raise ConfigError(key, data[key], "a known section: " + ", ".join(sections))
    data = _map_legacy_keys(data)
    hints = get_type_hints(Config)
    kwargs = {
        k: section_from_dict(hints[k], data.get(k), k) for k in sections if k != "procedure"
    }
    procedure = procedure_from_dict(data["procedure"]) if "procedure" in data else None
    cfg = Config(name=name, procedure=procedure, **kwargs)
    validate_geometry(cfg)
    validate_derived(cfg)
    validate_design(cfg)
    validate_steps(cfg)
    return cfg


#: Keys of earlier versions, and the key each now maps to.
LEGACY_KEYS = {"planner.plinth_obstacle": "construction.column (true: in_plane, false: behind)"}


def _map_legacy_keys(data: Mapping[str, Any]) -> Mapping[str, Any]:
    """Map the keys of earlier versions (:data:`LEGACY_KEYS`) onto today's.

    ``planner.plinth_obstacle: true`` (the column stands in the arm plane) is
    ``construction.column: in_plane``; ``false`` (a layered arm) is ``behind``.

    Raises:
        ConfigError: on a legacy value that is not a bool, or that contradicts the new key.
    """
    planner = data.get("planner")
    if not isinstance(planner, Mapping) or "plinth_obstacle" not in planner:
        return data
    value = planner["plinth_obstacle"]
    if not isinstance(value, bool):
        raise ConfigError("planner.plinth_obstacle", value, "true or false")
    place = "in_plane" if value else "behind"
    out = dict(data)
    out["planner"] = {k: v for k, v in planner.items() if k != "plinth_obstacle"}
    construction = out.get("construction") or {}
    if not isinstance(construction, Mapping):
        return out  # the section check names it
    given = construction.get("column", "auto")
    if given not in ("auto", place):
        raise ConfigError(
            "planner.plinth_obstacle",
            value,
            f"consistent with construction.column {given!r} (it maps to {place})",
        )
    out["construction"] = {**construction, "column": place}
    return out


def validate_geometry(cfg: Config) -> None:
    """Cross-field checks that no single field can make.

    Raises:
        ConfigError: when the plinth travel does not contain the pipe height.
    """
    lo, hi = cfg.robot.plinth_travel
    if not lo < hi:
        raise ConfigError("robot.plinth_travel", [lo, hi], "min < max")
    h = cfg.pipe.centre_height
    if not lo <= h <= hi:
        raise ConfigError("pipe.centre_height", h, f"within robot.plinth_travel [{lo}, {hi}]")
    t, l6 = cfg.torch, cfg.robot.link_lengths[4]
    if t.stickout + t.length >= l6:
        raise ConfigError(
            "torch.length", t.length, f"< L6 - torch.stickout = {l6 - t.stickout:.6g} m"
        )
    nozzle_gap = cfg.weld.standoff + t.stickout  # the nozzle face to the pipe surface
    if nozzle_gap < cfg.planner.torch_margin:
        raise ConfigError(
            "torch.stickout",
            t.stickout,
            f">= planner.torch_margin - weld.standoff = "
            f"{cfg.planner.torch_margin - cfg.weld.standoff:.6g} m (the nozzle hits the pipe)",
        )
    if cfg.pipe.centre_height - cfg.pipe.radius <= 0.0:
        raise ConfigError(
            "pipe.centre_height", h, f"above the pipe radius {cfg.pipe.radius} (pipe in the floor)"
        )


def validate_derived(cfg: Config) -> None:
    """Check that the quantities derived from the bounded inputs are finite and positive.

    The field ranges keep link masses below ~1e7 kg and inertias below ~1e11 kg m^2;
    this guards the products themselves (a NaN or inf here would reach the JSON).

    Raises:
        ConfigError: naming the robot field when a link mass or inertia is not finite.
    """
    r = cfg.robot
    plant_mass = r.torch_mass + cfg.verify.payload_error  # the what-if arm's tip payload
    if plant_mass > MAX_TIP_MASS:
        raise ConfigError(
            "verify.payload_error",
            cfg.verify.payload_error,
            f"at most {MAX_TIP_MASS - r.torch_mass:.6g} kg, so that robot.torch_mass plus it "
            f"stays within {MAX_TIP_MASS:.6g} kg",
        )
    _check_profile_envelope(r)
    for i, length in enumerate(r.link_lengths):
        mass = r.link_mass(length)
        inertia = mass * (length * length + r.width * r.width) / 12.0 + r.torch_mass * length**2
        if not (math.isfinite(mass) and mass > 0.0 and math.isfinite(inertia)):
            raise ConfigError(
                f"robot.link_lengths[{i}]",
                length,
                f"a link whose mass density * L * width * thickness is finite and > 0 (got {mass})",
            )


def validate_design(cfg: Config) -> None:
    """Check that the design loop's length-scale range is an interval that holds 1 or not.

    Raises:
        ConfigError: naming ``design.length_scale_range`` when its ends are not increasing.
    """
    lo, hi = cfg.design.length_scale_range
    if not lo < hi:
        raise ConfigError("design.length_scale_range", [lo, hi],
                          "[smallest, largest] with smallest < largest")


def _check_profile_envelope(r: RobotConfig) -> None:
    """Each named profile fits in robot.width x robot.thickness.

    The construction stacks the layers at robot.thickness + gap and the planner clears
    half of robot.width: with profiles these two are the envelope of the sections.
    """
    for i, name in enumerate(r.profiles):
        p = get_profile(name, f"robot.profiles[{i}]")
        if p.depth > r.width * (1 + 1e-9) or p.breadth > r.thickness * (1 + 1e-9):
            raise ConfigError(
                f"robot.profiles[{i}]", name,
                f"a profile within the envelope robot.width x robot.thickness = "
                f"{r.width:.6g} x {r.thickness:.6g} m (it is {p.depth:.6g} x {p.breadth:.6g} m;"
                " raise robot.width and robot.thickness to the largest profile's)")


def work_inputs(cfg: Config) -> WorkInputs:
    """The numbers of ``cfg`` that size the job (see :mod:`pipeweld.config.workload`).

    With a procedure, the arcs' bound (:func:`~pipeweld.config.procedure_sections.arc_work_bound`):
    every pass at its slowest sector, the longest arc for the planner's ladder.
    """
    w, v = cfg.weld, cfg.verify
    sign = 1.0 if w.direction == "ccw" else -1.0
    phi_end = w.start_angle + sign * (2.0 * math.pi + w.overlap)  # as geometry.seam computes
    runs = 0
    if v.enabled:
        runs = 1 + int(v.open_loop and v.law != "open_loop")
    inputs = WorkInputs(
        seam_radius=cfg.seam_radius,
        seam_angle_span=abs(phi_end - w.start_angle),
        travel_speed=w.travel_speed,
        ramp_time=w.ramp_time,
        weld_dt=w.dt,
        verify_runs=runs,
        verify_dt=v.dt,
        grid_step=cfg.planner.grid_step,
        sample_spacing=cfg.planner.sample_spacing,
        branches=2 if cfg.planner.elbow == "auto" else 1,
        stations=cfg.structure.stations,
    )
    proc = cfg.procedure
    if proc is None:
        return inputs
    radius = cfg.seam_radius + proc.joint.cap_reinforcement
    bound = arc_work_bound(proc, radius, w.ramp_time)
    return dataclasses.replace(
        inputs, seam_radius=radius, seam_angle_span=bound.longest_span,
        travel_speed=bound.slowest, arc_duration=bound.duration,
        fastest_speed=bound.fastest, speed_field=bound.slowest_field,
    )


def work_estimate(cfg: Config) -> WorkEstimate:
    """The samples, RK4 steps, ladder nodes, memory [B] and time [s] that ``cfg`` implies."""
    return estimate_work(work_inputs(cfg))


def validate_steps(cfg: Config) -> None:
    """Check the work the configuration implies and that its fixed steps are sound.

    Runs before anything is allocated (every Config built from data passes here):
    trajectory samples, RK4 steps and estimated memory against ``weld.max_samples``,
    ``verify.max_steps`` and ``job.max_memory``; the seam-angle step per sample against
    ``weld.max_angle_step``; and, with the verification on, ``verify.natural_frequency
    * verify.dt`` against RK4's stability bound of the error dynamics
    (:func:`pipeweld.config.workload.rk4_stability_limit`).

    Raises:
        ConfigError: naming the field that causes the excess, its value and the limit.
    """
    limits = WorkLimits(
        max_samples=cfg.weld.max_samples,
        max_steps=cfg.verify.max_steps,
        max_memory=cfg.job.max_memory,
        max_angle_step=cfg.weld.max_angle_step,
    )
    paper = Config()
    v = cfg.verify
    if v.enabled:
        reference = (paper.verify.natural_frequency, paper.verify.damping_ratio, paper.verify.dt)
        check_rk4_step(v.law, v.natural_frequency, v.damping_ratio, v.dt, reference)
    check_work(work_inputs(cfg), limits, work_inputs(paper))


#: The one section whose mappings nest (``procedure.joint.wall_thickness``); a pass or a
#: sector, in a list, is changed in the YAML, not by a dotted key.
NESTED_SECTION = "procedure"


def apply_overrides(data: dict[str, Any], overrides: Mapping[str, Any]) -> None:
    """Apply dotted-key overrides in place; unknown keys are caught by validation later.

    ``section.key`` for every section; under ``procedure`` also ``procedure.joint.key``
    and ``procedure.wire.key``.

    Values are taken as given, not parsed again: the CLI parses ``--set`` values as
    YAML once (:func:`parse_override`). A string for a number field is read as a
    number all the same (YAML 1.1 reads ``1e-9`` as a string).
    """
    for key, value in overrides.items():
        section, _, name = key.partition(".")
        nested = section == NESTED_SECTION
        if not name or ("." in name and not nested):
            raise ConfigError(key, value, "a key of the form section.key")
        *path, last = [section, *name.split(".")]
        where: dict[str, Any] = data
        for depth, part in enumerate(path):
            if where.get(part) is None:
                where[part] = {}
            if not isinstance(where[part], dict):
                raise ConfigError(".".join(path[: depth + 1]), where[part],
                                  "a mapping of keys to values")
            where = where[part]
        where[last] = value


def config_digest(cfg: Config) -> str:
    """SHA-256 (hex) of the configuration's canonical JSON: equal iff the settings are equal.

    The canonical form is ``json.dumps(cfg.to_dict())`` with sorted keys, no spaces and
    ``repr`` floats, so the digest depends on the values only (not on the YAML layout,
    the key order or ``cfg.name``).
    """
    text = json.dumps(cfg.to_dict(), sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(text.encode("ascii")).hexdigest()
