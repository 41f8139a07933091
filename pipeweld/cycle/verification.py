"""The whole cycle simulated through the forward dynamics (ABA, RK4, ``verify.law``).

One run over the whole cycle, the desired state each phase's analytic motion
(:meth:`pipeweld.cycle.plan.CyclePlan.states`). In the weld phase the simulated tip is
measured against the seam circle (:func:`pipeweld.simulation.seam_errors.seam_errors`:
the standoff error, which must stay within 0.1 mm; a procedure's arcs each against its
own pass radius); in every phase the joint and tip
tracking errors and the simulated arm's clearances (the planner's model) are reported.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.cycle.plan import CyclePlan
from pipeweld.geometry.clearance import chain_clearance
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.outputs.json_value import JsonObject
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.robot.model import RobotModel
from pipeweld.simulation.control import ControlGains
from pipeweld.simulation.seam_errors import SeamCircle, seam_errors
from pipeweld.simulation.simulator import simulate

if TYPE_CHECKING:
    import pinocchio as pin

#: Largest standoff error of the simulated weld phase [m] (issue 16: 0.1 mm).
STANDOFF_TOLERANCE = 1e-4


@dataclass(frozen=True)
class PhaseErrors:
    """How closely one phase of the simulated cycle followed its plan.

    Attributes:
        joint_error: largest |joint error| of each joint (q1 [m], q2..q6 [rad]).
        tip_tracking_error: largest tip tracking error [m].
        min_pipe_clearance: smallest simulated pipe clearance of links 2..5 [m].
    """

    joint_error: tuple[float, ...]
    tip_tracking_error: float
    min_pipe_clearance: float

    def to_dict(self) -> JsonObject:
        """JSON-able: one phase of the ``verification.phases`` key of summary.json."""
        return {"joint_error": list(self.joint_error),
                "tip_tracking_error": self.tip_tracking_error,
                "min_pipe_clearance": self.min_pipe_clearance}


@dataclass(frozen=True)
class CycleVerification:
    """The simulated cycle, by phase.

    Attributes:
        completed: the run reached the cycle's end.
        law: the torque law.
        dt: the RK4 step [s].
        weld_standoff_error: largest |standoff error| in the weld phase(s) [m].
        phases: the errors of each simulated phase, by its key (its name; in a procedure
            with its arc's label), in cycle order.
    """

    completed: bool
    law: str
    dt: float
    weld_standoff_error: float
    phases: dict[str, PhaseErrors]

    @property
    def on_seam(self) -> bool:
        """The weld phase stays within :data:`STANDOFF_TOLERANCE` of the seam."""
        return self.completed and self.weld_standoff_error <= STANDOFF_TOLERANCE

    def to_dict(self) -> JsonObject:
        """JSON-able: the ``verification`` key of the cycle's summary.json."""
        return {"completed": self.completed, "law": self.law, "step": self.dt,
                "weld_standoff_error": self.weld_standoff_error,
                "standoff_tolerance": STANDOFF_TOLERANCE, "on_seam": self.on_seam,
                "phases": {name: e.to_dict() for name, e in self.phases.items()}}


def verify_cycle(cfg: Config, model: pin.Model | RobotModel, plan: CyclePlan) -> CycleVerification:
    """Simulate the whole cycle closed loop (``cfg.verify``) and measure it by phase."""
    v = cfg.verify
    sim = simulate(model, plan.states, 0.0, plan.duration, dt=v.dt, law=v.law,
                   gains=ControlGains(v.natural_frequency, v.damping_ratio),
                   torque_limit=v.torque_limit, force_limit=v.force_limit,
                   noise_std=v.noise_std, noise_rate_std=v.noise_rate_std, seed=v.seed)
    circle = SeamCircle.from_config(cfg)
    errors = seam_errors(sim, circle, cfg.robot.lengths)
    index = plan.phase_index(sim.t)
    pts = forward_kinematics(sim.q, cfg.robot.lengths).joint_positions_in_world
    pipe = chain_clearance(pts, requirement_set(cfg).obstacles, sim.q[:, 0]).pipe_min
    joint_error = np.abs(sim.joint_error)
    phases: dict[str, PhaseErrors] = {}
    weld_error = 0.0
    # the standoff errors by seam radius (None: the configured seam's)
    standoff: dict[float | None, np.ndarray] = {None: errors.standoff_error}
    for k, phase in enumerate(plan.phases):
        at = index == k
        if not at.any():
            continue
        phases[phase.key] = PhaseErrors(
            joint_error=tuple(joint_error[at].max(axis=0).tolist()),
            tip_tracking_error=float(errors.tracking_error[at].max()),
            min_pipe_clearance=float(pipe[at].min()),
        )
        if phase.name == "weld":
            r = phase.seam_radius
            if r is not None and r not in standoff:
                arc = SeamCircle(centre_in_world=circle.centre_in_world, radius=r)
                standoff[r] = seam_errors(sim, arc, cfg.robot.lengths).standoff_error
            weld_error = max(weld_error, float(np.abs(standoff[r][at]).max()))
    return CycleVerification(completed=bool(sim.completed), law=sim.law, dt=sim.dt,
                             weld_standoff_error=weld_error, phases=phases)
