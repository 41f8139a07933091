"""The sections of a pipeweld configuration: one frozen dataclass per concern.

Each field declares its default, its check and its doc (:func:`~pipeweld.config.field_checks.spec`),
so that a bad value fails with a :class:`~pipeweld.exceptions.ConfigError` naming the
dotted field and the value. Every value is in SI units. :class:`~pipeweld.config.job_config.Config`
holds one of each.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pipeweld.config.field_checks import (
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
    """Resources of the whole job, estimated from the other sections by config.workload."""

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


