"""Every phase of the cycle against the obstacles, with the planner's margins.

Each phase is sampled densely, so that no point of the arm moves more than
``cycle.check_spacing`` between two checked samples (the bound: each joint's step times
the arm's length outboard of it), and every sample is checked by forward kinematics
with the planner's clearance model (:func:`pipeweld.geometry.clearance.chain_clearance`)
against every cycle check of the weld's requirements
(:meth:`pipeweld.planning.requirements.requirement_set.RequirementSet.cycle_checks`):
links 2..5 to the pipe, the floor, the plinth column, the in-plane pairs; as the weld
keeps them, the torch and link 6 no closer to the pipe than on the phase's seam (the
electrode at ``weld.standoff``, or at a pass's own radius: :attr:`Phase.seam_radius
<pipeweld.cycle.plan.Phase.seam_radius>`); the joint ranges. The first failing sample
raises :class:`pipeweld.exceptions.CycleCollision` naming the phase (its key: a
procedure's with its arc), the time and the place.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.cycle.plan import CyclePlan, Phase
from pipeweld.exceptions import CycleCollision
from pipeweld.geometry.clearance import chain_clearance
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.outputs.json_value import JsonObject
from pipeweld.planning.requirements.requirement import CycleSample
from pipeweld.planning.requirements.requirement_set import RequirementSet, requirement_set
from pipeweld.planning.requirements.torch_clearance import TorchClearance, torch_pipe_clearance

Array = NDArray[np.float64]

#: Samples of the first pass that measures how far the arm moves in a phase.
SURVEY_SAMPLES = 2001


@dataclass(frozen=True)
class PhaseClearance:
    """The smallest clearances of a phase [m] (inf: no such pair) and its samples."""

    name: str
    samples: int
    pipe: float
    floor: float
    plinth: float
    pair_slack: float
    torch: float

    def to_dict(self) -> JsonObject:
        """JSON-able (inf as None)."""
        return {k: (None if isinstance(v, float) and not np.isfinite(v) else v)
                for k, v in self.__dict__.items()}


def check_times(phase: Phase, cfg: Config) -> Array:
    """Times from the phase's start, no arm point moving more than check_spacing between."""
    duration = float(phase.motion.duration)
    t = np.linspace(0.0, duration, SURVEY_SAMPLES)
    q = phase.motion.states(t).q
    lengths = np.asarray(cfg.robot.lengths)
    reach = np.concatenate([[1.0], np.cumsum(lengths[::-1])[::-1]])  # outboard of each joint
    step = np.abs(np.diff(q, axis=0)) @ reach
    travel = np.concatenate([[0.0], np.cumsum(step)])
    count = max(int(np.ceil(travel[-1] / cfg.cycle.check_spacing)) + 1, 2)
    if travel[-1] <= 0.0:
        return np.array([0.0, duration])
    # twice as many: the travel between survey points is not uniform.
    return np.interp(np.linspace(0.0, travel[-1], 2 * count), travel, t)


def phase_requirements(phase: Phase, cfg: Config) -> RequirementSet:
    """The requirements of ``cfg``, the torch's on the phase's own seam radius if it has one."""
    reqs = requirement_set(cfg)
    if phase.seam_radius is None:
        return reqs
    torch = TorchClearance.from_config(cfg, phase.seam_radius - cfg.pipe.radius)
    return replace(reqs, requirements=tuple(torch if isinstance(r, TorchClearance) else r
                                            for r in reqs.requirements))


def check_phase(phase: Phase, cfg: Config) -> PhaseClearance:
    """Check one phase densely; raise CycleCollision at the first failing sample."""
    t = check_times(phase, cfg)
    q = phase.motion.states(t).q
    reqs = phase_requirements(phase, cfg)
    model = reqs.obstacles
    pts = forward_kinematics(q, cfg.robot.lengths).joint_positions_in_world
    clear = chain_clearance(pts, model, q[:, 0])
    torch = torch_pipe_clearance(pts, model)
    for check in reqs.cycle_checks(CycleSample(q, clear, torch)):
        bad = ~check.ok
        if bad.any():
            i = int(np.argmax(bad))
            place = "q = [" + ", ".join(f"{v:.4g}" for v in q[i]) + "], tip at x, z = " \
                f"{pts[i, 5, 0]:.4g}, {pts[i, 5, 1]:.4g} m"
            raise CycleCollision(phase.key, check.reason, float(t[i]), place,
                                 float(check.value[i]), check.valid)
    return PhaseClearance(name=phase.key, samples=int(t.size), pipe=float(clear.pipe_min.min()),
                          floor=float(clear.floor_min.min()),
                          plinth=float(clear.plinth_min.min()),
                          pair_slack=float(clear.pair_slack_min.min()), torch=float(torch.min()))


def check_cycle(plan: CyclePlan, cfg: Config) -> tuple[PhaseClearance, ...]:
    """Check every phase (:func:`check_phase`), in cycle order."""
    return tuple(check_phase(phase, cfg) for phase in plan.phases)
