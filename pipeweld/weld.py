"""The weld job: plan, time law, joint trajectories, dynamics, summary and report.

:func:`run_weld` runs the stages in order and returns a :class:`WeldResult`;
:func:`output_files` turns it into the contents of the output folder and
:func:`write_weld_outputs` writes them atomically. Only the latter touches files.

The joint trajectory follows the planner's C² joint path ``q(phi)`` at the
seam angle ``phi(t)`` of the time law, by the chain rule (no differencing)::

    dq/dt   = q'(phi) phi_dot
    d2q/dt2 = q''(phi) phi_dot^2 + q'(phi) phi_ddot

To add a stage (motors, structure, verification, plots): compute it in
:func:`run_weld` after the dynamics, keep its result in a new ``WeldResult``
field, add its key in :func:`weld_summary`, its section in
:func:`report_sections` and its files in :func:`output_files`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from pipeweld.config import Config
from pipeweld.exceptions import InfeasiblePath
from pipeweld.timing import TimeLaw, time_law_from_config

Array = NDArray[np.float64]

#: Columns of trajectory.csv, in order (SI units, world frame).
TRAJECTORY_COLUMNS: tuple[str, ...] = (
    "t", "phi", "tip_x", "tip_z", "tool_angle",
    *(f"q{i}" for i in range(1, 7)),
    *(f"dq{i}" for i in range(1, 7)),
    *(f"ddq{i}" for i in range(1, 7)),
    *(f"tau{i}" for i in range(1, 7)),
    *(f"fx{i}" for i in range(1, 7)),
    *(f"fz{i}" for i in range(1, 7)),
    "clearance",
)  # fmt: skip

#: Per-joint statistics in summary.json, under "q1".."q6".
JOINT_STATISTICS = (
    "peak_abs_effort",
    "rms_effort",
    "peak_abs_velocity",
    "peak_abs_acceleration",
    "peak_abs_power",
)


class JointPathLike(Protocol):
    """What the weld job needs of the planner's joint path (see pipeweld.planner)."""

    phi_start: float
    phi_end: float

    def evaluate(self, phi: Array) -> Any:
        """Return an object with ``q``, ``dq_dphi``, ``d2q_dphi2``, each (N, 6)."""


# --------------------------------------------------------------------------- trajectories
@dataclass(frozen=True)
class JointTrajectory:
    """Joint positions, velocities and accelerations at the sample times.

    Attributes:
        t: (N,) time [s].
        phi: (N,) seam angle [rad]; dphi [rad/s] and ddphi [rad/s^2] its rates.
        q: (N, 6) q1 [m], q2..q6 [rad].
        dq: (N, 6) joint velocities [m/s, rad/s].
        ddq: (N, 6) joint accelerations [m/s^2, rad/s^2].
    """

    t: Array
    phi: Array
    dphi: Array
    ddphi: Array
    q: Array
    dq: Array
    ddq: Array


def joint_trajectory(joint_path: JointPathLike, law: TimeLaw, t: Array) -> JointTrajectory:
    """Compose the joint path with the time law by the chain rule.

    Args:
        joint_path: smooth path q(phi) with analytic derivatives.
        law: the seam-angle time law.
        t: (N,) sample times [s].

    Returns:
        The joint trajectory at ``t``.
    """
    timed = law.evaluate(t)
    sample = joint_path.evaluate(timed.phi)
    dphi = timed.dphi[:, None]
    dq = sample.dq_dphi * dphi
    ddq = sample.d2q_dphi2 * dphi**2 + sample.dq_dphi * timed.ddphi[:, None]
    return JointTrajectory(
        t=timed.t,
        phi=timed.phi,
        dphi=timed.dphi,
        ddphi=timed.ddphi,
        q=np.asarray(sample.q, dtype=float),
        dq=dq,
        ddq=ddq,
    )


