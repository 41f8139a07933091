"""Configuration of a pipeweld job, loaded from YAML, validated field by field.

The YAML file (``robot_description/config/paper.yaml`` holds the paper's
robot) has one section per concern. Every value is in SI units. Each section
is a frozen dataclass below; each field declares its check, so that a bad
value fails with a :class:`~pipeweld.exceptions.ConfigError` that names the
dotted field and the value. Every number has a range (docs/configuration.md, "Input limits")
that keeps what is derived from it finite and the geometry meaningful.

:func:`config_from_dict`, which every loaded or overridden configuration passes,
then checks across fields: the pipe within the plinth's travel, finite link
masses, and the work the configuration implies (:mod:`pipeweld.workload`:
trajectory samples, RK4 steps, memory, the seam-angle step per sample and RK4's
stability), all before anything is allocated.

Overrides use dotted keys, as on the CLI: ``--set robot.density=1180``.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, get_args, get_origin, get_type_hints

import yaml

from pipeweld.exceptions import ConfigError, DuplicateKeyError
from pipeweld.field_checks import (
    Check,
    at_least,
    each,
    each_or_empty,
    in_range,
    known_actuator,
    known_material,
    known_profile,
    one_of,
    spec,
)
from pipeweld.resources import paper_config_path
from pipeweld.workload import (
    WorkEstimate,
    WorkInputs,
    WorkLimits,
    check_rk4_step,
    check_work,
    estimate_work,
)

#: Largest |weld.start_angle| [rad], about 159 turns: seam angles stay exact to ~1e-13 rad
#: (1e300 would swallow the 2 pi span, an empty seam).
MAX_START_ANGLE = 1000.0
#: Smallest weld.dt and verify.dt [s]: at a weld's 1e3 s a step below ~1e-13 s no longer
#: moves the clock (float64); anything near this is refused by the work limits anyway.
MIN_STEP = 1e-12
#: Largest tip payload [kg]: robot.torch_mass, and with verify.payload_error the what-if arm's.
MAX_TIP_MASS = 1e4


# --------------------------------------------------------------------------- sections
@dataclass(frozen=True)
class RobotConfig:
    """The arm: link lengths, section and material (uniform Plexiglas boxes)."""

    link_lengths: tuple[float, ...] = spec(
        (3.22, 2.99, 2.76, 2.53, 2.30), each(in_range(0.01, 100.0), 5), "L2..L6 [m]"
    )
    width: float = spec(0.030, in_range(1e-3, 2.0), "section, in the arm plane [m]")
    thickness: float = spec(0.004, in_range(1e-4, 2.0), "section, along the joint axes [m]")
    density: float = spec(
        1190.0, in_range(1.0, 25000.0), "link material density (Plexiglas) [kg/m^3]"
    )
    torch_mass: float = spec(0.0, in_range(0.0, MAX_TIP_MASS), "payload at the electrode tip [kg]")
    profiles: tuple[str, ...] = spec(
        (),
        each_or_empty(known_profile, 5),
        "catalogue profiles of links 2..6 (robot_description/config/profiles.yaml); "
        "[] = solid width x thickness of density and structure.material",
    )
    joint_limit: float = spec(
        4.0 * math.pi,
        in_range(1e-3, 1e3),
        "revolute joints 2..6 move in [-joint_limit, +joint_limit] [rad]",
    )
    velocity_limit: float = spec(
        1.0, in_range(0.0, 1e3, True), "revolute joint speed limit [rad/s]"
    )
    effort_limit: float = spec(
        2000.0, in_range(0.0, 1e9, True), "revolute joint torque limit [N m]"
    )
    plinth_travel: tuple[float, ...] = spec(
        (0.0, 10.0), each(in_range(0.0, 1e3), 2), "prismatic joint 1 range [m], min and max"
    )
    plinth_velocity_limit: float = spec(
        0.1, in_range(0.0, 1e3, True), "prismatic joint speed limit [m/s]"
    )
    plinth_effort_limit: float = spec(
        5000.0, in_range(0.0, 1e9, True), "prismatic joint force limit [N]"
    )
    actuators: tuple[str, ...] = spec(
        (),
        each_or_empty(known_actuator, 6),
        "actuator mounted at q1..q6, <motor> or <motor>+<gearbox> of pipeweld/data/motors.yaml "
        "and gearboxes.yaml (\"\" = none at that joint; [] = none at all); a gearbox's ratio "
        "and efficiency replace motors.gear_ratios and efficiencies at its joint",
    )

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

    diameter: float = spec(1.0, in_range(0.01, 100.0), "outer diameter of the pipe [m]")
    centre_height: float = spec(
        3.45, in_range(0.0, 1e3, True), "pipe axis above the floor = L1, the plinth setting [m]"
    )
    distance: float = spec(3.0, in_range(0.01, 1e3), "plinth axis to pipe axis, horizontal [m]")
    length: float = spec(
        2.0, in_range(0.01, 1e3), "length of the pipe body drawn along its axis [m]"
    )

    @property
    def radius(self) -> float:
        """Outer radius R of the pipe [m]."""
        return 0.5 * self.diameter


@dataclass(frozen=True)
class WeldConfig:
    """The seam and the time law along it."""

    travel_speed: float = spec(
        0.005, in_range(0.0, 10.0, True), "electrode tip speed along the seam [m/s]"
    )
    standoff: float = spec(0.005, in_range(0.0, 1.0), "electrode tip to pipe surface distance [m]")
    ramp_time: float = spec(2.0, in_range(0.0, 1e6), "duration of the C2 start and stop ramps [s]")
    start_angle: float = spec(
        0.0,
        in_range(-MAX_START_ANGLE, MAX_START_ANGLE),
        "seam angle of the start, from +x toward +z about the pipe centre [rad]",
    )
    direction: str = spec("ccw", one_of("ccw", "cw"), "ccw: seam angle increases")
    overlap: float = spec(0.0, in_range(0.0, math.pi), "weld past 360 deg by this angle [rad]")
    dt: float = spec(0.1, at_least(MIN_STEP), "sample period of the trajectory [s]")
    max_samples: int = spec(
        1_000_000, in_range(1, 10**12), "most trajectory samples a job may ask for [-]"
    )
    # 2 deg: linear interpolation between rows then leaves the seam arc by at most
    # rho * step^2 / 8 (77 um on the paper's pipe, 1.5 % of the standoff), and joints
    # move at most planner.max_joint_rate * 2 deg between rows.
    max_angle_step: float = spec(
        math.radians(2.0),
        in_range(0.0, math.pi, True),
        "largest seam-angle step per sample, travel_speed * dt / seam radius [rad]",
    )


@dataclass(frozen=True)
class PlannerConfig:
    """Settings of the weld-path planner (redundancy resolution and clearance)."""

    clearance_margin: float = spec(
        0.05, in_range(0.0, 100.0), "min distance of links 2..5 to the pipe [m]"
    )
    floor_margin: float = spec(
        0.05, in_range(0.0, 100.0), "min height of joints and links above floor [m]"
    )
    plinth_margin: float = spec(
        0.05, in_range(0.0, 100.0), "min distance of links 3..6 to the column [m]"
    )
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
        0.6,
        in_range(0.0, 100.0, True),
        "search penalises poses closer than this to any obstacle [m]",
    )
    min_elbow_sine: float = spec(
        0.05, in_range(0.0, 0.9), "smallest |sin theta5| (keeps the 3R elbow off its singularity)"
    )
    # 2: at the paper's weld speed a joint then turns at most 0.02 rad/s (2 % of
    # robot.velocity_limit); 1 forbade the least-effort path (its wrist must turn at up to
    # 1.8 rad/rad near the far side of the pipe) for no physical reason.
    max_joint_rate: float = spec(
        2.0, in_range(0.0, 100.0, True), "largest |dq/dphi| of joints 2..6 along the seam [rad/rad]"
    )
    knot_spacing: float = spec(
        math.radians(20.0),
        in_range(math.radians(2.0), math.radians(90.0)),
        "seam-angle knot spacing of the smoothing splines [rad]",
    )
    objective: str = spec(
        "torque",
        one_of("torque", "weighted", "clearance"),
        "torque: least peak |effort| of joint 2, then least peak weighted effort of all joints; "
        "weighted: least peak weighted effort; clearance: keep away from the obstacles",
    )
    effort_weights: tuple[float, ...] = spec(
        (),
        each_or_empty(in_range(0.0, 1e6, True), 5),
        "weights of the efforts of joints 2..6 in the torque objective; [] = from the "
        "link-root section moduli [-]",
    )
    link_margin: float = spec(
        0.01, in_range(0.0, 100.0), "min surface distance between links that share a plane [m]"
    )
    torch_margin: float = spec(
        0.005,
        in_range(0.0, 100.0),
        "min surface distance of the torch body to the pipe and to links in its plane [m]",
    )


#: Where the plinth column stands relative to the link layers (construction.column).
COLUMN_PLACES = ("auto", "behind", "in_plane")


@dataclass(frozen=True)
class ConstructionConfig:
    """How the links are assembled along the joint axes (pipeweld.geometry.construction).

    ``stacked``: link k+1 is mounted beside link k along the joint axis, offset by the link
    thickness plus ``gap``, on the ``side`` given; links in different layers pass each other.
    ``coplanar``: every link in one plane; links may not cross.
    """

    kind: str = spec("stacked", one_of("stacked", "coplanar"), "stacked or coplanar links")
    gap: float = spec(
        0.006, in_range(1e-3, 1.0), "axial gap between neighbouring link layers [m]"
    )
    side: str = spec(
        "+y", one_of("+y", "-y"), "world direction in which each next link is mounted"
    )
    column: str = spec(
        "auto",
        one_of(*COLUMN_PLACES),
        "plinth column: behind link 2 (out of the links' planes) or in_plane with them; "
        "auto = behind when stacked, in_plane when coplanar",
    )

    @property
    def column_in_plane(self) -> bool:
        """True when the column shares the planes of the links (it is an obstacle to them)."""
        if self.column == "auto":
            return self.kind == "coplanar"
        return self.column == "in_plane"


@dataclass(frozen=True)
class TorchConfig:
    """The welding torch on link 6: a cylinder coaxial with the link, ending at the nozzle."""

    length: float = spec(0.25, in_range(1e-3, 10.0), "torch body length along link 6 [m]")
    radius: float = spec(0.015, in_range(1e-4, 1.0), "torch body (nozzle) radius [m]")
    stickout: float = spec(
        0.015, in_range(0.0, 1.0), "electrode extension from the nozzle to the tip [m]"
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
        each(in_range(0.0, 1e6, True), 6),
        "motor turns per joint turn, q1..q6 (q1: motor turns per screw turn) [-]",
    )
    efficiencies: tuple[float, ...] = spec(
        (0.9, 0.7, 0.7, 0.7, 0.7, 0.7),
        each(in_range(0.01, 1.0), 6),
        "gearbox efficiency q1..q6 [-]",
    )
    screw_lead: float = spec(
        0.005, in_range(1e-6, 1.0), "q1 lead screw: carriage travel per screw turn [m]"
    )
    screw_efficiency: float = spec(0.9, in_range(0.01, 1.0), "q1 lead screw efficiency [-]")
    safety_factor: float = spec(
        2.0, in_range(0.0, 1e3, True), "motor torque available / required [-]"
    )
    include_masses: bool = spec(
        True,
        None,
        "pipeweld weld mounts the motors it selects (their mass and rotor inertia) and sizes "
        "again on the same path (when robot.actuators is empty)",
    )
    # Oriental Motor, "Technical reference: motor sizing calculations": a stepping motor's
    # load inertia (reflected to the motor shaft) should stay within about 10 times its
    # rotor inertia (30 for their closed-loop AlphaStep), else it loses steps on accelerating.
    inertia_ratio_limit: float = spec(
        10.0,
        in_range(0.0, 1e6, True),
        "largest load-to-rotor inertia ratio, joint inertia / (G^2 J_rotor) [-]",
    )


@dataclass(frozen=True)
class StructureConfig:
    """Structural check of links 2..6 as beams bending in the arm plane (sizing.structure)."""

    material: str = spec(
        "pmma", known_material, "link material, a key of pipeweld/data/materials.yaml"
    )
    deflection_limit: float = spec(
        0.0, in_range(0.0, 100.0), "max arm tip deflection [m]; 0 = weld.standoff"
    )
    target_factor: float = spec(
        2.0, in_range(0.0, 1e3, True), "safety factor the width search aims at [-]"
    )
    buckling_factor: float = spec(
        2.0, in_range(2.0, 1e3), "least lateral-torsional and Euler buckling factor [-]"
    )
    deflection_fraction: float = spec(
        0.2,
        in_range(0.0, 1.0, True),
        "the varying part of the tip deflection normal to the pipe, <= this x weld.standoff [-]",
    )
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
    dt: float = spec(0.01, in_range(MIN_STEP, 10.0), "RK4 integration step [s]")
    max_steps: int = spec(
        2_000_000, in_range(1, 10**12), "most RK4 steps of one verification run [-]"
    )
    natural_frequency: float = spec(
        10.0, in_range(0.0, 1e6, True), "wn of the joint error dynamics [rad/s]"
    )
    damping_ratio: float = spec(
        1.0, in_range(0.0, 1e3, True), "zeta of the joint error dynamics [-]"
    )
    torque_limit: float = spec(0.0, in_range(0.0, 1e9), "saturation of joints 2..6 [N m]; 0 = none")
    force_limit: float = spec(
        0.0, in_range(0.0, 1e9), "saturation of the plinth joint 1 [N]; 0 = none"
    )
    noise_std: float = spec(
        0.0, in_range(0.0, 1.0), "joint position sensor noise std [rad, m for q1]"
    )
    noise_rate_std: float = spec(
        0.0, in_range(0.0, 100.0), "joint velocity sensor noise std [rad/s, m/s for q1]"
    )
    seed: int = spec(0, in_range(0, 2**32 - 1), "seed of the sensor noise [-]")
    open_loop: bool = spec(True, None, "also run the plan's torques without feedback (drift)")
    payload_error: float = spec(
        0.0,
        in_range(0.0, 1e4),
        "extra tip payload of the simulated arm, unknown to the controller [kg]",
    )


@dataclass(frozen=True)
class ExportConfig:
    """Export for controllers and ROS 2 (pipeweld.export): the rates of the resampled motion."""

    rate: float = spec(
        250.0, in_range(1.0, 1e4), "controller rate of joint_states.csv and bag JointStates [Hz]"
    )
    waypoint_step: float = spec(
        0.1, in_range(1e-3, 100.0), "time between the JointTrajectory points (bag and YAML) [s]"
    )


@dataclass(frozen=True)
class CycleConfig:
    """The whole weld cycle (pipeweld.cycle): park, approach, touch down, weld, back to park.

    Joint order q1..q6: q1 the plinth (m, m/s, m/s^2, N), q2..q6 revolute (rad, rad/s,
    rad/s^2, N m).
    """

    park: tuple[float, ...] = spec(
        (),
        each_or_empty(in_range(-1e3, 1e3), 6),
        "park pose q1..q6 [m, rad]; [] = the torch cycle.park_lift off the seam start",
    )
    park_lift: float = spec(
        1.0, in_range(1e-3, 5.0),
        "with park = []: the park pose's torch this far off the seam start, normal to it [m]",
    )
    lift: float = spec(
        0.03, in_range(1e-4, 2.0), "torch off the seam, normal to it, before touch-down [m]"
    )
    park_dwell: float = spec(1.0, in_range(0.0, 3600.0), "time at the park pose at the start [s]")
    pre_flow: float = spec(
        0.5, in_range(0.0, 3600.0), "dwell on the seam after touch-down, before the arc [s]"
    )
    post_flow: float = spec(
        1.0, in_range(0.0, 3600.0), "dwell on the seam after the arc, before lift-off [s]"
    )
    touch_speed: float = spec(
        0.01, in_range(1e-5, 1.0), "peak tip speed of touch-down and lift-off [m/s]"
    )
    velocity_limits: tuple[float, ...] = spec(
        (0.05, 0.5, 0.5, 0.5, 0.5, 0.5),
        each(in_range(0.0, 1e3, True), 6),
        "joint speed limits of the repositioning moves q1..q6 [m/s, rad/s]",
    )
    acceleration_limits: tuple[float, ...] = spec(
        (0.05, 0.2, 0.2, 0.2, 0.5, 0.5),
        each(in_range(0.0, 1e4, True), 6),
        "joint acceleration limits of the repositioning moves q1..q6 [m/s^2, rad/s^2]",
    )
    effort_limits: tuple[float, ...] = spec(
        (5000.0, 2000.0, 2000.0, 2000.0, 2000.0, 2000.0),
        each(in_range(0.0, 1e9, True), 6),
        "joint effort limits of the repositioning moves q1..q6 (inverse dynamics) [N, N m]",
    )
    ramp_time: float = spec(
        0.3, in_range(0.0, 60.0),
        "acceleration ramp of the TOPP-RA moves at each end, so the joins are C2; 0 = none [s]",
    )
    check_spacing: float = spec(
        0.005, in_range(1e-5, 0.1),
        "largest move of any arm point between two clearance-checked samples [m]",
    )


@dataclass(frozen=True)
class JobConfig:
    """Resources of the whole job (pipeweld.workload estimates them from the other sections)."""

    # 4 GB: ten times the paper job's estimate (its peak RSS is 0.32 GB), and a quarter of
    # a 16 GB machine, so that a few jobs can run side by side.
    max_memory: float = spec(4e9, in_range(1e6, 1e15), "largest estimated peak memory of a job [B]")


@dataclass(frozen=True)
class DesignConfig:
    """The sizing loop of ``pipeweld design`` (pipeweld.design.fixed_point)."""

    max_rounds: int = spec(10, in_range(1, 10), "most rounds of the fixed-point sizing loop [-]")
    objective: str = spec(
        "mass", one_of("mass", "price"),
        "pick the lightest parts, or the cheapest where every candidate has a list price",
    )
    scale_lengths: bool = spec(
        False, None, "also scale L2..L6 (their ratios kept) to the lightest arm that works"
    )
    length_scale_range: tuple[float, float] = spec(
        (0.1, 1.0), each(in_range(0.01, 10.0), 2),
        "smallest and largest factor on L2..L6 the length search tries [-]",
    )
    scale_tolerance: float = spec(
        0.01, in_range(1e-4, 0.5), "the length search stops within this factor [-]"
    )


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
        if isinstance(value, int) and abs(value) > 2**1023:  # float() would overflow
            raise ConfigError(name, _digits(value), "a number within float range (1.8e308)")
        v = float(value)
        if math.isnan(v):
            raise ConfigError(name, value, "a number, not NaN")
        return v
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(name, value, "an integer")
        if abs(value) >= 2**63:
            raise ConfigError(name, _digits(value), "an integer below 2^63")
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


def _check_value(dotted: str, value: Any, check: Check) -> None:
    """Run a field's check; a list's failing element is named ``field[i]``."""
    element = getattr(check, "element", None)
    err = check(value)
    if err is None:
        return
    length = getattr(check, "length", None)
    if element is not None and len(value) > 0 and length in (None, len(value)):
        for i, v in enumerate(value):
            elem_err = element(v)
            if elem_err is not None:
                raise ConfigError(f"{dotted}[{i}]", v, elem_err)
    raise ConfigError(dotted, list(value) if isinstance(value, tuple) else value, err)


def _digits(value: int) -> str:
    """A short stand-in for a huge integer in an error message."""
    return f"an integer of {len(str(abs(value)))} digits"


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
            _check_value(dotted, value, check)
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
    data = _map_legacy_keys(data)
    hints = get_type_hints(Config)
    kwargs = {k: _section_from_dict(hints[k], data.get(k), k) for k in sections}
    cfg = Config(name=name, **kwargs)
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
    from pipeweld.parts.profiles import get_profile

    for i, name in enumerate(r.profiles):
        p = get_profile(name, f"robot.profiles[{i}]")
        if p.depth > r.width * (1 + 1e-9) or p.breadth > r.thickness * (1 + 1e-9):
            raise ConfigError(
                f"robot.profiles[{i}]", name,
                f"a profile within the envelope robot.width x robot.thickness = "
                f"{r.width:.6g} x {r.thickness:.6g} m (it is {p.depth:.6g} x {p.breadth:.6g} m;"
                " raise robot.width and robot.thickness to the largest profile's)")


def work_inputs(cfg: Config) -> WorkInputs:
    """The numbers of ``cfg`` that size the job (see :mod:`pipeweld.workload`)."""
    w, v = cfg.weld, cfg.verify
    sign = 1.0 if w.direction == "ccw" else -1.0
    phi_end = w.start_angle + sign * (2.0 * math.pi + w.overlap)  # as geometry.seam computes
    runs = 0
    if v.enabled:
        runs = 1 + int(v.open_loop and v.law != "open_loop")
    return WorkInputs(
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
    (:func:`pipeweld.workload.rk4_stability_limit`).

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


def load_config(
    path: str | Path | None = None, overrides: Mapping[str, Any] | None = None
) -> Config:
    """Load a YAML configuration file and apply dotted-key overrides.

    Args:
        path: YAML file; ``None`` loads the paper's configuration.
        overrides: e.g. ``{"robot.density": 1180.0}``; values as parsed (a number field
            also takes a numeric string such as ``"1e-3"``).

    Returns:
        The validated configuration, named after the file's stem.

    Raises:
        ConfigError: on a missing or malformed file, an unknown key or a bad value.
    """
    if path is not None and not isinstance(path, (str, os.PathLike)):
        raise ConfigError("--config", path, "a path to a YAML file (a str or a Path)")
    if overrides is not None and not isinstance(overrides, Mapping):
        raise ConfigError("overrides", overrides, "a mapping of dotted keys to values")
    path = Path(path) if path is not None else paper_config_path()
    data = _read_yaml_mapping(path)
    if overrides:
        apply_overrides(data, overrides)
    return config_from_dict(data, name=path.stem)


class UniqueKeyLoader(yaml.SafeLoader):
    """PyYAML's safe loader that refuses a key given twice in one mapping.

    PyYAML keeps the last of two equal keys and drops the first without a word, so a
    user's ``density: 1000`` above a ``density: 2000`` (or a whole section given twice)
    would be lost. This loader checks every mapping as it constructs it: each key node's
    value against the keys before it in the same mapping, before the mapping is built.
    The merge key ``<<`` is YAML's own way to override and is left to PyYAML. Each
    mapping and list element knows its dotted path from the document's top (recorded
    when its parent is constructed, which PyYAML does first), so the error names
    ``robot.density``, not just ``density``.

    Args:
        stream: the YAML text.
        source: where it came from, for the error (``config.yaml``, ``--set robot.x``).
    """

    def __init__(self, stream: str, source: str) -> None:
        super().__init__(stream)
        self.source = source
        self._paths: dict[int, str] = {}  # id of a node -> its dotted path

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        """Check that no key of ``node`` repeats, then construct it as SafeLoader does.

        Raises:
            DuplicateKeyError: naming the dotted key and both lines.
        """
        path = self._paths.get(id(node), "")
        seen: dict[Any, int] = {}
        for key_node, value_node in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=True)
            try:
                hash(key)
            except TypeError:  # SafeLoader refuses an unhashable key itself, with its line
                continue
            dotted = f"{path}.{key}" if path else str(key)
            line = key_node.start_mark.line + 1
            if key in seen:
                raise DuplicateKeyError(self.source, dotted, seen[key], line)
            seen[key] = line
            self._paths[id(value_node)] = dotted
        return super().construct_mapping(node, deep=deep)

    def construct_sequence(self, node: yaml.SequenceNode, deep: bool = False) -> list[Any]:
        """Construct a list as SafeLoader does, its elements' paths recorded (``key[i]``)."""
        path = self._paths.get(id(node), "")
        for i, child in enumerate(node.value):
            self._paths[id(child)] = f"{path}[{i}]"
        return super().construct_sequence(node, deep=deep)


