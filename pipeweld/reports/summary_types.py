"""The keys of the weld job's summary.json, as types mypy checks at every read.

summary.json is the document a user's script reads, so its keys are a public interface:
:class:`WeldSummary` names each top-level key once with its type and unit,
:class:`JointStatistics` the ``q1``..``q6`` entries and :class:`Reason` one entry of
``reasons``. :func:`pipeweld.reports.weld_report.weld_summary` builds the first part,
the weld job adds the parts of its later stages (the optional keys); every reader
(report.md, the CLI's verdict, the 3-D verdict) indexes these types, so a misspelt or
missing key is a mypy error instead of a KeyError at run time. docs/outputs.md
describes the same keys for users.
"""

from __future__ import annotations

from typing import TypedDict

from pipeweld.outputs.json_value import JsonObject

__all__ = [
    "EffortSummary",
    "GainSummary",
    "ArcSummary",
    "JointStatistics",
    "Provenance",
    "Reason",
    "RunSummary",
    "VerificationSummary",
    "WeldSummary",
]


class Reason(TypedDict):
    """Why the weld is not feasible: one broken margin or limit (SI units).

    ``check`` is e.g. ``effort_limit``, ``pipe_clearance`` or ``collision_3d``;
    ``subject`` the joint (``q2``), obstacle or body pair; ``value`` the peak or the
    smallest clearance and ``limit`` what it is held to; ``time`` [s] (None when the
    samples have no times) and ``phi`` [rad] where it happens; ``message`` one line
    for a person.
    """

    check: str
    subject: str
    value: float
    limit: float
    time: float | None
    phi: float
    message: str


class JointStatistics(TypedDict):
    """One joint's peaks, RMS and URDF limits over the weld (m or rad, N or N·m, W)."""

    peak_abs_effort: float
    rms_effort: float
    peak_abs_velocity: float
    peak_abs_acceleration: float
    peak_abs_power: float
    time_of_peak_effort: float
    min_position: float
    max_position: float
    peak_abs_force_x: float
    peak_abs_force_z: float
    velocity_limit: float
    effort_limit: float
    position_limits: list[float]
    within_position_limits: bool
    within_velocity_limit: bool
    within_effort_limit: bool


class Provenance(TypedDict):
    """What made a job's outputs, and when (the ``provenance`` key of summary.json).

    ``pipeweld_version`` of the installed distribution, ``config_sha256`` of the
    settings (:func:`pipeweld.config.job_config.config_digest`) and ``created_utc``
    (ISO 8601, seconds, ``Z``).
    """

    pipeweld_version: str
    config_sha256: str
    created_utc: str


class EffortSummary(TypedDict):
    """The ``torque_bound`` key: the path's peaks against the search grid's bounds [N·m].

    Lists are per joint of links 2..6 (``joints``); a bound with no path is None.
    ``pointwise``: no pose sequence needs less; ``continuous``: the best continuous grid
    path's peak; ``pointwise_seam_angle`` [rad] where the pointwise bound is met;
    ``grid_step`` [rad]; ``weights`` the planner's effort weights; ``peak`` the timed
    trajectory's (RNEA) peaks; ``grid_peaks`` the search's lexicographic peaks;
    ``ratio_to_continuous`` peak / continuous bound; ``consistent`` the bounds' self-check.
    """

    joints: list[str]
    pointwise: list[float | None]
    continuous: list[float | None]
    weighted_pointwise: float | None
    weighted_continuous: float | None
    pointwise_seam_angle: list[float]
    grid_step: float
    objective: str
    weights: list[float]
    peak: list[float]
    weighted_peak: float
    grid_peaks: list[float]
    ratio_to_continuous: list[float | None]
    consistent: bool


class GainSummary(TypedDict):
    """The verification's feedback gains: natural frequency [rad/s], damping [-], kp, kd, ki."""

    natural_frequency: float
    damping_ratio: float
    kp: float
    kd: float
    ki: float