@dataclass(frozen=True)
class WeldTrajectory:
    """The timed weld: motion, tip, clearance and dynamics at every sample.

    Attributes:
        t: (N,) time [s].
        phi: (N,) seam angle [rad]; dphi [rad/s], ddphi [rad/s^2] its rates.
        q, dq, ddq: (N, 6) joint positions, velocities, accelerations (SI).
        tip_position_in_world: (N, 2) x, z of the electrode tip from the FK of q [m].
        tool_angle: (N,) absolute angle of link 6 from the FK of q [rad] (unwrapped).
        tip_error: (N,) distance of the tip from its seam target [m].
        tool_angle_error: (N,) tool angle minus its target phi + pi, wrapped [rad].
        clearance: (N,) min obstacle distance of links 2..5 [m] (to the pipe).
        dynamics: inverse dynamics along the trajectory (pipeweld.dynamics).
        floor_clearance: (N,) lowest height of the arm above the floor [m], if known.
        plinth_clearance: (N,) min distance of links 3..6 to the plinth column [m]
            (+inf when the column is no obstacle), if known.
    """

    t: Array
    phi: Array
    dphi: Array
    ddphi: Array
    q: Array
    dq: Array
    ddq: Array
    tip_position_in_world: Array
    tool_angle: Array
    tip_error: Array
    tool_angle_error: Array
    clearance: Array
    dynamics: Any
    floor_clearance: Array | None = None
    plinth_clearance: Array | None = None

    @property
    def power(self) -> Array:
        """(N, 6) mechanical power of each joint actuator, effort * velocity [W]."""
        return self.dynamics.effort * self.dq


def weld_trajectory(joints: JointTrajectory, model: Any, cfg: Config) -> WeldTrajectory:
    """Add the tip, the errors against the seam, the clearances and the dynamics.

    The clearances are computed from the forward kinematics of the sampled q
    (:func:`pipeweld.clearance.chain_clearance`, as the planner does), so they
    check the timed trajectory itself.

    Args:
        joints: joint trajectory from :func:`joint_trajectory`.
        model: ``pinocchio.Model`` of the robot.
        cfg: the configuration (link lengths, seam, obstacles).

    Returns:
        The weld trajectory.
    """
    from pipeweld.clearance import chain_clearance
    from pipeweld.dynamics import trajectory_dynamics
    from pipeweld.kinematics import forward_kinematics, wrap_angle
    from pipeweld.seam import seam_from_config, seam_points

    pose = forward_kinematics(joints.q, cfg.robot.lengths)
    seam = seam_from_config(cfg)
    target = seam_points(seam, joints.phi)
    tip = pose.tip_position_in_world
    column = joints.q[:, 0] if cfg.planner.plinth_obstacle else None
    clear = chain_clearance(
        pose.joint_positions_in_world, seam.centre_in_world, cfg.pipe.radius, column
    )
    dynamics = trajectory_dynamics(model, joints.q, joints.dq, joints.ddq)
    return WeldTrajectory(
        t=joints.t,
        phi=joints.phi,
        dphi=joints.dphi,
        ddphi=joints.ddphi,
        q=joints.q,
        dq=joints.dq,
        ddq=joints.ddq,
        tip_position_in_world=tip,
        tool_angle=pose.tool_angle,
        tip_error=np.linalg.norm(tip - target.tip_position_in_world, axis=-1),
        tool_angle_error=wrap_angle(pose.tool_angle - target.tool_angle),
        clearance=clear.pipe_min,
        dynamics=dynamics,
        floor_clearance=clear.floor_min,
        plinth_clearance=clear.plinth_min,
    )


def trajectory_table(traj: WeldTrajectory) -> tuple[tuple[str, ...], list[Array]]:
    """Columns of trajectory.csv: the names of :data:`TRAJECTORY_COLUMNS` and their arrays."""
    force = traj.dynamics.force_in_world
    columns = [
        traj.t,
        traj.phi,
        traj.tip_position_in_world[:, 0],
        traj.tip_position_in_world[:, 1],
        traj.tool_angle,
        *traj.q.T,
        *traj.dq.T,
        *traj.ddq.T,
        *np.asarray(traj.dynamics.effort).T,
        *force[:, :, 0].T,
        *force[:, :, 2].T,
        traj.clearance,
    ]
    return TRAJECTORY_COLUMNS, columns