def load_user_yaml(text: str, source: str) -> Any:
    """Parse YAML that a user wrote (a config file, a sweep SPEC, a ``--set`` value).

    Every YAML the CLI reads from the user passes here: the same safe loader, and a
    key given twice in a mapping is an error instead of the last one winning.

    Args:
        text: the YAML text.
        source: where it came from, named in the errors (e.g. the file's name).

    Returns:
        The parsed data (None for an empty document).

    Raises:
        DuplicateKeyError: on a key given twice, naming the dotted key and both lines.
        ConfigError: naming ``source`` (and the line) when the text is not well-formed
            YAML, nests too deeply or holds an integer too long to convert.
    """
    loader = None
    try:
        loader = UniqueKeyLoader(text, source)  # its reader refuses control characters
        return loader.get_single_data()
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"{source}{where}", problem, "well-formed YAML") from None
    except ConfigError:
        raise
    except (RecursionError, ValueError) as exc:  # deep nesting; an int of > 4300 digits
        raise ConfigError(source, str(exc)[:80], "well-formed YAML") from None
    finally:
        if loader is not None:
            loader.dispose()


def _read_yaml_mapping(path: Path) -> dict[str, Any]:
    """Read a UTF-8 YAML file whose top level is a mapping of sections.

    Raises:
        ConfigError: naming the file when it cannot be read, is not UTF-8 (with the
            byte offset), is not well-formed YAML, gives a key twice, or is empty, a
            list or a scalar.
    """
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ConfigError("--config", str(path), f"a readable YAML file ({exc.strerror})") from None
    except ValueError as exc:  # e.g. an embedded NUL in the path
        raise ConfigError("--config", str(path), f"a valid file name ({exc})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(
            "--config",
            str(path),
            f"UTF-8 text (byte {exc.start} is 0x{raw[exc.start]:02x}: {exc.reason})",
        ) from None
    data = load_user_yaml(text, path.name)
    sections = ", ".join(f.name for f in dataclasses.fields(Config) if f.name != "name")
    if data is None:
        raise ConfigError("--config", str(path), f"a mapping of sections ({sections}), not empty")
    if not isinstance(data, dict):
        kind = {list: "a list", str: "a string", bool: "true or false"}.get(type(data), "a number")
        raise ConfigError("--config", str(path), f"a mapping of sections ({sections}), not {kind}")
    return copy.deepcopy(data)