class RunSummary(TypedDict):
    """One forward-dynamics run of the verification (SI units: m, rad, s).

    ``step`` is the RK4 step [s]; ``first_time_standoff_error_exceeds_tolerance`` [s] is
    None when the standoff error never exceeds its tolerance.
    """

    control_law: str
    integrator: str
    step: float
    steps: int
    completed: bool
    stop_reason: str
    simulated_time: float
    peak_standoff_error: float
    peak_tool_angle_error: float
    peak_tracking_error: float
    peak_joint_error: float
    first_time_standoff_error_exceeds_tolerance: float | None


class VerificationSummary(RunSummary):
    """The ``verification`` key: the closed-loop run, its settings and the open-loop run.

    The what-if settings are ``verify``'s (torque and force limits [N·m, N], 0 = none; noise
    std [rad, rad/s] and its seed; tip payload error [kg]); ``on_seam`` is the verdict
    against the standoff [m] and tool-angle [rad] tolerances.
    """

    gains: GainSummary | None
    torque_limit: float
    force_limit: float
    noise_std: float
    noise_rate_std: float
    seed: int
    payload_error: float
    standoff_tolerance: float
    tool_angle_tolerance: float
    on_seam: bool
    open_loop: RunSummary | None


class ArcSummary(TypedDict):
    """One arc of a procedure's weld in summary.json's ``arcs`` (SI units).

    ``pass_number`` counts from 1, as procedure.csv's ``pass``; ``half`` is ``A``/``B``
    of a double-up pass or ``whole``; ``start_time`` is where the arc starts on
    trajectory.csv's clock and ``duration`` its arc-on time, ramps included [s]; the
    verification peaks are None without a verification.
    """

    pass_number: int
    name: str
    half: str
    direction: str
    radius: float
    phi_start: float
    phi_end: float
    start_time: float
    duration: float
    arc_length: float
    branch: str
    winding: int
    min_clearance: float
    max_tip_error: float
    max_tip_speed_error: float
    peak_standoff_error: float | None
    peak_tool_angle_error: float | None


class _WeldSummaryFirst(TypedDict):
    """The keys :func:`pipeweld.reports.weld_report.weld_summary` writes (all required)."""

    config: str
    feasible: bool
    within_limits: bool
    collision_free: bool
    reasons: list[Reason]
    pipe_diameter: float
    pipe_centre: list[float]
    seam_radius: float
    travel_speed: float
    standoff: float
    ramp_time: float
    dt: float
    direction: str
    phi_start: float
    phi_end: float
    arc_length: float
    ramp_arc_length: float
    peak_tangential_acceleration: float
    duration: float
    samples: int
    plinth_height: float
    min_clearance: float
    min_clearance_phi: float
    min_clearance_time: float
    clearance_margin: float
    min_floor_clearance: float | None
    min_plinth_clearance: float | None
    max_tip_error: float
    max_tool_angle_error: float
    max_tip_speed_error: float
    branch: str
    winding: int
    q1: JointStatistics
    q2: JointStatistics
    q3: JointStatistics
    q4: JointStatistics
    q5: JointStatistics
    q6: JointStatistics
    timings: dict[str, float]


class WeldSummary(_WeldSummaryFirst, total=False):
    """summary.json of the weld job (SI units: m, s, rad, N·m).

    The verdict (``feasible`` = ``collision_free`` and ``within_limits``, and the
    ``reasons`` when not), the weld's settings and time law, the smallest clearances and
    the path's errors, per-joint statistics under ``q1``..``q6``, and the stage timings
    [s]; the optional keys (those of this class, not of its first part) are added by the
    weld job after its later stages. ``clearance_margin`` is the pipe-clearance
    requirement's margin [m] (:data:`pipeweld.planning.requirements.pipe_clearance.FIELD`).
    """

    torque_bound: EffortSummary | None
    motors: JsonObject
    motors_mounted: JsonObject | None
    structure: JsonObject
    collision_3d: JsonObject
    verification: VerificationSummary
    arcs: list[ArcSummary]
    provenance: Provenance
