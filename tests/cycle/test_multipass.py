"""The multi-pass cycle (pipeweld.cycle.multipass): phase order, C² joins by finite
differences, the time split against the phases and the procedure, the welds on their
own pass radius by forward kinematics, the transfers' clearances and the pass/sector
columns against the arcs' own sector ranges.

A reduced procedure keeps it fast (tests/cycle/conftest.py: the example's root and cap,
each one way round from 3 o'clock; two arcs, about 15 s of planning, once per module).
The shipped example's cycle (ten arcs, double-up) is checked clear in every phase.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.cycle.clearance_check import check_cycle, check_phase
from pipeweld.cycle.cycle_report import trajectory_csv
from pipeweld.cycle.multipass import (
    DWELL_PHASES,
    MOVE_PHASES,
    TRANSFER_SPACING,
    pass_sector_columns,
    pass_time,
    plan_procedure_cycle,
    sample_phi,
    time_split,
    transfer_poses,
)
from pipeweld.cycle.plan import PHASES, Phase, cycle_limits, lifted_on_path
from pipeweld.cycle.samples import sample_cycle
from pipeweld.exceptions import CycleCollision
from pipeweld.geometry.clearance import chain_clearance
from pipeweld.geometry.kinematics import forward_kinematics, tip_pose
from pipeweld.motion.repositioning import time_optimal_move
from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.procedure.arc_plans import plan_arcs
from pipeweld.robot.model import load_model

ARC_PHASES = ("rewind", "touchdown", "pre_flow", "weld", "post_flow", "liftoff")


@pytest.fixture(scope="module")
def reduced(reduced_cfg):
    cfg = reduced_cfg
    plans = plan_arcs(cfg)
    robot = load_model(cfg)
    return cfg, plans, robot, plan_procedure_cycle(cfg, plans, robot.model)


def test_the_phases_run_arc_by_arc_with_the_wait_between_passes(reduced):
    cfg, plans, _, cycle = reduced
    want = ["park", "approach"]
    for k, p in enumerate(plans):
        if k:
            want.append("transfer")
        if k and p.arc.pass_index != plans[k - 1].arc.pass_index:
            want.append("interpass")
        want += ARC_PHASES
    want += ["transfer", "to_park"]
    assert list(cycle.names) == want
    for a, b in zip(cycle.phases, cycle.phases[1:], strict=False):
        assert b.start == a.end
    keys = [p.key for p in cycle.phases]
    assert len(set(keys)) == len(keys)  # unique: summary.json's phases
    assert keys[2] == f"{plans[0].label}: rewind"
    wait = [p for p in cycle.phases if p.name == "interpass"]
    assert [p.motion.duration for p in wait] == [cfg.procedure.interpass_wait]
    s = cycle.states(np.array([0.0, cycle.duration]))
    np.testing.assert_allclose(s.q[1], s.q[0], rtol=0, atol=1e-9)  # back at park


def test_the_cycle_time_is_the_sum_of_its_parts(reduced):
    cfg, plans, _, cycle = reduced
    split = time_split(cycle)
    assert math.isclose(sum(split.values()), cycle.duration, rel_tol=1e-12)
    # arc on: the arcs' own time laws, independently of the phases
    assert math.isclose(split["arc_on"], sum(p.law.duration for p in plans), rel_tol=1e-12)
    changes = sum(a.arc.pass_index != b.arc.pass_index
                  for a, b in zip(plans[:-1], plans[1:], strict=True))
    assert split["interpass"] == changes * cfg.procedure.interpass_wait
    c = cfg.cycle
    dwells = c.park_dwell + len(plans) * (c.pre_flow + c.post_flow)
    assert math.isclose(split["dwells"], dwells, rel_tol=1e-12)
    moves = sum(p.motion.duration for p in cycle.phases if p.name in MOVE_PHASES)
    assert math.isclose(split["moves"], moves, rel_tol=1e-12)
    assert set(MOVE_PHASES) | set(DWELL_PHASES) | {"weld", "interpass"} >= set(cycle.names)
    by_pass = pass_time(cycle, plans)
    assert sorted(by_pass) == [1, 2]
    assert math.isclose(sum(by_pass.values()), split["arc_on"], rel_tol=1e-12)


def test_every_join_is_continuous_at_rest_by_finite_differences(reduced):
    cycle = reduced[3]
    h = 1e-4
    for phase in cycle.phases[1:]:
        t = phase.start + h * np.arange(-2, 3)
        s = cycle.states(t)
        assert np.abs(s.q[3] - s.q[1]).max() <= 1e-6, phase.key
        np.testing.assert_allclose(s.dq[2], 0.0, atol=1e-9, err_msg=phase.key)
        assert np.abs((s.q[2:] - s.q[:-2]) / (2.0 * h)).max() <= 1e-3, phase.key
        np.testing.assert_allclose(s.ddq[2], 0.0, atol=1e-9, err_msg=phase.key)
        assert np.abs((s.dq[2:] - s.dq[:-2]) / (2.0 * h)).max() <= 0.02, phase.key


def test_each_weld_traces_its_own_pass_radius_by_forward_kinematics(reduced):
    cfg, plans, _, cycle = reduced
    welds = [p for p in cycle.phases if p.name == "weld"]
    assert [p.arc for p in welds] == list(range(len(plans)))
    for phase in welds:
        arc = plans[phase.arc]
        assert phase.seam_radius == arc.seam.radius == arc.arc.radius
        t = np.linspace(0.0, phase.motion.duration, 2001)
        tip = tip_pose(phase.motion.states(t).q, cfg.robot.lengths)[:, :2]
        radius = np.hypot(*(tip - arc.seam.centre_in_world).T)
        np.testing.assert_allclose(radius, arc.arc.radius, rtol=0, atol=1e-6)
    # the passes rise: the cap's radius above the root's
    assert welds[1].seam_radius > welds[0].seam_radius


def _lifted_tip(cfg, plan, phi):
    radial = np.array([math.cos(phi), math.sin(phi)])
    return plan.seam.centre_in_world + (plan.seam.radius + cfg.cycle.lift) * radial


def test_the_transfers_run_between_lifted_ends_and_clear_the_pipe(reduced):
    cfg, plans, _, cycle = reduced
    reqs = requirement_set(cfg)
    transfers = [p for p in cycle.phases if p.name == "transfer"]
    assert len(transfers) == len(plans)  # the last one back to arc 1
    for phase in transfers:
        here, nxt = plans[phase.arc], plans[(phase.arc + 1) % len(plans)]
        ends = phase.motion.states(np.array([0.0, phase.motion.duration])).q
        tip = tip_pose(ends, cfg.robot.lengths)
        np.testing.assert_allclose(tip[0, :2], _lifted_tip(cfg, here, here.arc.phi_end),
                                   rtol=0, atol=1e-9)
        np.testing.assert_allclose(tip[1, :2], _lifted_tip(cfg, nxt, nxt.arc.phi_end),
                                   rtol=0, atol=1e-9)
        # an independent, far denser sampling of the move keeps the planner's margins
        q = phase.motion.states(np.linspace(0.0, phase.motion.duration, 20001)).q
        pts = forward_kinematics(q, cfg.robot.lengths).joint_positions_in_world
        clear = chain_clearance(pts, reqs.obstacles, q[:, 0])
        assert clear.pipe_min.min() >= cfg.planner.clearance_margin
        assert clear.floor_min.min() >= cfg.planner.floor_margin
    checked = {c.name: c for c in check_cycle(cycle, cfg)}
    assert set(checked) == {p.key for p in cycle.phases}


def test_a_transfer_that_sweeps_a_link_round_is_caught(reduced):
    cfg, plans, robot, cycle = reduced
    start = cycle.phase("transfer").motion.states(np.array([0.0])).q[0]
    turned = start + np.array([0.0, 0.0, 2.0 * math.pi, 0.0, 0.0, 0.0])  # link 3 a full turn
    move = time_optimal_move(np.array([start, turned]), cycle_limits(cfg), robot.model)
    phase = Phase("transfer", 0.0, move, label=plans[0].label, arc=0,
                  seam_radius=plans[0].seam.radius)
    with pytest.raises(CycleCollision, match=f"{plans[0].label}: transfer"):
        check_phase(phase, cfg)


def test_the_torch_check_uses_the_pass_radius_not_the_configured_standoff(reduced):
    cfg, plans, _, cycle = reduced
    root = next(p for p in cycle.phases if p.name == "weld" and p.arc == 0)
    assert plans[0].arc.radius < cfg.pipe.radius  # the root's electrode is in the groove
    check_phase(root, cfg)  # clear at its own seam's clearance
    as_configured = Phase(root.name, root.start, root.motion)  # weld.standoff's 5 mm
    with pytest.raises(CycleCollision, match="closer to the pipe than on the seam"):
        check_phase(as_configured, cfg)


def test_pass_and_sector_columns_match_the_arcs_sector_ranges(reduced):
    cfg, plans, robot, cycle = reduced
    samples = sample_cycle(cycle, 1.0, robot.model)  # 1 s: a few thousand samples
    passes, sectors = pass_sector_columns(cycle, plans, samples.t, samples.phase)
    names = np.array(cycle.names)[samples.phase]
    off = names != "weld"
    assert (passes[off] == 0).all() and (sectors[off] == 0).all()
    phi = sample_phi(cycle, plans, samples.t)
    for k, p in enumerate(plans):
        # procedure.csv's numbering: a pass's sectors count on through its earlier arcs
        first = 1 + sum(len(b.arc.sectors) for b in plans[:k]
                        if b.arc.pass_index == p.arc.pass_index)
        at = (~off) & (np.array([cycle.phases[i].arc for i in samples.phase]) == k)
        assert (passes[at] == p.arc.pass_index + 1).all()
        # each sample's seam angle lies in the nominal range of the sector it is given
        for s_number, angle in zip(sectors[at], phi[at], strict=True):
            sector = p.arc.sectors[s_number - first]
            lo, hi = sorted((sector.phi_start, sector.phi_end))
            assert lo - 1e-12 <= angle <= hi + 1e-12
        assert set(sectors[at]) == set(range(first, first + len(p.arc.sectors)))
    text = trajectory_csv(cycle, samples, (passes, sectors))
    header, row = text.splitlines()[:2]
    assert header.endswith(",pass,sector") and header.startswith("t,phase,")
    assert row.split(",")[-2:] == ["0", "0"]  # park: off the arcs
    assert set(cycle.names) - set(PHASES) == {"transfer", "interpass", "rewind"}


def test_transfer_waypoints_ride_the_lifted_circle_with_the_tool_radial(reduced):
    cfg, plans, _, _ = reduced
    for k, n in ((0, 1), (1, 0)):
        poses = transfer_poses(cfg, plans[k], plans[n])
        jk, jn = plans[k].path.joint_path, plans[n].path.joint_path
        lift = np.array([cfg.cycle.lift])
        ends = [lifted_on_path(cfg, jk, np.array([jk.phi_end]), lift)[0],
                lifted_on_path(cfg, jn, np.array([jn.phi_end]), lift)[0]]
        np.testing.assert_array_equal(poses[[0, -1]], np.array(ends))
        tip = tip_pose(poses, cfg.robot.lengths)
        rel = tip[:, :2] - plans[k].seam.centre_in_world
        s = np.linspace(0.0, 1.0, len(poses))
        rho = plans[k].seam.radius + (plans[n].seam.radius - plans[k].seam.radius) * s
        np.testing.assert_allclose(np.hypot(*rel.T), rho + cfg.cycle.lift, rtol=0, atol=1e-9)
        # the tool points at the pipe centre: its angle is the tip's bearing plus pi
        bearing = np.arctan2(rel[:, 1], rel[:, 0])
        off = (tip[:, 2] - bearing - np.pi + np.pi) % (2.0 * np.pi) - np.pi
        np.testing.assert_allclose(off, 0.0, atol=1e-9)
        step = np.abs(np.diff(np.unwrap(bearing)))
        assert step.max() <= TRANSFER_SPACING + 1e-12


@pytest.fixture(scope="module")
def example_cycle(example_plans):
    cfg, plans = example_plans
    robot = load_model(cfg)
    return cfg, plans, plan_procedure_cycle(cfg, plans, robot.model)


def test_the_example_procedures_cycle_is_clear_in_every_phase(example_cycle):
    cfg, plans, cycle = example_cycle
    assert len(plans) == 10 and [p.arc for p in cycle.phases if p.name == "weld"] == list(
        range(10))
    checked = check_cycle(cycle, cfg)  # raises CycleCollision at the first failing sample
    assert len(checked) == len(cycle.phases)
    reqs = requirement_set(cfg)
    for phase in cycle.phases:
        if phase.name not in ("transfer", "rewind"):
            continue
        # an independent, denser sampling than the check's keeps the planner's margins
        q = phase.motion.states(np.linspace(0.0, phase.motion.duration, 4001)).q
        pts = forward_kinematics(q, cfg.robot.lengths).joint_positions_in_world
        clear = chain_clearance(pts, reqs.obstacles, q[:, 0])
        assert clear.pipe_min.min() >= cfg.planner.clearance_margin, phase.key
        assert clear.floor_min.min() >= cfg.planner.floor_margin, phase.key
    s = cycle.states(np.array([0.0, cycle.duration]))
    np.testing.assert_allclose(s.q[1], s.q[0], rtol=0, atol=1e-9)  # back at park