# --------------------------------------------------------------------------- summary and report
def _rms_in_time(t: Array, values: Array) -> Array:
    """Time-weighted RMS (trapezoid rule) of each column of ``values`` over ``t``."""
    if len(t) < 2:
        return np.sqrt(np.mean(values**2, axis=0))
    sq = values**2
    integral = np.sum(0.5 * (sq[1:] + sq[:-1]) * np.diff(t)[:, None], axis=0)
    return np.sqrt(integral / (t[-1] - t[0]))


def joint_statistics(traj: WeldTrajectory, cfg: Config) -> dict[str, dict[str, Any]]:
    """Per-joint peaks, RMS and limits, keyed "q1".."q6" (SI units).

    Each entry has the keys of :data:`JOINT_STATISTICS` plus the position range,
    the peak horizontal/vertical joint forces, the joint's position, velocity and
    effort limits (as in the URDF) and whether the motion stays within them.
    """
    effort = np.asarray(traj.dynamics.effort)
    force = np.asarray(traj.dynamics.force_in_world)
    rms = _rms_in_time(traj.t, effort)
    power = np.abs(effort * traj.dq)
    out: dict[str, dict[str, Any]] = {}
    r = cfg.robot
    for j in range(6):
        v_limit = r.plinth_velocity_limit if j == 0 else r.velocity_limit
        e_limit = r.plinth_effort_limit if j == 0 else r.effort_limit
        if j == 0:
            lo, hi = r.plinth_travel
        else:
            lo, hi = -r.joint_limit, r.joint_limit
        peak_v = float(np.max(np.abs(traj.dq[:, j])))
        peak_e = float(np.max(np.abs(effort[:, j])))
        q_min, q_max = float(np.min(traj.q[:, j])), float(np.max(traj.q[:, j]))
        out[f"q{j + 1}"] = {
            "peak_abs_effort": peak_e,
            "rms_effort": float(rms[j]),
            "peak_abs_velocity": peak_v,
            "peak_abs_acceleration": float(np.max(np.abs(traj.ddq[:, j]))),
            "peak_abs_power": float(np.max(power[:, j])),
            "time_of_peak_effort": float(traj.t[int(np.argmax(np.abs(effort[:, j])))]),
            "min_position": q_min,
            "max_position": q_max,
            "peak_abs_force_x": float(np.max(np.abs(force[:, j, 0]))),
            "peak_abs_force_z": float(np.max(np.abs(force[:, j, 2]))),
            "velocity_limit": v_limit,
            "effort_limit": e_limit,
            "position_limits": [lo, hi],
            "within_position_limits": lo <= q_min and q_max <= hi,
            "within_velocity_limit": peak_v <= v_limit,
            "within_effort_limit": peak_e <= e_limit,
        }
    return out


