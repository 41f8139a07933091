"""The cycle's dense clearance check (pipeweld.cycle.clearance_check)."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.cycle.clearance_check import check_phase, check_times
from pipeweld.cycle.moves import Dwell
from pipeweld.cycle.plan import Phase, cycle_limits, plan_cycle
from pipeweld.exceptions import CycleCollision
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.motion.repositioning import time_optimal_move
from pipeweld.motion.time_law import time_law_from_config
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.planning.requirements.torch_clearance import torch_pipe_clearance


@pytest.fixture(scope="module")
def cycle(paper_cfg, paper_plan, paper_robot):
    law = time_law_from_config(paper_cfg)
    return plan_cycle(paper_cfg, paper_plan.joint_path, law, paper_robot.model)


def test_no_arm_point_moves_more_than_the_spacing_between_checked_samples(cycle, paper_cfg):
    for name in ("approach", "unwind", "touchdown"):
        phase = cycle.phase(name)
        t = check_times(phase, paper_cfg)
        pts = forward_kinematics(phase.motion.states(t).q, paper_cfg.robot.lengths)
        step = np.linalg.norm(np.diff(pts.joint_positions_in_world, axis=0), axis=2).max()
        assert step <= paper_cfg.cycle.check_spacing, name  # the joints and the tip
        assert t[0] == 0.0 and t[-1] == pytest.approx(phase.motion.duration, abs=1e-12)


def test_the_torch_is_at_the_standoff_on_the_seam_and_farther_when_lifted(cycle, paper_cfg):
    model = requirement_set(paper_cfg).obstacles
    for name, want in (("pre_flow", paper_cfg.weld.standoff),
                       ("unwind", paper_cfg.weld.standoff + paper_cfg.cycle.lift)):
        q = cycle.phase(name).motion.states(np.array([0.0])).q
        pts = forward_kinematics(q, paper_cfg.robot.lengths).joint_positions_in_world
        # electrode first: the torch body is stickout - radius = 0 m farther on the paper's
        np.testing.assert_allclose(torch_pipe_clearance(pts, model), want, rtol=0, atol=1e-9)


def test_every_phase_of_the_paper_cycle_is_clear(cycle, paper_cfg):
    for phase in cycle.phases:
        result = check_phase(phase, paper_cfg)
        assert result.pipe >= paper_cfg.planner.clearance_margin
        assert result.torch >= paper_cfg.weld.standoff - 1e-6


def test_a_colliding_approach_names_the_phase_and_the_place(cycle, paper_cfg):
    park = np.array([3.45, 1.82, -2.31, 0.04, 0.23, 2.15])  # link 6 turned back 1.2 rad
    check_phase(Phase("park", 0.0, Dwell(park, 1.0)), paper_cfg)  # the pose itself is clear
    target = cycle.phase("touchdown").motion.states(np.array([0.0])).q[0]
    move = time_optimal_move(np.array([park, target]), cycle_limits(paper_cfg))
    with pytest.raises(CycleCollision) as info:
        check_phase(Phase("approach", 0.0, move), paper_cfg)
    err = info.value
    assert err.phase == "approach" and "too close" in err.reason and err.value < 0.0
    assert 0.0 < err.time < move.duration and "q = [" in err.place
    assert str(err).startswith("cycle phase 'approach': ")
