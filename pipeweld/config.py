"""Configuration of a pipeweld job, loaded from YAML, validated field by field.

The YAML file (``robot_description/config/paper.yaml`` holds the paper's
robot) has one section per concern. Every value is in SI units. Each section
is a frozen dataclass below; each field declares its check, so that a bad
value fails with a :class:`~pipeweld.exceptions.ConfigError` that names the
dotted field and the value.

Overrides use dotted keys, as on the CLI: ``--set robot.density=1180``.
"""

from __future__ import annotations

import copy
import dataclasses
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, get_args, get_origin, get_type_hints

import yaml

from pipeweld.exceptions import ConfigError
from pipeweld.materials import load_materials
from pipeweld.resources import paper_config_path

Check = Callable[[Any], "str | None"]



# --------------------------------------------------------------------------- checks
def positive(value: float) -> str | None:
    """Check a strictly positive finite number."""
    return None if value > 0.0 and math.isfinite(value) else "a finite number > 0"


def non_negative(value: float) -> str | None:
    """Check a finite number >= 0."""
    return None if value >= 0.0 and math.isfinite(value) else "a finite number >= 0"


def finite(value: float) -> str | None:
    """Check a finite number."""
    return None if math.isfinite(value) else "a finite number"


def in_range(lo: float, hi: float) -> Check:
    """Return a check of a finite number in the closed interval [lo, hi]."""

    def check(value: float) -> str | None:
        return None if lo <= value <= hi else f"a number in [{lo:.6g}, {hi:.6g}]"

    return check


def one_of(*choices: str) -> Check:
    """Return a check of a string among ``choices``."""

    def check(value: str) -> str | None:
        return None if value in choices else "one of " + ", ".join(repr(c) for c in choices)

    return check


def each(check: Check, length: int | None = None) -> Check:
    """Return a check applied to every element of a list (of a given length)."""

    def check_all(values: tuple) -> str | None:
        if length is not None and len(values) != length:
            return f"a list of {length} values"
        if len(values) == 0:
            return "a non-empty list"
        for v in values:
            err = check(v)
            if err is not None:
                return "a list of " + err.removeprefix("a ").removeprefix("an ")
        return None

    return check_all


def known_material(name: str) -> str | None:
    """Check a material name against the packaged table pipeweld/data/materials.yaml."""
    names = load_materials()
    return None if name in names else "one of " + ", ".join(repr(n) for n in names)


def spec(default: Any, check: Check | None = None, doc: str = "") -> Any:
    """Declare a config field with its default, its check and a doc string with the unit."""
    if isinstance(default, (list, tuple)):
        value = tuple(default)
        return field(default_factory=lambda: value, metadata={"check": check, "doc": doc})
    return field(default=default, metadata={"check": check, "doc": doc})


# --------------------------------------------------------------------------- sections
@dataclass(frozen=True)
class RobotConfig:
    """The arm: link lengths, section and material (uniform Plexiglas boxes)."""

    link_lengths: tuple[float, ...] = spec(
        (3.22, 2.99, 2.76, 2.53, 2.30), each(positive, 5), "L2..L6 [m]"
    )
    width: float = spec(0.030, positive, "section, in the arm plane [m]")
    thickness: float = spec(0.004, positive, "section, along the joint axes [m]")
    density: float = spec(1190.0, positive, "link material density (Plexiglas) [kg/m^3]")
    torch_mass: float = spec(0.0, non_negative, "payload at the electrode tip [kg]")
    joint_limit: float = spec(
        4.0 * math.pi, positive, "revolute joints 2..6 move in [-joint_limit, +joint_limit] [rad]"
    )
    velocity_limit: float = spec(1.0, positive, "revolute joint speed limit [rad/s]")
    effort_limit: float = spec(2000.0, positive, "revolute joint torque limit [N m]")
    plinth_travel: tuple[float, ...] = spec(
        (0.0, 10.0), each(non_negative, 2), "prismatic joint 1 range [m], min and max"
    )
    plinth_velocity_limit: float = spec(0.1, positive, "prismatic joint speed limit [m/s]")
    plinth_effort_limit: float = spec(5000.0, positive, "prismatic joint force limit [N]")

    @property
    def lengths(self) -> tuple[float, float, float, float, float]:
        """L2..L6 [m] as a 5-tuple."""
        return tuple(self.link_lengths)  # type: ignore[return-value]

    def link_mass(self, length: float) -> float:
        """Mass [kg] of a uniform box link of the configured section: rho * L * w * t."""
        return self.density * length * self.width * self.thickness