def weld_summary(
    cfg: Config, path: Any, law: TimeLaw, traj: WeldTrajectory, timings: dict[str, float]
) -> dict[str, Any]:
    """The summary.json data (SI units; the README lists them).

    Args:
        cfg: the configuration.
        path: the planner's WeldPath.
        law: the time law.
        traj: the weld trajectory.
        timings: seconds per stage so far.
    """
    i_min = int(np.argmin(traj.clearance))
    joints = joint_statistics(traj, cfg)
    tip_error = max(float(np.max(traj.tip_error)), float(getattr(path, "max_tip_error", 0.0)))
    tool_error = max(
        float(np.max(np.abs(traj.tool_angle_error))),
        float(getattr(path, "max_tool_angle_error", 0.0)),
    )
    within_limits = all(
        s["within_position_limits"] and s["within_velocity_limit"] and s["within_effort_limit"]
        for s in joints.values()
    )
    summary: dict[str, Any] = {
        "config": cfg.name,
        "feasible": bool(path.feasible),
        "within_limits": within_limits,
        "pipe_diameter": cfg.pipe.diameter,
        "pipe_centre": [cfg.pipe.distance, cfg.pipe.centre_height],
        "seam_radius": cfg.seam_radius,
        "travel_speed": cfg.weld.travel_speed,
        "standoff": cfg.weld.standoff,
        "ramp_time": cfg.weld.ramp_time,
        "dt": cfg.weld.dt,
        "direction": cfg.weld.direction,
        "phi_start": law.phi_start,
        "phi_end": law.phi_end,
        "arc_length": law.arc_length,
        "ramp_arc_length": 0.5 * law.travel_speed * law.ramp_time,
        "peak_tangential_acceleration": law.peak_tangential_acceleration,
        "duration": law.duration,
        "samples": int(len(traj.t)),
        "plinth_height": float(traj.q[0, 0]),
        "min_clearance": float(traj.clearance[i_min]),
        "min_clearance_phi": float(traj.phi[i_min]),
        "min_clearance_time": float(traj.t[i_min]),
        "clearance_margin": cfg.planner.clearance_margin,
        "min_floor_clearance": _min_or_none(traj.floor_clearance),
        "min_plinth_clearance": _min_or_none(traj.plinth_clearance),
        "max_tip_error": tip_error,
        "max_tool_angle_error": tool_error,
        "max_tip_speed_error": _max_tip_speed_error(traj, law, cfg),
        "branch": _plain(getattr(path, "branch", None)),
        "winding": _plain(getattr(path, "winding", None)),
        **joints,
        "timings": {k: float(v) for k, v in timings.items()},
    }
    return summary


def _max_tip_speed_error(traj: WeldTrajectory, law: TimeLaw, cfg: Config) -> float:
    """Largest |tip speed from J(q) dq - the time law's speed| over the samples [m/s]."""
    from pipeweld.kinematics import task_jacobian

    twist = np.einsum("nij,nj->ni", task_jacobian(traj.q, cfg.robot.lengths), traj.dq)
    speed = np.linalg.norm(twist[:, :2], axis=1)
    return float(np.max(np.abs(speed - law.evaluate(traj.t).speed)))


def _min_or_none(values: Array | None) -> float | None:
    """Smallest value (None when unknown or +inf, i.e. no such obstacle)."""
    if values is None:
        return None
    low = float(np.min(values))
    return low if math.isfinite(low) else None


