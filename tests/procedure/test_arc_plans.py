"""The procedure's arcs as seams, their sectors by sample, and a refusal naming the pass."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.procedure.arc_plans import nearest_turns, plan_arcs, sample_sectors, seam_of_arc
from pipeweld.procedure.pass_paths import pass_paths
from pipeweld.procedure.wps_table import first_sector_numbers, procedure_timings
from tests.procedure_support import example_config


def test_each_arcs_seam_is_the_arc_at_its_radius():
    cfg = example_config()
    for arc in pass_paths(cfg):
        seam = seam_of_arc(cfg, arc)
        assert (seam.phi_start, seam.phi_end, seam.radius) == (arc.phi_start, arc.phi_end,
                                                               arc.radius)
        assert seam.wrist_radius == pytest.approx(arc.radius + cfg.robot.lengths[4], abs=1e-15)


def test_sample_sectors_against_a_brute_force_scan():
    cfg = example_config()
    rng = np.random.default_rng(7)
    for arc in pass_paths(cfg):
        phi = arc.phi_start + arc.sign * rng.uniform(0.0, arc.span, 400)
        got = sample_sectors(arc, phi)
        for p, k in zip(phi, got, strict=True):
            inside = [i for i, s in enumerate(arc.sectors)
                      if min(s.phi_start, s.phi_end) <= p <= max(s.phi_start, s.phi_end)]
            assert int(k) in inside


def test_first_sector_numbers_are_procedure_csvs():
    cfg = example_config()
    arcs = pass_paths(cfg)
    numbers = [t.rows[0].sector_number for t in procedure_timings(cfg)]
    assert list(first_sector_numbers(arcs)) == numbers
    assert numbers[:2] == [1, 1 + len(arcs[0].sectors)]  # half B follows half A


def test_a_refused_arc_names_its_pass_and_half():
    cfg = example_config()
    calls = []

    def plan(c, seam):
        calls.append(seam.radius)
        if len(calls) == 3:
            raise InfeasiblePath("out of reach", phi=1.0)
        from types import SimpleNamespace

        return SimpleNamespace(seam=seam)

    with pytest.raises(InfeasiblePath) as caught:
        plan_arcs(cfg, plan)
    assert "procedure.passes[1] (hot, half A)" in caught.value.reason
    assert "out of reach" in caught.value.reason and caught.value.phi == 1.0
    assert calls[2] == pass_paths(cfg)[2].radius


def test_the_arcs_end_in_the_first_arcs_turns_near_its_end(example_plans):
    cfg, plans = example_plans
    first = plans[0].path.q[-1]
    for p in plans[1:]:
        gap = p.path.q[-1] - first
        # nearest whole turns: every joint within half a turn of the first arc's end...
        assert (np.abs(gap) <= np.pi).all(), (p.label, gap)
        # ...and not far in it either (planned freely, root half B ends 8.4 rad away in q6)
        assert np.abs(gap).max() <= 1.2, (p.label, gap)
        # the sampled path and its C2 function agree after the turns are added
        jp = p.path.joint_path
        np.testing.assert_allclose(jp.evaluate(p.path.phi).q, p.path.q, rtol=0, atol=1e-12)
        assert np.abs(p.path.q).max() <= cfg.robot.joint_limit


def test_nearest_turns_moves_joints_by_whole_turns_only(paper_cfg, paper_plan):
    q, limit = paper_plan.q, paper_cfg.robot.joint_limit
    turn = 2.0 * np.pi
    # q3 a turn up stays within the joint range, q6 a turn up would leave it
    assert np.abs(q[:, 2] + turn).max() <= limit < np.abs(q[:, 5] + turn).max()
    near = q[-1] + np.array([0.0, 0.0, turn, 0.0, -turn, turn]) + 0.4
    moved = nearest_turns(paper_cfg, paper_plan, near)
    added = np.array([0.0, 0.0, turn, 0.0, -turn, 0.0])  # not q6's
    np.testing.assert_array_equal(moved.q - q, np.broadcast_to(added, q.shape))
    phi = np.linspace(paper_plan.phi[0], paper_plan.phi[-1], 301)
    np.testing.assert_allclose(moved.joint_path.evaluate(phi).q,
                               paper_plan.joint_path.evaluate(phi).q + added, rtol=0, atol=1e-12)
    same = forward_kinematics(paper_plan.joint_path.evaluate(phi).q, paper_cfg.robot.lengths)
    got = forward_kinematics(moved.joint_path.evaluate(phi).q, paper_cfg.robot.lengths)
    np.testing.assert_allclose(got.joint_positions_in_world, same.joint_positions_in_world,
                               rtol=0, atol=1e-9)  # the same poses
    assert nearest_turns(paper_cfg, paper_plan, q[-1] + 0.4) is paper_plan  # no turn to add
