"""The weld cycle's phases, joined end to end into one motion of time.

park (dwell; by default the torch ``cycle.park_lift`` off the seam start along its
normal, else the pose ``cycle.park``) -> approach (TOPP-RA, to the torch ``cycle.lift``
off the seam start: along the normal from the default park, on a straight joint line from
a given one) -> touchdown (radial, quintic) -> pre_flow (dwell on the seam)
-> weld (the planner's path at the weld's time law: overlap, constant travel speed, C²
ramps) -> post_flow -> liftoff (radial) -> unwind (TOPP-RA along the lifted weld path,
back to the lifted start) -> to_park (TOPP-RA, the approach's path reversed).

Every phase starts and ends at rest with zero acceleration, so the joins are
continuous in position, velocity and acceleration: the weld's C² ramps and the radial
moves' quintics end so, and a TOPP-RA move's bang-bang acceleration is ramped from 0
over ``cycle.ramp_time`` at each end by a C² time warp
(:class:`pipeweld.motion.repositioning.RepositioningMove`; inside a move the acceleration
still jumps where the active limit changes, as time-optimal profiles do). Zero-length
dwells are left out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.cycle.lifted import clearance_slack, lifted_poses
from pipeweld.cycle.motor_limits import pullout_effort_limit
from pipeweld.cycle.moves import RADIAL_KNOTS, Dwell, radial_move
from pipeweld.exceptions import ConfigError, InfeasiblePath
from pipeweld.export.controller_samples import TimedMotion, WeldMotion
from pipeweld.motion.repositioning import JointLimits, time_optimal_move
from pipeweld.motion.time_law import SeamTimeLaw, TimeLaw
from pipeweld.motion.trajectory import JointPathLike
from pipeweld.robot.model import RobotModel

if TYPE_CHECKING:
    import pinocchio as pin

Array = NDArray[np.float64]

#: The phases in cycle order (a dwell of zero length is left out).
PHASES = ("park", "approach", "touchdown", "pre_flow", "weld", "post_flow", "liftoff",
          "unwind", "to_park")
#: Phases timed by TOPP-RA under cycle.velocity/acceleration/effort_limits.
TOPPRA_PHASES = ("approach", "unwind", "to_park")
#: Seam-angle spacing of the lifted poses the unwind passes through [rad] (0.5 deg).
UNWIND_SPACING = math.radians(0.5)


@dataclass(frozen=True)
class Phase:
    """One phase: its name, its start in the cycle [s] and its motion (time from its start).

    Attributes:
        name: the phase's kind (:data:`PHASES`, or a procedure's ``transfer`` and
            ``interpass``).
        start: its start in the cycle [s].
        motion: its motion, time from its start.
        label: the arc it belongs to (``pass 1 root half A``), "" for the single weld's
            phases and a procedure's park, approach and to_park.
        arc: index of that arc in the procedure's arcs (None: no arc).
        seam_radius: the electrode radius of the seam(s) the phase starts or ends on, the
            smaller of two [m] (None: the configured seam's, ``cfg.seam_radius``).
    """

    name: str
    start: float
    motion: TimedMotion
    label: str = ""
    arc: int | None = None
    seam_radius: float | None = None

    @property
    def key(self) -> str:
        """The phase's name, prefixed by its arc's label in a procedure (unique in a cycle)."""
        return f"{self.label}: {self.name}" if self.label else self.name

    @property
    def end(self) -> float:
        """End of the phase in the cycle [s]."""
        return self.start + float(self.motion.duration)


@dataclass(frozen=True)
class CycleStates:
    """The cycle's joint states at times ``t`` and the index of the phase of each."""

    t: Array
    q: Array
    dq: Array
    ddq: Array
    phase: NDArray[np.int64]


@dataclass(frozen=True)
class CyclePlan:
    """The whole cycle as a :class:`pipeweld.export.controller_samples.TimedMotion`.

    Attributes:
        phases: the phases in order, each starting where the previous ends.
        weld_path: the planner's joint path (the weld phase's).
        time_law: the weld's time law (a procedure's: its first arc's path and law).
    """

    phases: tuple[Phase, ...]
    weld_path: JointPathLike
    time_law: SeamTimeLaw

    @property
    def duration(self) -> float:
        """Cycle time [s]."""
        return self.phases[-1].end

    @property
    def names(self) -> tuple[str, ...]:
        """The phases' names, in order."""
        return tuple(p.name for p in self.phases)

    def phase(self, name: str) -> Phase:
        """The phase called ``name``."""
        return self.phases[self.names.index(name)]

    def phase_index(self, t: ArrayLike) -> NDArray[np.int64]:
        """Index of the phase each time falls in (a join belongs to the later phase)."""
        starts = np.array([p.start for p in self.phases])
        return np.clip(np.searchsorted(starts, np.asarray(t, dtype=float), side="right") - 1,
                       0, len(self.phases) - 1).astype(np.int64)

    def states(self, t: ArrayLike) -> CycleStates:
        """q, dq, ddq at cycle times ``t`` [s], each phase's own analytic motion."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        index = self.phase_index(t)
        q, dq, ddq = (np.zeros((t.size, 6)) for _ in range(3))
        for k, phase in enumerate(self.phases):
            at = index == k
            if at.any():
                local = np.clip(t[at] - phase.start, 0.0, float(phase.motion.duration))
                s = phase.motion.states(local)
                q[at], dq[at], ddq[at] = s.q, s.dq, s.ddq
        return CycleStates(t=t, q=q, dq=dq, ddq=ddq, phase=index)


def cycle_limits(cfg: Config) -> JointLimits:
    """The repositioning limits of ``cfg.cycle`` as JointLimits.

    With ``robot.actuators``, the mounted motors' pull-out curves are speed-dependent
    effort limits too (:func:`pipeweld.cycle.motor_limits.pullout_effort_limit`).
    """
    c = cfg.cycle
    return JointLimits(velocity=np.array(c.velocity_limits), acceleration=np.array(
        c.acceleration_limits), effort=np.array(c.effort_limits),
        effort_at_speed=pullout_effort_limit(cfg))


def check_cycle_config(cfg: Config) -> None:
    """Refuse a park pose beyond the joint ranges and move limits beyond the URDF's.

    Raises:
        ConfigError: naming the field (``cycle.park[k]``, ``cycle.velocity_limits[k]``,
            ``cycle.effort_limits[k]``).
    """
    r, c = cfg.robot, cfg.cycle
    lo, hi = r.plinth_travel
    if not c.park and not c.park_lift > c.lift:
        raise ConfigError("cycle.park_lift", c.park_lift, f"> cycle.lift = {c.lift:g} m")
    if c.park and not lo <= c.park[0] <= hi:
        raise ConfigError("cycle.park[0]", c.park[0], f"within robot.plinth_travel [{lo}, {hi}] m")
    for k in range(1, 6 if c.park else 1):
        if abs(c.park[k]) > r.joint_limit:
            raise ConfigError(f"cycle.park[{k}]", c.park[k],
                              f"within +-robot.joint_limit {r.joint_limit:.6g} rad")
    urdf = {"velocity_limits": (r.plinth_velocity_limit, r.velocity_limit),
            "effort_limits": (r.plinth_effort_limit, r.effort_limit)}
    for name, (plinth, revolute) in urdf.items():
        for k, value in enumerate(getattr(c, name)):
            top = plinth if k == 0 else revolute
            if value > top:
                raise ConfigError(f"cycle.{name}[{k}]", value, f"at most the URDF's {top:.6g}")


def lift_must_keep(cfg: Config, joint_path: JointPathLike) -> bool:
    """Whether the lifts off this path must keep the clearances.

    True when the least-norm lift to ``cycle.lift`` takes a clearance of the path below its
    margin, on samples every :data:`UNWIND_SPACING` along it. Every lift off the path then
    keeps the clearances (one rule for all, so that the phases that meet at a lifted pose
    compute the same pose). The least-norm lift is smoother (TOPP-RA times it faster), and
    on the paper's seam it gains clearance.
    """
    seam = joint_path.seam  # type: ignore[attr-defined]
    phi0, phi1 = float(joint_path.phi_start), float(joint_path.phi_end)
    count = max(int(math.ceil(abs(phi1 - phi0) / UNWIND_SPACING)) + 1, 2)
    phi = np.linspace(phi0, phi1, count)
    q = np.asarray(joint_path.evaluate(phi).q, dtype=float)
    try:
        up = lifted_poses(q, phi, cfg.cycle.lift, seam.centre_in_world, seam.radius,
                          cfg.robot.lengths)
    except InfeasiblePath:
        return True
    return bool((clearance_slack(cfg)(up) < 0.0).any())


def lifted_on_path(cfg: Config, joint_path: JointPathLike, phi: Array, lift: ArrayLike,
                   field: str = "cycle.lift") -> Array:
    """Poses of ``joint_path`` at seam angles ``phi`` with the tip ``lift`` [m] off its seam.

    Up to ``cycle.lift``, :func:`pipeweld.cycle.lifted.lifted_poses` started at the path's
    own poses: the least-norm lift, or on a path where that lift breaks a margin
    (:func:`lift_must_keep`) the lift that keeps the clearances near their margins.
    Beyond it (the park's approach), the least-norm lift on from that pose: a metric of
    the seam's neighbours means nothing a metre away. One angle with several lifts
    repeats it.
    """
    seam = joint_path.seam  # type: ignore[attr-defined]
    q = np.asarray(joint_path.evaluate(phi).q, dtype=float)
    if q.shape[0] != np.size(lift):
        q = np.repeat(q, np.size(lift), axis=0)
        phi = np.repeat(phi, np.size(lift))
    centre, lengths = seam.centre_in_world, cfg.robot.lengths
    if not lift_must_keep(cfg, joint_path):
        return lifted_poses(q, phi, lift, centre, seam.radius, lengths, field)
    d = np.broadcast_to(np.asarray(lift, dtype=float), np.shape(phi))
    near = np.minimum(d, cfg.cycle.lift)
    q = lifted_poses(q, phi, near, centre, seam.radius, lengths, field, clearance_slack(cfg))
    far = d > near
    if far.any():
        q[far] = lifted_poses(q[far], phi[far], d[far] - near[far], centre,
                              seam.radius + cfg.cycle.lift, lengths, field)
    return q


def approach_poses(cfg: Config, joint_path: JointPathLike, at_end: bool = False) -> Array:
    """The approach's waypoints, from the park pose to the torch ``cycle.lift`` off the start.

    Along the seam normal from ``cycle.park_lift`` down to ``cycle.lift`` from the default
    park (``cycle.park: []``); a straight joint line from a given park pose. ``at_end``:
    to the lifted end of the path instead (a procedure's first arc, reached at its end).
    """
    c = cfg.cycle
    phi0 = float(joint_path.phi_end if at_end else joint_path.phi_start)
    if c.park:  # a given pose: a straight joint line to the lifted start
        lifts = np.linspace(0.0, c.lift, RADIAL_KNOTS)
        down = lifted_on_path(cfg, joint_path, np.array([phi0]), lifts)
        return np.array([np.asarray(c.park, dtype=float), down[-1]])
    # the torch along the seam normal from park_lift down to lift
    return lifted_on_path(cfg, joint_path, np.array([phi0]),
                   np.linspace(c.park_lift, c.lift, RADIAL_KNOTS), "cycle.park_lift")


def lifted_path_move(
    cfg: Config, joint_path: JointPathLike, limits: JointLimits, model: pin.Model | RobotModel,
) -> TimedMotion:
    """TOPP-RA back along the path's own poses, the torch ``cycle.lift`` off its seam.

    From the path's end to its start: the single weld's unwind, a procedure's rewind.
    """
    c = cfg.cycle
    phi0, phi1 = float(joint_path.phi_end), float(joint_path.phi_start)
    count = max(int(math.ceil(abs(phi1 - phi0) / UNWIND_SPACING)) + 1, 2)
    along = np.linspace(phi0, phi1, count)
    poses = lifted_on_path(cfg, joint_path, along, np.full(count, c.lift))
    return time_optimal_move(poses, limits, model, ramp=c.ramp_time)


def weld_motions(
    cfg: Config, joint_path: JointPathLike, weld: TimedMotion
) -> list[tuple[str, TimedMotion]]:
    """One arc's phases on the seam: touchdown, pre_flow, weld, post_flow and liftoff.

    Args:
        cfg: the configuration (``cycle`` section, link lengths).
        joint_path: the arc's joint path (with its ``seam``).
        weld: the arc's weld motion (its path at its time law).
    """
    c = cfg.cycle
    phi0, phi1 = float(joint_path.phi_start), float(joint_path.phi_end)
    lifts = np.linspace(0.0, c.lift, RADIAL_KNOTS)
    down = lifted_on_path(cfg, joint_path, np.array([phi0]), lifts)
    up = lifted_on_path(cfg, joint_path, np.array([phi1]), lifts)
    weld_start = np.asarray(joint_path.evaluate(np.array([phi0])).q, dtype=float)[0]
    weld_end = np.asarray(joint_path.evaluate(np.array([phi1])).q, dtype=float)[0]
    return [
        ("touchdown", radial_move(down, c.lift, True, c.touch_speed)),
        ("pre_flow", Dwell(weld_start, c.pre_flow)),
        ("weld", weld),
        ("post_flow", Dwell(weld_end, c.post_flow)),
        ("liftoff", radial_move(up, c.lift, False, c.touch_speed)),
    ]


def arc_motions(
    cfg: Config, joint_path: JointPathLike, weld: TimedMotion, limits: JointLimits,
    model: pin.Model | RobotModel,
) -> list[tuple[str, TimedMotion]]:
    """One arc's phases: touchdown, pre_flow, weld, post_flow, liftoff and unwind.

    Args:
        cfg: the configuration (``cycle`` section, link lengths).
        joint_path: the arc's joint path (with its ``seam``).
        weld: the arc's weld motion (its path at its time law).
        limits: the TOPP-RA limits of the unwind.
        model: the robot's Pinocchio model.
    """
    return [*weld_motions(cfg, joint_path, weld),
            ("unwind", lifted_path_move(cfg, joint_path, limits, model))]


def plan_cycle(
    cfg: Config, joint_path: JointPathLike, law: TimeLaw, model: pin.Model | RobotModel
) -> CyclePlan:
    """Build the cycle's phases around the planned weld.

    Args:
        cfg: the configuration (``cycle`` section, the weld, the link lengths).
        joint_path: the planner's joint path (with its ``seam``).
        law: the weld's time law.
        model: the robot's Pinocchio model (TOPP-RA's effort limits).

    Raises:
        ConfigError: on a park pose or limits :func:`check_cycle_config` refuses.
        InfeasiblePath: when a lifted pose is out of reach or TOPP-RA finds no timing.
    """
    check_cycle_config(cfg)
    c = cfg.cycle
    limits = cycle_limits(cfg)
    approach = approach_poses(cfg, joint_path)
    motions: list[tuple[str, TimedMotion]] = [
        ("park", Dwell(approach[0], c.park_dwell)),
        ("approach", time_optimal_move(approach, limits, model, ramp=c.ramp_time)),
        *arc_motions(cfg, joint_path, WeldMotion(joint_path, law), limits, model),
        ("to_park", time_optimal_move(approach[::-1], limits, model, ramp=c.ramp_time)),
    ]
    phases, start = [], 0.0
    for name, motion in motions:
        if float(motion.duration) <= 0.0:
            continue
        phases.append(Phase(name=name, start=start, motion=motion))
        start += float(motion.duration)
    return CyclePlan(phases=tuple(phases), weld_path=joint_path, time_law=law)