def _plain(value: Any) -> Any:
    """A JSON-friendly copy of a planner attribute (numpy values to Python)."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (str, int, float, bool, list, tuple, dict)) or value is None:
        return value
    return str(value)


def report_sections(summary: dict[str, Any]) -> list[tuple[str, str]]:
    """Sections of report.md as (heading, markdown body); later stages append theirs."""
    s = summary
    verdict = "**feasible**" if s["feasible"] else "**NOT feasible**"
    limits = "stay within" if s["within_limits"] else "**do not stay within**"
    config = "\n".join(
        [
            "| quantity | value |",
            "|---|---|",
            f"| pipe diameter | {s['pipe_diameter']:.4g} m |",
            f"| pipe centre (x, z) | ({s['pipe_centre'][0]:.4g}, {s['pipe_centre'][1]:.4g}) m |",
            f"| seam radius (R + standoff) | {s['seam_radius']:.6g} m |",
            f"| travel speed | {s['travel_speed'] * 60000.0:.4g} mm/min "
            f"({s['travel_speed']:.6g} m/s) |",
            f"| standoff | {s['standoff'] * 1000.0:.4g} mm |",
            f"| direction, start angle | {s['direction']}, "
            f"{math.degrees(s['phi_start']):.4g} deg |",
            f"| seam sweep | {math.degrees(abs(s['phi_end'] - s['phi_start'])):.4g} deg, "
            f"{s['arc_length']:.6g} m |",
            f"| ramps | {s['ramp_time']:.4g} s each, over {s['ramp_arc_length'] * 1000.0:.3g} mm "
            f"of seam below full speed; peak tangential acceleration "
            f"{s['peak_tangential_acceleration'] * 1000.0:.3g} mm/s² |",
            f"| duration, samples | {s['duration']:.6g} s, {s['samples']} at dt {s['dt']:.4g} s |",
        ]
    )
    feasibility = "\n".join(
        [
            f"The weld path is {verdict}; the joints {limits} the URDF position, velocity "
            "and effort limits.",
            "",
            f"- minimum clearance of links 2..5: {s['min_clearance'] * 1000.0:.2f} mm "
            f"at seam angle {math.degrees(s['min_clearance_phi']):.1f} deg, "
            f"t = {s['min_clearance_time']:.1f} s "
            f"(margin {s['clearance_margin'] * 1000.0:.0f} mm)",
            f"- largest tip error: {s['max_tip_error']:.3g} m; "
            f"largest tool-angle error: {s['max_tool_angle_error']:.3g} rad",
            f"- plinth (q1) held at {s['plinth_height']:.4g} m",
        ]
    )
    rows = [
        "| joint | peak abs effort | rms effort | peak abs velocity | peak abs acceleration "
        "| peak abs power | limits ok |",
        "|---|---|---|---|---|---|---|",
    ]
    for j in range(1, 7):
        st = s[f"q{j}"]
        e_unit, v_unit, a_unit = ("N", "m/s", "m/s²") if j == 1 else ("N·m", "rad/s", "rad/s²")
        ok = all(st[k] for k in ("within_position_limits", "within_velocity_limit",
                                 "within_effort_limit"))
        ok = "yes" if ok else "**no**"
        rows.append(
            f"| q{j} | {st['peak_abs_effort']:.4g} {e_unit} | {st['rms_effort']:.4g} {e_unit} "
            f"| {st['peak_abs_velocity']:.4g} {v_unit} "
            f"| {st['peak_abs_acceleration']:.4g} {a_unit} "
            f"| {st['peak_abs_power']:.4g} W | {ok} |"
        )
    timing = ", ".join(f"{k} {v:.2f} s" for k, v in s["timings"].items())
    outputs = (
        "trajectory.csv (one row per sample, SI, world frame), summary.json, robot.urdf, "
        "workcell.urdf, config.yaml (the configuration used)."
    )
    return [
        ("Configuration", config),
        ("Feasibility", feasibility),
        ("Joint peaks", "\n".join(rows)),
        ("Outputs", outputs),
        ("Timings", timing),
    ]


def weld_report(summary: dict[str, Any], sections: list[tuple[str, str]] | None = None) -> str:
    """report.md text: a title and the sections of :func:`report_sections`."""
    sections = report_sections(summary) if sections is None else sections
    parts = [f"# Weld report: {summary['config']}", ""]
    for heading, body in sections:
        parts += [f"## {heading}", "", body, ""]
    return "\n".join(parts)


# --------------------------------------------------------------------------- the job
@dataclass(frozen=True)
class WeldResult:
    """Everything the weld job computed.

    Attributes:
        cfg: the configuration.
        robot_urdf: robot URDF text.
        workcell_urdf: workcell URDF text.
        path: the planner's WeldPath.
        time_law: the seam time law.
        trajectory: the weld trajectory with its dynamics.
        summary: summary.json data.
        report: report.md text.
        timings: seconds per stage.
        motors: stepper-motor sizing (pipeweld.motors).
        structure: structural check of the links (pipeweld.structure).
        plots: diagram file contents keyed ``plots/<name>.<fmt>`` (pipeweld.diagrams).
        verification: the forward-dynamics verification (pipeweld.verification), or
            None when ``verify.enabled`` is false.
    """

    cfg: Config
    robot_urdf: str
    workcell_urdf: str
    path: Any
    time_law: TimeLaw
    trajectory: WeldTrajectory
    summary: dict[str, Any]
    report: str
    timings: dict[str, float] = field(default_factory=dict)
    motors: Any = None  # pipeweld.motors.MotorSizing
    structure: Any = None  # pipeweld.structure.StructureCheck
    plots: dict[str, bytes] = field(default_factory=dict)  # plots/<name>.<fmt> contents
    verification: Any = None  # pipeweld.verification.VerificationRun


class StageRunner(Protocol):
    """Runs a named stage and records its time (pipeweld.cli.Progress is one).

    A runner may also have ``long_stage`` (same signature) that shows progress
    while a long stage runs; :func:`run_weld` uses it for the planner, the
    diagrams and the verification.
    """

    timings: dict[str, float]

    def stage(self, name: str, func: Callable, *args: Any, **kwargs: Any) -> Any:
        """Run ``func(*args, **kwargs)`` as the stage ``name``."""


class _SilentStages:
    """A quiet StageRunner: records each stage's wall time [s]."""

    def __init__(self) -> None:
        self.timings: dict[str, float] = {}

    def stage(self, name: str, func: Callable, *args: Any, **kwargs: Any) -> Any:
        import time

        start = time.perf_counter()
        result = func(*args, **kwargs)
        self.timings[name] = time.perf_counter() - start
        return result


