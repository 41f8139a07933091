"""The work a configuration implies, counted from its numbers before anything is allocated.

A few settings multiply the job's arrays: a travel speed of 1e-7 m/s makes the
weld last 3.2e7 s, and at ``weld.dt = 0.1`` s that is 3.2e8 trajectory rows; a
``verify.dt`` of 1e-9 s asks for 6e11 RK4 steps. :func:`check_work` counts that
work from the configuration alone and refuses it with a
:class:`~pipeweld.exceptions.ConfigError` naming the field that causes it and the
limit (itself a config field) before a single array exists. The counts are
those the stages compute (``tests/config/test_workload.py`` checks them against the
stages):

* weld samples, :meth:`pipeweld.motion.time_law.TimeLaw.sample_times`: the weld lasts
  ``T = rho * span / V + T_r`` (seam radius rho, seam angle span, travel speed V,
  ramp time T_r) and is sampled at ``0, dt, 2 dt, ...`` plus the end time T;
* RK4 steps of one verification run, :func:`pipeweld.simulation.simulator.simulate`:
  ``ceil(T / verify.dt)``; the job runs one closed-loop run and, with
  ``verify.open_loop``, one open-loop run;
* ladder nodes of the planner's search, :func:`pipeweld.planning.search.build_ladder`:
  ``n = max(12, round(2 pi / grid_step))`` grid points per free angle on rungs spaced
  ``RUNG_STEPS * 2 pi / n`` along the seam, ``rungs * n^2`` nodes per elbow branch, every
  branch held at once (its nodes, efforts and edge routes);
* section-load stations of the structural check, ``samples * 5 links * stations``.

Memory and time are linear in these counts with coefficients measured on the
paper's weld (tracemalloc peaks and wall times on a 2-core machine, 2026-12):
they are estimates, good to a factor of about two, meant to refuse what cannot
run rather than to predict what can.

The same module checks that the fixed steps are sound: the trajectory's
seam-angle step per sample (``V dt / rho``) must resolve the motion, and the
verification's RK4 step must keep the closed-loop error dynamics stable
(:func:`rk4_stability_limit`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pipeweld.exceptions import ConfigError

#: Memory [B] of the job before its arrays: interpreter, numpy, Pinocchio, the model.
BASE_MEMORY = 250e6
#: Memory [B] per trajectory sample: joint arrays, dynamics, summary, CSV text.
SAMPLE_MEMORY = 6.5e3
#: Memory [B] per trajectory sample and section-load station (5 links, loads, temporaries).
STATION_MEMORY = 270.0
#: Memory [B] per RK4 step of one verification run (state, torques, desired, seam errors).
STEP_MEMORY = 600.0
#: Memory [B] per ladder node and branch: angles, constraint masks, winding, efforts,
#: clearance, the objective's costs, and 25 int16 edge routes (50 B).
NODE_MEMORY = 130.0
#: Rungs of the ladder are this many grid steps apart (pipeweld.planning.search.RUNG_STEPS).
RUNG_STEPS = 2
#: Time [s] per trajectory sample (dynamics, sizing, outputs).
SAMPLE_TIME = 2e-4
#: Time [s] per trajectory sample and station of the structural check.
STATION_TIME = 6e-6
#: Time [s] per RK4 step (four ABA and RNEA calls).
STEP_TIME = 5e-5
#: Time [s] per ladder node and search.
NODE_TIME = 2e-6
#: Fine-check samples per planner sample (pipeweld.planning.planner.FINE_FACTOR).
FINE_FACTOR = 10
#: RK4's stability limit on the negative real axis: |R(-x)| = 1 at x = 2.7853 (R the
#: RK4 amplification polynomial, :func:`rk4_amplification`).
RK4_REAL_AXIS_LIMIT = 2.785293563405282


@dataclass(frozen=True)
class WorkInputs:
    """The numbers of a configuration that size the job (SI units).

    Attributes:
        seam_radius: rho = R + standoff [m].
        seam_angle_span: |phi_end - phi_start| [rad], as the seam computes it.
        travel_speed: V [m/s] (``weld.travel_speed``).
        ramp_time: T_r [s] (``weld.ramp_time``).
        weld_dt: trajectory sample period [s] (``weld.dt``).
        verify_runs: RK4 runs of the verification: 0 (disabled), 1 or 2 (with open loop).
        verify_dt: RK4 step [s] (``verify.dt``).
        grid_step: ladder grid step [rad] (``planner.grid_step``).
        sample_spacing: planner sample spacing [rad] (``planner.sample_spacing``).
        branches: elbow branches searched, 1 or 2 (``planner.elbow`` auto).
        stations: section-load stations per link (``structure.stations``).
        arc_duration: a procedure's bound of its arcs' arc-on time [s], or None for the
            single weld (then the duration is the time law's).
        fastest_speed: the largest travel speed [m/s], for the seam-angle step
            (``travel_speed`` when None).
        speed_field: the field of ``travel_speed`` in errors (a procedure's slowest sector).
    """

    seam_radius: float
    seam_angle_span: float
    travel_speed: float
    ramp_time: float
    weld_dt: float
    verify_runs: int
    verify_dt: float
    grid_step: float
    sample_spacing: float
    branches: int
    stations: int
    arc_duration: float | None = None
    fastest_speed: float | None = None
    speed_field: str = "weld.travel_speed"

    @property
    def duration(self) -> float:
        """Weld duration T = rho * span / V + T_r [s], as the time law computes it.

        A procedure's is its bound ``arc_duration``.
        """
        if self.arc_duration is not None:
            return self.arc_duration
        return self.seam_radius * self.seam_angle_span / self.travel_speed + self.ramp_time


@dataclass(frozen=True)
class WorkLimits:
    """The limits of a configuration's work (config fields, docs/configuration.md).

    Attributes:
        max_samples: most trajectory samples (``weld.max_samples``).
        max_steps: most RK4 steps per verification run (``verify.max_steps``).
        max_memory: largest estimated peak memory [B] (``job.max_memory``).
        max_angle_step: largest seam-angle step per trajectory sample [rad]
            (``weld.max_angle_step``).
    """

    max_samples: int
    max_steps: int
    max_memory: float
    max_angle_step: float


@dataclass(frozen=True)
class WorkEstimate:
    """The work a configuration implies.

    Attributes:
        weld_samples: trajectory samples (rows of trajectory.csv); a float, since
            a hostile setting may ask for more than any integer array holds.
        verify_steps: RK4 steps of one verification run (0 when disabled).
        verify_runs: verification runs (0, 1 or 2).
        ladder_nodes: nodes of one elbow branch's ladder.
        ladder_searches: elbow branches searched (each held in memory at once).
        planner_samples: samples of the planner's fine check.
        station_samples: trajectory samples times stations times 5 links.
        memory: estimated peak memory [B].
        time: estimated wall time [s], worst case (every ladder search runs).
    """

    weld_samples: float
    verify_steps: float
    verify_runs: int
    ladder_nodes: float
    ladder_searches: int
    planner_samples: float
    station_samples: float
    memory: float
    time: float


def weld_sample_count(duration: float, dt: float) -> float:
    """Samples of :meth:`TimeLaw.sample_times` for a weld of ``duration`` [s] at period ``dt``.

    ``floor(T / dt)`` whole periods, plus the sample at 0, plus the end time unless
    a multiple of ``dt`` lies within ``1e-9 dt`` of it (the same rounding as the law).
    """
    ratio = duration / dt * (1.0 + 1e-12)
    if not ratio < 2.0**52:  # too many to count exactly; far above any limit
        return ratio + 2.0
    n = math.floor(ratio)
    return float(n + 1 + (1 if duration - n * dt > 1e-9 * dt else 0))


def rk4_step_count(duration: float, dt: float) -> float:
    """RK4 steps of :func:`simulate` over ``[0, duration]`` [s] at step ``dt`` [s]."""
    ratio = duration / dt - 1e-9
    if not ratio < 2.0**52:
        return ratio + 1.0
    return float(max(1, math.ceil(ratio)))


def ladder_grid_count(grid_step: float) -> int:
    """Grid points per free angle over 2 pi of the ladder search."""
    return max(12, int(round(2.0 * math.pi / grid_step)))


def seam_sample_count(span: float, spacing: float) -> float:
    """Samples of :func:`pipeweld.geometry.seam.seam_angles` over ``span`` at ``spacing`` [rad]."""
    return float(max(int(math.ceil(span / spacing - 1e-9)) + 1, 2))


def estimate_work(inputs: WorkInputs) -> WorkEstimate:
    """Count the samples, steps and nodes of a job and estimate its memory [B] and time [s]."""
    duration = inputs.duration
    samples = weld_sample_count(duration, inputs.weld_dt)
    steps = rk4_step_count(duration, inputs.verify_dt) if inputs.verify_runs else 0.0
    n = ladder_grid_count(inputs.grid_step)
    nodes = seam_sample_count(inputs.seam_angle_span, RUNG_STEPS * 2.0 * math.pi / n) * n * n
    searches = inputs.branches
    fine = seam_sample_count(inputs.seam_angle_span, inputs.sample_spacing / FINE_FACTOR)
    stations = samples * 5.0 * inputs.stations
    after_plan = (
        samples * SAMPLE_MEMORY
        + samples * inputs.stations * STATION_MEMORY
        + steps * inputs.verify_runs * STEP_MEMORY
    )
    memory = BASE_MEMORY + max(nodes * searches * NODE_MEMORY, after_plan)
    time = (
        nodes * searches * NODE_TIME
        + samples * (SAMPLE_TIME + inputs.stations * STATION_TIME)
        + steps * inputs.verify_runs * STEP_TIME
    )
    return WorkEstimate(
        weld_samples=samples,
        verify_steps=steps,
        verify_runs=inputs.verify_runs,
        ladder_nodes=nodes,
        ladder_searches=searches,
        planner_samples=fine,
        station_samples=stations,
        memory=memory,
        time=time,
    )


# --------------------------------------------------------------------------- RK4 stability
def rk4_amplification(z: complex) -> complex:
    """RK4's amplification ``R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24`` on ``x' = lambda x``.

    One RK4 step of size h multiplies a mode of eigenvalue lambda by ``R(h lambda)``;
    the mode stays bounded iff ``|R(h lambda)| <= 1``.
    """
    return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)))


def _ray_limit(direction: complex) -> float:
    """Largest r with ``|R(r direction)| <= 1`` on all of [0, r], for a unit ``direction``."""
    step, r = 0.01, 0.0
    while abs(rk4_amplification((r + step) * direction)) <= 1.0:
        r += step
        if r > 10.0:  # RK4's region lies within |z| < 3: unreachable for Re(direction) < 0
            return math.inf
    lo, hi = r, r + step
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if abs(rk4_amplification(mid * direction)) <= 1.0 else (lo, mid)
    return lo


def error_poles(damping_ratio: float, law: str = "computed_torque") -> list[complex]:
    """Poles of a joint's closed-loop error dynamics in units of wn (upper half plane).

    Computed torque with an exact model gives ``e'' + 2 zeta wn e' + wn^2 e = 0``:
    ``s / wn = -zeta +- sqrt(zeta^2 - 1)``. The PID law adds a third pole at ``-wn``
    (:meth:`pipeweld.simulation.control.ControlGains.feedback_gains`). For
    ``feedforward_pd`` these are the poles at the start inertia only (the inertia
    ratio moves them along the weld); open loop has none.
    """
    if law == "open_loop":
        return []
    z = damping_ratio
    if z >= 1.0:
        root = math.sqrt(z * z - 1.0)
        poles = [complex(-z - root, 0.0), complex(-z + root, 0.0)]
    else:
        poles = [complex(-z, math.sqrt(1.0 - z * z))]
    if law == "computed_torque_pid":
        poles.append(complex(-1.0, 0.0))
    return poles


def rk4_stability_limit(damping_ratio: float, law: str = "computed_torque") -> float:
    """Largest ``wn * dt`` at which RK4 keeps the closed-loop error dynamics stable.

    Every pole ``wn p`` must satisfy ``|R(dt wn p)| <= 1``. For a real pole that is
    ``dt wn |p| <= 2.785`` (:data:`RK4_REAL_AXIS_LIMIT`); at critical damping
    (zeta = 1, the double pole -wn) ``wn dt <= 2.785``; an overdamped loop is limited by
    its fast pole ``wn (zeta + sqrt(zeta^2 - 1))``; an underdamped pair by the RK4
    boundary along the pole's direction (2.83 on the imaginary axis).

    Returns:
        The bound on ``wn * dt`` [-] (``inf`` for open loop).
    """
    bounds = [_ray_limit(p / abs(p)) / abs(p) for p in error_poles(damping_ratio, law)]
    return min(bounds, default=math.inf)


# --------------------------------------------------------------------------- checks
def _blame(candidates: list[tuple[str, float, float]]) -> tuple[str, float]:
    """The (field, value) of the candidate with the largest factor over the paper's setting."""
    name, value, _ = max(candidates, key=lambda c: c[2])
    return name, value


def check_work(inputs: WorkInputs, limits: WorkLimits, reference: WorkInputs) -> WorkEstimate:
    """Refuse a configuration whose work is above its limits; return the estimate.

    The error names the field that departs most from ``reference`` (the paper's
    setting) in the direction that makes the work grow, its value and the limit.

    Raises:
        ConfigError: on too many samples or RK4 steps, too large a seam-angle step
            per sample, or too much estimated memory.
    """
    est = estimate_work(inputs)
    v, dt, rho = inputs.travel_speed, inputs.weld_dt, inputs.seam_radius
    ref = reference
    slow = (inputs.speed_field, v, ref.travel_speed / v)
    long_ramp = ("weld.ramp_time", inputs.ramp_time, inputs.ramp_time / max(ref.duration, 1e-300))
    big = ("pipe.diameter", 2.0 * rho, rho / ref.seam_radius)
    samples_blame = _blame([("weld.dt", dt, ref.weld_dt / dt), slow, long_ramp, big])
    if not est.weld_samples <= limits.max_samples:
        field, value = samples_blame
        raise ConfigError(
            field,
            value,
            (
                f"at most weld.max_samples = {limits.max_samples:.3g} trajectory samples: "
                f"weld.travel_speed {v:.3g} m/s with weld.dt {dt:.3g} s over a "
                f"{rho * inputs.seam_angle_span:.3g} m seam gives {est.weld_samples:.2g}"
            ),
        )
    fast = v if inputs.fastest_speed is None else inputs.fastest_speed
    step = fast * dt / rho
    if not step <= limits.max_angle_step:
        field, value = _blame(
            [("weld.dt", dt, dt / ref.weld_dt),
             ("weld.travel_speed", fast, fast / ref.travel_speed)]
        )
        raise ConfigError(
            field,
            value,
            (
                f"at most weld.max_angle_step = {limits.max_angle_step:.3g} rad of seam angle per "
                f"sample: weld.travel_speed {v:.3g} m/s * weld.dt {dt:.3g} s / seam radius "
                f"{rho:.3g} m = {step:.3g} rad"
            ),
        )
    if not est.verify_steps <= limits.max_steps:
        h = inputs.verify_dt
        field, value = _blame([("verify.dt", h, ref.verify_dt / h), slow, long_ramp])
        raise ConfigError(
            field,
            value,
            (
                f"at most verify.max_steps = {limits.max_steps:.3g} RK4 steps per run: verify.dt "
                f"{h:.3g} s over the {inputs.duration:.3g} s weld gives {est.verify_steps:.2g}"
            ),
        )
    if not est.memory <= limits.max_memory:
        raise ConfigError(
            *_memory_blame(inputs, est, estimate_work(ref), samples_blame),
            (
                f"at most job.max_memory = {limits.max_memory:.3g} B of estimated peak memory; "
                f"this job needs about {est.memory:.2g} B ({est.weld_samples:.3g} samples x "
                f"{inputs.stations} stations, {est.verify_runs} x {est.verify_steps:.3g} RK4 "
                f"steps, {est.ladder_nodes:.3g} ladder nodes)"
            ),
        )
    return est


def _memory_blame(
    inputs: WorkInputs, est: WorkEstimate, ref: WorkEstimate, samples_blame: tuple[str, float]
) -> tuple[str, float]:
    """The field that multiplies the memory most over the paper's, and its value."""
    factors = [
        ("planner.grid_step", inputs.grid_step, est.ladder_nodes / ref.ladder_nodes),
        (
            "structure.stations",
            inputs.stations,
            inputs.stations * 5.0 * ref.weld_samples / ref.station_samples,
        ),
        (*samples_blame, est.weld_samples / ref.weld_samples),
        ("verify.dt", inputs.verify_dt, est.verify_steps / max(ref.verify_steps, 1.0)),
    ]
    return _blame(factors)


def check_rk4_step(
    law: str,
    natural_frequency: float,
    damping_ratio: float,
    dt: float,
    reference: tuple[float, float, float],
) -> None:
    """Refuse an RK4 step at which the closed-loop error dynamics are unstable.

    Args:
        law: the torque law (``verify.law``).
        natural_frequency: wn [rad/s].
        damping_ratio: zeta [-].
        dt: the RK4 step [s].
        reference: the paper's (wn, zeta, dt), to name the field that departs most.

    Raises:
        ConfigError: when ``wn * dt`` exceeds :func:`rk4_stability_limit`.
    """
    bound = rk4_stability_limit(damping_ratio, law)
    if natural_frequency * dt <= bound:
        return
    wn0, zeta0, dt0 = reference
    field, value = _blame(
        [
            ("verify.dt", dt, dt / dt0),
            ("verify.natural_frequency", natural_frequency, natural_frequency / wn0),
            ("verify.damping_ratio", damping_ratio, damping_ratio / zeta0),
        ]
    )
    raise ConfigError(
        field,
        value,
        (
            f"verify.natural_frequency * verify.dt <= {bound:.4g}, where RK4 keeps the {law} "
            f"error dynamics (damping ratio {damping_ratio:.3g}) stable; here "
            f"{natural_frequency:.3g} rad/s * {dt:.3g} s = {natural_frequency * dt:.3g}, "
            f"so verify.dt <= {bound / natural_frequency:.3g} s"
        ),
    )