@dataclass(frozen=True)
class PipeConfig:
    """The pipe: its size and where it lies relative to the plinth."""

    diameter: float = spec(1.0, positive, "outer diameter of the pipe [m]")
    centre_height: float = spec(
        3.45, positive, "pipe axis above the floor = L1, the plinth setting [m]"
    )
    distance: float = spec(3.0, positive, "plinth axis to pipe axis, horizontal [m]")
    length: float = spec(2.0, positive, "length of the pipe body drawn along its axis [m]")

    @property
    def radius(self) -> float:
        """Outer radius R of the pipe [m]."""
        return 0.5 * self.diameter


@dataclass(frozen=True)
class WeldConfig:
    """The seam and the time law along it."""

    travel_speed: float = spec(0.005, positive, "electrode tip speed along the seam [m/s]")
    standoff: float = spec(0.005, non_negative, "electrode tip to pipe surface distance [m]")
    ramp_time: float = spec(2.0, non_negative, "duration of the C2 start and stop ramps [s]")
    start_angle: float = spec(
        0.0, finite, "seam angle of the start, from +x toward +z about the pipe centre [rad]"
    )
    direction: str = spec("ccw", one_of("ccw", "cw"), "ccw: seam angle increases")
    overlap: float = spec(0.0, in_range(0.0, math.pi), "weld past 360 deg by this angle [rad]")
    dt: float = spec(0.1, positive, "sample period of the trajectory [s]")


@dataclass(frozen=True)
class PlannerConfig:
    """Settings of the weld-path planner (redundancy resolution and clearance)."""

    clearance_margin: float = spec(0.05, non_negative, "min distance of links 2..5 to the pipe [m]")
    floor_margin: float = spec(0.05, non_negative, "min height of joints and links above floor [m]")
    plinth_margin: float = spec(0.05, non_negative, "min distance of links 3..6 to the column [m]")
    plinth_obstacle: bool = spec(True, None, "the plinth column stands in the arm plane")
    # Bounded: a finer setting multiplies the search's time and memory (a 2 deg grid
    # already takes ~15 s and 0.8 GB on 2 cores).
    sample_spacing: float = spec(
        math.radians(0.5),
        in_range(math.radians(0.05), math.radians(5.0)),
        "seam-angle spacing of the planner's samples [rad]",
    )
    grid_step: float = spec(
        math.radians(4.0),
        in_range(math.radians(1.0), math.radians(15.0)),
        "grid step of the free link angles in the search [rad]",
    )
    elbow: str = spec("auto", one_of("auto", "up", "down"), "3R elbow branch of joints 4..6")
    clearance_target: float = spec(
        0.6, positive, "search penalises poses closer than this to any obstacle [m]"
    )
    min_elbow_sine: float = spec(
        0.05, in_range(0.0, 0.9), "smallest |sin theta5| (keeps the 3R elbow off its singularity)"
    )
    max_joint_rate: float = spec(
        1.0, positive, "largest |dq/dphi| of joints 2..6 along the seam [rad/rad]"
    )
    knot_spacing: float = spec(
        math.radians(20.0),
        in_range(math.radians(2.0), math.radians(90.0)),
        "seam-angle knot spacing of the smoothing splines [rad]",
    )


@dataclass(frozen=True)
class MotorsConfig:
    """Drive trains of the six joints, for the stepper-motor sizing (pipeweld.sizing.motors).

    Revolute joint k: motor speed = ratio * joint speed, motor torque = torque / (ratio * eff).
    Prismatic q1 (lead screw): motor speed = ratio * 2 pi * v / screw_lead,
    motor torque = F * screw_lead / (2 pi * ratio * eff * screw_efficiency).
    """

    gear_ratios: tuple[float, ...] = spec(
        (1.0, 100.0, 100.0, 100.0, 50.0, 50.0),
        each(positive, 6),
        "motor turns per joint turn, q1..q6 (q1: motor turns per screw turn) [-]",
    )
    efficiencies: tuple[float, ...] = spec(
        (0.9, 0.7, 0.7, 0.7, 0.7, 0.7),
        each(in_range(0.01, 1.0), 6),
        "gearbox efficiency q1..q6 [-]",
    )
    screw_lead: float = spec(0.005, positive, "q1 lead screw: carriage travel per screw turn [m]")
    screw_efficiency: float = spec(0.9, in_range(0.01, 1.0), "q1 lead screw efficiency [-]")
    safety_factor: float = spec(2.0, positive, "motor torque available / required [-]")