def parse_override(text: str) -> tuple[str, Any]:
    """Parse a ``key=value`` override from the CLI; the value is parsed as YAML, once.

    A quoted value stays a string (``structure.stations="'41'"`` is the string
    ``'41'``, which then fails the field's type check).

    Raises:
        ConfigError: when the text has no ``=``, the key is not dotted or the value is
            not YAML (a :class:`~pipeweld.exceptions.DuplicateKeyError` when a mapping
            in it gives a key twice).
    """
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or "." not in key:
        raise ConfigError("--set", text, "section.key=value, e.g. robot.density=1180")
    try:
        value = load_user_yaml(raw, f"--set {key}")
    except DuplicateKeyError:
        raise
    except ConfigError:
        raise ConfigError(key, raw[:80], "a YAML scalar or list") from None
    return key, value


def apply_overrides(data: dict[str, Any], overrides: Mapping[str, Any]) -> None:
    """Apply dotted-key overrides in place; unknown keys are caught by validation later.

    Values are taken as given, not parsed again: the CLI parses ``--set`` values as
    YAML once (:func:`parse_override`). A string for a number field is read as a
    number all the same (YAML 1.1 reads ``1e-9`` as a string).
    """
    for key, value in overrides.items():
        section, _, name = key.partition(".")
        if not name or "." in name:
            raise ConfigError(key, value, "a key of the form section.key")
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