def _check_path(path: Any, law: TimeLaw) -> None:
    """Check that the planner's joint path covers the seam of the time law.

    Raises:
        InfeasiblePath: when its seam-angle range differs from the weld's by > 1e-9 rad.
    """
    jp = path.joint_path
    tol = 1e-9  # [rad]
    if abs(jp.phi_start - law.phi_start) > tol or abs(jp.phi_end - law.phi_end) > tol:
        raise InfeasiblePath(
            "the planned joint path does not cover the weld seam",
            phi=float(jp.phi_start),
            value=[float(jp.phi_start), float(jp.phi_end)],
            valid=f"the seam [{law.phi_start!r}, {law.phi_end!r}] rad",
        )


def _time_law_and_samples(cfg: Config) -> tuple[TimeLaw, Array]:
    """The time law of ``cfg`` and its sample times [s] (validates the weld settings)."""
    law = time_law_from_config(cfg)
    return law, law.sample_times(cfg.weld.dt)


def run_weld(
    cfg: Config,
    stages: StageRunner | None = None,
    plan: Callable[[Config], Any] | None = None,
    plot_format: str | None = None,
) -> WeldResult:
    """Run the weld job on ``cfg``: every stage in order, no file written.

    Args:
        cfg: the configuration.
        stages: runs and times each stage (e.g. ``pipeweld.cli.Progress``);
            ``None`` runs them silently.
        plan: the planner, ``cfg -> WeldPath``; ``None`` is
            :func:`pipeweld.planner.plan_weld_path`.
        plot_format: format of the diagrams in ``plots/`` (``png``, ``pdf``, ``svg``);
            ``None`` (the default) renders none; the CLI asks for png.

    Returns:
        The result; ``summary["feasible"]`` tells whether the path is feasible.

    Raises:
        ConfigError: on a bad weld setting (e.g. ramps longer than the weld).
        InfeasiblePath: when the planner finds no path at all.
    """
    from pipeweld.description import render_workcell_urdf
    from pipeweld.model import load_model

    run = stages if stages is not None else _SilentStages()
    long = getattr(run, "long_stage", run.stage)  # shows progress while it runs, if it can
    # Cheap checks first, so that a bad setting fails before the planner runs.
    law, t = run.stage("time law", _time_law_and_samples, cfg)
    if plan is None:
        from pipeweld.planner import plan_weld_path as plan
    robot = run.stage("robot model", load_model, cfg)
    workcell = run.stage("workcell urdf", render_workcell_urdf, cfg)
    path = long("plan weld path", plan, cfg)
    _check_path(path, law)
    joints = run.stage("joint trajectory", joint_trajectory, path.joint_path, law, t)
    traj = run.stage("dynamics", weld_trajectory, joints, robot.model, cfg)
    # Later stages (motors, structure, verification) go here, before the summary.
    from pipeweld.motors import size_motors
    from pipeweld.structure import check_structure

    motors = run.stage("motor sizing", size_motors, traj, cfg)
    structure = run.stage("structural check", check_structure, traj, cfg)
    plots: dict[str, bytes] = {}
    if plot_format is not None:
        from pipeweld.diagrams import render_diagrams

        plots = long("diagrams", render_diagrams, traj, cfg, plot_format, structure)
    verification = None
    if cfg.verify.enabled:
        from pipeweld import verification as ver

        verification = long(
            "verification", ver.run_verification, cfg, robot.model, path.joint_path, law
        )
        if plot_format is not None:
            plots["verification_xy." + plot_format] = ver.verification_xy_png(
                verification, cfg.pipe.radius, fmt=plot_format
            )
    summary = run.stage("summary", weld_summary, cfg, path, law, traj, dict(run.timings))
    summary["motors"] = motors.to_dict()
    summary["structure"] = structure.to_dict()
    sections = report_sections(summary)
    sections[-2:-2] = [motors.report_section(), structure.report_section()]
    if verification is not None:
        summary["verification"] = ver.verification_summary(verification, cfg)
        sections[-2:-2] = [
            ("Forward-dynamics verification", ver.verification_report(summary["verification"]))
        ]
    report = weld_report(summary, sections)
    return WeldResult(
        cfg=cfg,
        robot_urdf=robot.urdf,
        workcell_urdf=workcell,
        path=path,
        time_law=law,
        trajectory=traj,
        summary=summary,
        report=report,
        timings=dict(run.timings),
        motors=motors,
        structure=structure,
        plots={f"plots/{name}": data for name, data in plots.items()},
        verification=verification,
    )