@dataclass(frozen=True)
class StructureConfig:
    """Structural check of links 2..6 as beams bending in the arm plane (sizing.structure)."""

    material: str = spec(
        "pmma", known_material, "link material, a key of pipeweld/data/materials.yaml"
    )
    deflection_limit: float = spec(
        0.0, non_negative, "max arm tip deflection [m]; 0 = weld.standoff"
    )
    target_factor: float = spec(2.0, positive, "safety factor the width search aims at [-]")
    stations: int = spec(41, in_range(3, 10001), "evaluation stations along each link [-]")


@dataclass(frozen=True)
class VerifyConfig:
    """Forward-dynamics verification of the weld (pipeweld.simulation.simulator)."""

    enabled: bool = spec(True, None, "pipeweld weld simulates the weld closed loop (--no-verify)")
    law: str = spec(
        "computed_torque",
        one_of("computed_torque", "computed_torque_pid", "feedforward_pd", "open_loop"),
        "torque law of the verification run",
    )
    dt: float = spec(0.01, positive, "RK4 integration step [s]")
    natural_frequency: float = spec(10.0, positive, "wn of the joint error dynamics [rad/s]")
    damping_ratio: float = spec(1.0, positive, "zeta of the joint error dynamics [-]")
    torque_limit: float = spec(0.0, non_negative, "saturation of joints 2..6 [N m]; 0 = none")
    force_limit: float = spec(0.0, non_negative, "saturation of the plinth joint 1 [N]; 0 = none")
    noise_std: float = spec(0.0, non_negative, "joint position sensor noise std [rad, m for q1]")
    noise_rate_std: float = spec(
        0.0, non_negative, "joint velocity sensor noise std [rad/s, m/s for q1]"
    )
    seed: int = spec(0, in_range(0, 2**32 - 1), "seed of the sensor noise [-]")
    open_loop: bool = spec(True, None, "also run the plan's torques without feedback (drift)")
    payload_error: float = spec(
        0.0, non_negative, "extra tip payload of the simulated arm, unknown to the controller [kg]"
    )


@dataclass(frozen=True)
class Config:
    """A whole pipeweld job configuration."""

    robot: RobotConfig = field(default_factory=RobotConfig)
    pipe: PipeConfig = field(default_factory=PipeConfig)
    weld: WeldConfig = field(default_factory=WeldConfig)
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    motors: MotorsConfig = field(default_factory=MotorsConfig)
    structure: StructureConfig = field(default_factory=StructureConfig)
    verify: VerifyConfig = field(default_factory=VerifyConfig)
    name: str = "config"

    @property
    def seam_radius(self) -> float:
        """Radius of the circle traced by the electrode tip, R + standoff [m]."""
        return self.pipe.radius + self.weld.standoff

    def to_dict(self) -> dict[str, Any]:
        """Return the configuration as plain YAML-able data (lists, floats, strings)."""
        out: dict[str, Any] = {}
        for f in dataclasses.fields(self):
            if f.name == "name":
                continue
            section = getattr(self, f.name)
            out[f.name] = {
                g.name: list(v) if isinstance(v := getattr(section, g.name), tuple) else v
                for g in dataclasses.fields(section)
            }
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
def _coerce(name: str, value: Any, hint: Any) -> Any:
    """Convert a YAML value to the field's declared type, or raise ConfigError."""
    origin = get_origin(hint)
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(name, value, "true or false")
        return value
    if hint is float:
        if isinstance(value, str):  # YAML 1.1 reads 1e-9, 1e300 and inf as strings
            try:
                value = float(value.strip())
            except ValueError:
                raise ConfigError(name, value, "a number") from None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(name, value, "a number")
        v = float(value)
        if math.isnan(v):
            raise ConfigError(name, value, "a number, not NaN")
        return v
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(name, value, "an integer")
        return value
    if hint is str:
        if not isinstance(value, str):
            raise ConfigError(name, value, "a string")
        return value
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise ConfigError(name, value, "a list")
        (elem,) = {a for a in get_args(hint) if a is not Ellipsis}
        return tuple(_coerce(f"{name}[{i}]", v, elem) for i, v in enumerate(value))
    raise TypeError(f"unsupported config type {hint!r} for {name}")  # programming error


