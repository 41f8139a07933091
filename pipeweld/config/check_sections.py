"""The checks' configuration sections: motors, structure, verification, design, the job.

One frozen dataclass per section, declared as :mod:`pipeweld.config.workcell_sections`'
are (default, check and doc per field; SI units).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pipeweld.config.field_checks import (
    Check,
    each,
    each_or_empty,
    in_range,
    known_material,
    one_of,
    spec,
)
from pipeweld.config.motion_sections import MIN_STEP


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


def increasing_pair(lo: float, hi: float) -> Check:
    """Return a check of ``[smallest, largest]``, both in [lo, hi], smallest < largest."""
    bounds = in_range(lo, hi)

    def check(values: tuple) -> str | None:
        if not isinstance(values, tuple):  # asked what one value must be
            return bounds(values)
        if len(values) != 2 or any(bounds(v) is not None for v in values):
            return f"[smallest, largest], each {bounds(math.nan)}"
        if not values[0] < values[1]:
            return "[smallest, largest] with smallest < largest"
        return None

    return check


def range_or_empty(lo: float, hi: float) -> Check:
    """Return a check of ``[]`` (derive it) or an increasing pair in [lo, hi]."""
    pair = increasing_pair(lo, hi)

    def check(values: tuple) -> str | None:
        if not isinstance(values, tuple):  # asked what one value must be
            return pair(values)
        err = None if len(values) == 0 else pair(values)
        return None if err is None else f"[] or {err}"

    return check


@dataclass(frozen=True)
class DesignConfig:
    """The sizing loop of ``pipeweld design`` (pipeweld.design.fixed_point)."""

    max_rounds: int = spec(10, in_range(1, 10), "most rounds of the fixed-point sizing loop [-]")
    objective: str = spec(
        "mass", one_of("mass", "price", "pareto"),
        "pick the lightest parts, or the cheapest where every candidate has a list price; "
        "pareto (design --optimize): the front over moving mass and price, parts the lightest",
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
    optimize: bool = spec(
        False, None, "search the plinth distance and L2..L6 with Optuna (design --optimize)"
    )
    distance_range: tuple[float, ...] = spec(
        (), range_or_empty(0.01, 1000.0),
        "smallest and largest plinth distance the optimiser tries [m]; "
        "[] = [0.3, 1.0] x pipe.distance",
    )
    link_length_ranges: tuple[tuple[float, ...], ...] = spec(
        (), each_or_empty(increasing_pair(0.01, 100.0), 5),
        "[smallest, largest] of each of L2..L6 the optimiser tries [m]; "
        "[] = design.length_scale_range x each configured length",
    )
    trials: int = spec(64, in_range(1, 100_000), "candidates the optimiser evaluates [-]")
    batch: int = spec(
        4, in_range(1, 1024),
        "candidates asked per batch and evaluated in parallel (the history does not "
        "depend on the workers) [-]",
    )
    seed: int = spec(0, in_range(0, 2**32 - 1), "seed of the optimiser's sampler [-]")


@dataclass(frozen=True)
class JobConfig:
    """Resources of the whole job, estimated from the other sections by config.workload."""

    # 4 GB: ten times the paper job's estimate (its peak RSS is 0.32 GB), and a quarter of
    # a 16 GB machine, so that a few jobs can run side by side.
    max_memory: float = spec(4e9, in_range(1e6, 1e15), "largest estimated peak memory of a job [B]")
