"""The fixed-point sizing loop: plan, size, mount what was sized, until it repeats.

Round k plans the weld with the parts of round k-1 in the model (their masses in
the URDF, their rotors' reflected inertia as armature, their profiles as the links'
inertials), computes the dynamics along the planned path and picks, for those
loads, each joint's actuator and each link's profile. The next round mounts them.

**Why it converges.** The next round mounts what this round picked; the loop stops
when a round picks the parts it had mounted: the sizing then holds with the parts'
own weight and reflected inertia, a fixed point. Heavier parts only raise the loads
(more mass to carry and hold), so from nothing mounted the rounds pick ever heavier
parts, and they stop at the least fixed point, the lightest self-consistent choice,
within as many rounds as there are parts in a slot's catalogue. Where the loads do
not grow with the mass (a different path, a gearbox ratio that changes the armature),
a round may pick a choice mounted before: that cycle is broken by mounting, per slot,
the heavier of the two (:func:`~pipeweld.design.parts_choice.grow`); when the sizing
then asks for nothing heavier than what is mounted, the mounted parts themselves are
checked on their own loads (``verify``) and they are the design. The loop is
stopped after ``design.max_rounds`` rounds (at most 10), and then reports that it did
not converge.

**Feasible** means converged and every check of the last round passed (motor
factors, gearbox ratings, inertia ratios, link and buckling factors, the varying
tip deflection); otherwise :attr:`DesignOutcome.binding` names the constraint that
binds and by how much.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass

from pipeweld.config.job_config import Config
from pipeweld.design.evaluation import Binding, RoundEvaluation
from pipeweld.design.parts_choice import PartsChoice, grow
from pipeweld.exceptions import InfeasiblePath

Evaluate = Callable[[Config], RoundEvaluation]
MassOf = Callable[[str], float]
Mount = Callable[[Config, PartsChoice], Config]
Verify = Callable[[Config, RoundEvaluation], RoundEvaluation]


@dataclass(frozen=True)
class DesignRound:
    """One round of the loop.

    Attributes:
        index: 1, 2, ...
        cfg: the configuration the round planned and sized (its parts mounted).
        mounted: the parts in the round's model (None in round 1 when the
            configuration names none).
        evaluation: the round's plan and sizing (None when the planner refused).
        refusal: the planner's reason when it found no path, else None.
        seconds: wall time of the round [s].
        checked: the evaluation is a check of the mounted parts (the sizing cycled and
            asked for nothing heavier), not a new pick.
    """

    index: int
    cfg: Config
    mounted: PartsChoice | None
    evaluation: RoundEvaluation | None
    refusal: str | None
    seconds: float
    checked: bool = False


@dataclass(frozen=True)
class DesignOutcome:
    """What the loop found.

    Attributes:
        rounds: every round, in order.
        converged: the last round's sizing picked the parts it had mounted.
        binding: the constraint that binds when the design is not feasible, else None.
    """

    rounds: tuple[DesignRound, ...]
    converged: bool
    binding: Binding | None

    @property
    def final(self) -> DesignRound:
        """The last round: the design when it is feasible."""
        return self.rounds[-1]

    @property
    def feasible(self) -> bool:
        """Converged, and every check of the last round passed."""
        if not self.rounds:
            return False
        ev = self.final.evaluation
        return self.converged and ev is not None and ev.ok

    @property
    def total_seconds(self) -> float:
        """Wall time of all rounds [s]."""
        return sum(r.seconds for r in self.rounds)


def run_fixed_point(
    cfg: Config, start: PartsChoice | None, evaluate: Evaluate, mount: Mount,
    actuator_mass: MassOf, profile_mass: MassOf,
    on_round: Callable[[DesignRound], None] | None = None,
    verify: Verify | None = None,
) -> DesignOutcome:
    """Run the sizing loop from the parts ``start`` (None: the arm of ``cfg`` as it is).

    Args:
        cfg: the starting configuration (its link lengths stay).
        start: the parts round 1 mounts; None runs round 1 on ``cfg`` as it is.
        evaluate: plans and sizes one configuration
            (:func:`pipeweld.design.evaluation.evaluate_round`).
        mount: the configuration of ``cfg`` with a choice mounted
            (:func:`pipeweld.design.evaluation.mount_parts`).
        actuator_mass: an actuator's mass [kg] by name (for :func:`grow`).
        profile_mass: a profile's mass per metre [kg/m] by name.
        on_round: called after each round (progress output).
        verify: checks the mounted parts of a round on its own loads
            (:func:`pipeweld.design.evaluation.verify_mounted`); used when the sizing
            cycles. None: a cycle runs on to ``design.max_rounds``.

    Returns:
        The rounds, whether they converged, and what binds when the design fails.
    """
    mounted = start
    rounds: list[DesignRound] = []
    for index in range(1, cfg.design.max_rounds + 1):
        round_cfg = cfg if mounted is None else mount(cfg, mounted)
        began = time.perf_counter()
        try:
            evaluation, refusal = evaluate(round_cfg), None
        except InfeasiblePath as exc:
            evaluation, refusal = None, str(exc)
        done = DesignRound(index, round_cfg, mounted, evaluation, refusal,
                           time.perf_counter() - began)
        rounds.append(done)
        if on_round is not None:
            on_round(done)
        if evaluation is None:
            binding = Binding("weld path", None, None, "", True,
                              f"the planner finds no path: {refusal}")
            return DesignOutcome(tuple(rounds), False, binding)
        picked = evaluation.picked
        if picked == mounted:
            return DesignOutcome(tuple(rounds), True, None if evaluation.ok else
                                 evaluation.binding)
        seen = [r.mounted for r in rounds]
        # a choice seen before is a cycle: break it by keeping, per slot, the heavier part
        if mounted is not None and picked in seen:
            grown = grow(mounted, picked, actuator_mass, profile_mass)
            if grown == mounted and verify is not None:
                # the sizing asks for nothing heavier than what is mounted: check those
                checked = verify(round_cfg, evaluation)
                rounds[-1] = dataclasses.replace(done, evaluation=checked, checked=True)
                return DesignOutcome(tuple(rounds), True, checked.binding)
            mounted = grown
        else:
            mounted = picked
    last = rounds[-1]
    changed = ("every part" if mounted is None or last.mounted is None
               else ", ".join(mounted.differences(last.mounted)))
    binding = Binding("convergence", None, None, "", True,
                      f"after {len(rounds)} rounds the sizing still changes {changed}")
    return DesignOutcome(tuple(rounds), False, binding)