def _section_from_dict(cls: type, data: Any, prefix: str) -> Any:
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise ConfigError(prefix, data, "a mapping of keys to values")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    for key in data:
        if key not in fields:
            raise ConfigError(f"{prefix}.{key}", data[key], "a known key: " + ", ".join(fields))
    hints = get_type_hints(cls)
    kwargs = {}
    for name, f in fields.items():
        dotted = f"{prefix}.{name}"
        if name not in data:
            continue
        if data[name] is None:
            raise ConfigError(dotted, None, "a value (the key is present but empty)")
        value = _coerce(dotted, data[name], hints[name])
        check = f.metadata.get("check")
        if check is not None:
            err = check(value)
            if err is not None:
                raise ConfigError(dotted, list(value) if isinstance(value, tuple) else value, err)
        kwargs[name] = value
    return cls(**kwargs)


def config_from_dict(data: Any, name: str = "config") -> Config:
    """Build and validate a :class:`Config` from plain data (as parsed from YAML).

    Missing sections and keys take their defaults; unknown keys are errors.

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
    hints = get_type_hints(Config)
    kwargs = {k: _section_from_dict(hints[k], data.get(k), k) for k in sections}
    cfg = Config(name=name, **kwargs)
    validate_geometry(cfg)
    return cfg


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
    if cfg.pipe.centre_height - cfg.pipe.radius <= 0.0:
        raise ConfigError(
            "pipe.centre_height", h, f"above the pipe radius {cfg.pipe.radius} (pipe in the floor)"
        )


def load_config(
    path: str | Path | None = None, overrides: Mapping[str, Any] | None = None
) -> Config:
    """Load a YAML configuration file and apply dotted-key overrides.

    Args:
        path: YAML file; ``None`` loads the paper's configuration.
        overrides: e.g. ``{"robot.density": 1180.0}``; values may be YAML strings.

    Returns:
        The validated configuration, named after the file's stem.

    Raises:
        ConfigError: on a missing or malformed file, an unknown key or a bad value.
    """
    path = Path(path) if path is not None else paper_config_path()
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ConfigError("--config", str(path), f"a readable YAML file ({exc.strerror})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"{path.name}{where}", problem, "well-formed YAML") from None
    data = copy.deepcopy(data) if data is not None else {}
    if overrides:
        if not isinstance(data, dict):
            raise ConfigError("<top level>", data, "a mapping of sections")
        apply_overrides(data, overrides)
    return config_from_dict(data, name=path.stem)


def parse_override(text: str) -> tuple[str, Any]:
    """Parse a ``key=value`` override from the CLI; the value is parsed as YAML.

    Raises:
        ConfigError: when the text has no ``=`` or the key is not dotted.
    """
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or "." not in key:
        raise ConfigError("--set", text, "section.key=value, e.g. robot.density=1180")
    try:
        value = yaml.safe_load(raw)
    except yaml.YAMLError:
        raise ConfigError(key, raw, "a YAML scalar or list") from None
    return key, value


def apply_overrides(data: dict[str, Any], overrides: Mapping[str, Any]) -> None:
    """Apply dotted-key overrides in place; unknown keys are caught by validation later."""
    for key, value in overrides.items():
        section, _, name = key.partition(".")
        if not name or "." in name:
            raise ConfigError(key, value, "a key of the form section.key")
        if isinstance(value, str):
            try:
                value = yaml.safe_load(value)
            except yaml.YAMLError:
                raise ConfigError(key, value, "a YAML scalar or list") from None
        sec = data.setdefault(section, {})
        if sec is None:
            sec = data[section] = {}
        if not isinstance(sec, dict):
            raise ConfigError(section, sec, "a mapping of keys to values")
        sec[name] = value


def config_digest(cfg: Config) -> str:
    """SHA-256 (hex) of the configuration's canonical JSON: equal iff the settings are equal.

    The canonical form is ``json.dumps(cfg.to_dict())`` with sorted keys, no spaces and
    ``repr`` floats, so the digest depends on the values only (not on the YAML layout,
    the key order or ``cfg.name``).
    """
    import hashlib
    import json

    text = json.dumps(cfg.to_dict(), sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(text.encode("ascii")).hexdigest()