# --------------------------------------------------------------------------- outputs
def output_files(result: WeldResult) -> dict[str, str | bytes]:
    """Contents of the output folder, keyed by relative path (e.g. ``plots/q.png``)."""
    import yaml

    from pipeweld.writers import csv_text, json_text

    header, columns = trajectory_table(result.trajectory)
    files: dict[str, str | bytes] = {
        "robot.urdf": result.robot_urdf,
        "workcell.urdf": result.workcell_urdf,
        "trajectory.csv": csv_text(header, columns),
        "summary.json": json_text(result.summary),
        "report.md": result.report,
        "config.yaml": yaml.safe_dump(result.cfg.to_dict(), sort_keys=False),
        **result.plots,
    }
    if result.verification is not None:
        from pipeweld.verification import verification_table

        files["verification.csv"] = csv_text(*verification_table(result.verification.closed_loop))
    return files


def write_weld_outputs(result: WeldResult, out_dir: str | Path) -> Path:
    """Write the output folder atomically: built in a temporary folder, then swapped in.

    Args:
        result: the weld result.
        out_dir: the output folder; its parent folders are created.

    Returns:
        The output folder.

    Raises:
        OutputPathError: when ``out_dir`` exists and is not a folder.
    """
    from pipeweld.exceptions import OutputPathError
    from pipeweld.writers import atomic_output_dir, atomic_write_bytes

    out_dir = Path(out_dir)
    files = output_files(result)
    try:
        out_dir.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        reason = f"cannot create its parent folder ({exc.strerror})"
        raise OutputPathError(out_dir, reason) from None
    with atomic_output_dir(out_dir) as tmp:
        for name, content in files.items():
            target = tmp / name
            target.parent.mkdir(parents=True, exist_ok=True)
            data = content if isinstance(content, bytes) else content.encode("utf-8")
            atomic_write_bytes(target, data)
    return out_dir
