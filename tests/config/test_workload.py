"""The work estimate against the stages' own counts, the limits, and RK4's stability bound."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.config.job_config import work_estimate, work_inputs
from pipeweld.config.loading import load_config
from pipeweld.config.workload import (
    RK4_REAL_AXIS_LIMIT,
    ladder_grid_count,
    rk4_amplification,
    rk4_stability_limit,
)
from pipeweld.exceptions import ConfigError
from pipeweld.geometry.seam import seam_angles, seam_from_config
from pipeweld.motion.time_law import time_law_from_config
from pipeweld.simulation.control import ControlGains
from pipeweld.simulation.integrators import rk4_tableau
from pipeweld.simulation.simulator import simulate


def _seeded_overrides(seed: int) -> dict:
    """A random but valid weld setting: speed, sample period, ramps, seam, pipe."""
    rng = np.random.default_rng(seed)
    return {
        "weld.travel_speed": float(rng.uniform(0.002, 0.03)),
        "weld.dt": float(rng.uniform(0.02, 0.2)),
        "weld.ramp_time": float(rng.uniform(0.0, 5.0)),
        "weld.start_angle": float(rng.uniform(-20.0, 20.0)),
        "weld.direction": str(rng.choice(["ccw", "cw"])),
        "weld.overlap": float(rng.uniform(0.0, 1.0)),
        "weld.standoff": float(rng.uniform(0.0, 0.02)),
        "pipe.diameter": float(rng.uniform(0.5, 1.4)),
        "verify.dt": float(rng.uniform(0.005, 0.05)),
        "planner.grid_step": math.radians(float(rng.uniform(3.0, 12.0))),
    }


@pytest.mark.parametrize("seed", [None, 1, 2, 3, 4, 5, 6, 7, 8])
def test_sample_count_is_the_time_laws(seed):
    cfg = load_config(None, {} if seed is None else _seeded_overrides(seed))
    law = time_law_from_config(cfg)
    est = work_estimate(cfg)
    assert est.weld_samples == law.sample_times(cfg.weld.dt).size
    assert work_inputs(cfg).duration == law.duration  # the same float, not approximately
    seam = seam_from_config(cfg)
    n = ladder_grid_count(cfg.planner.grid_step)
    from pipeweld.planning.search import RUNG_STEPS

    rungs = seam_angles(seam, RUNG_STEPS * 2.0 * math.pi / n)
    assert est.ladder_nodes == rungs.size * n * n
    assert est.planner_samples == seam_angles(seam, cfg.planner.sample_spacing / 10).size


def test_paper_counts(paper_cfg):
    est = work_estimate(paper_cfg)
    assert est.weld_samples == 6368  # summary.json "samples"
    assert est.verify_runs == 2  # closed loop and open loop
    assert est.ladder_nodes == 46 * 90 * 90  # 4 deg grid: 90 points, rungs every 8 deg
    # ... which is the planner's own ladder, branch by branch.
    from pipeweld.geometry.seam import seam_from_config
    from pipeweld.planning.search import build_ladder

    ladder = build_ladder(paper_cfg, seam_from_config(paper_cfg))
    assert est.ladder_searches == len(ladder.branches) == 2
    assert all(g.nodes.theta4.size == est.ladder_nodes for g in ladder.branches)
    assert 2e8 < est.memory < 1e9  # measured peak RSS 0.32 GB
    assert 1.0 < est.time < 100.0  # measured 14 s


def test_step_count_is_the_paper_verifications(paper_cfg, paper_run):
    """The closed-loop run of the paper weld took exactly the estimated number of steps."""
    sim = paper_run.closed_loop.simulation
    assert sim.completed
    assert work_estimate(paper_cfg).verify_steps == sim.t.size - 1


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_step_count_is_simulates(seed, paper_robot):
    cfg = load_config(
        None,
        {**_seeded_overrides(seed), "verify.dt": 0.2 + 0.1 * seed, "verify.natural_frequency": 1.0},
    )
    law = time_law_from_config(cfg)
    q0 = np.array([3.45, 0.35, -1.14, 0.6, 2.69, 0.63])

    def hold(t):
        n = np.size(t)
        return np.tile(q0, (n, 1)), np.zeros((n, 6)), np.zeros((n, 6))

    sim = simulate(
        paper_robot.model, hold, 0.0, law.duration, dt=cfg.verify.dt, gains=ControlGains(1.0, 1.0)
    )
    assert sim.completed
    assert work_estimate(cfg).verify_steps == sim.t.size - 1


@pytest.mark.parametrize(
    ("overrides", "field", "limit"),
    [
        ({"weld.travel_speed": 1e-7}, "weld.travel_speed", "weld.max_samples"),
        ({"weld.travel_speed": 1e-12}, "weld.travel_speed", "weld.max_samples"),
        ({"weld.travel_speed": 1e-300 / 60000.0}, "weld.travel_speed", "weld.max_samples"),
        ({"weld.travel_speed": 5e-324}, "weld.travel_speed", "weld.max_samples"),  # inf samples
        ({"weld.dt": 1e-7}, "weld.dt", "weld.max_samples"),
        ({"weld.dt": 1e6}, "weld.dt", "weld.max_angle_step"),
        ({"weld.travel_speed": 10.0}, "weld.travel_speed", "weld.max_angle_step"),
        ({"verify.dt": 1e-9}, "verify.dt", "verify.max_steps"),
        ({"structure.stations": 10001}, "structure.stations", "job.max_memory"),
        (
            {"planner.grid_step": math.radians(1.0), "job.max_memory": 1e9},
            "planner.grid_step",
            "job.max_memory",
        ),
        ({"weld.dt": 0.001}, "weld.dt", "job.max_memory"),
    ],
)
def test_work_above_a_limit_is_refused_naming_field_value_and_limit(overrides, field, limit):
    with pytest.raises(ConfigError) as info:
        load_config(None, overrides)
    err = info.value
    assert err.field == field
    assert err.value == overrides[field]
    text = str(err)
    assert limit in text and f"{overrides[field]!r}" in text
    assert len(text.splitlines()) == 1


def test_limits_are_fields_that_can_be_raised():
    with pytest.raises(ConfigError, match="weld.max_samples"):
        load_config(None, {"weld.dt": 0.0005})
    cfg = load_config(
        None, {"weld.dt": 0.0005, "weld.max_samples": 2_000_000, "job.max_memory": 1e11}
    )
    assert work_estimate(cfg).weld_samples == time_law_from_config(cfg).sample_times(0.0005).size


def test_verification_off_needs_no_steps():
    cfg = load_config(None, {"verify.enabled": False, "verify.dt": 1e-9})  # not run: no check
    assert work_estimate(cfg).verify_steps == 0 and work_estimate(cfg).verify_runs == 0
    assert work_estimate(load_config(None, {"verify.open_loop": False})).verify_runs == 1


# --------------------------------------------------------------------------- RK4 stability
def test_real_axis_limit_is_where_the_amplification_reaches_one():
    assert abs(rk4_amplification(-RK4_REAL_AXIS_LIMIT)) == pytest.approx(1.0, abs=1e-12)
    assert abs(rk4_amplification(-RK4_REAL_AXIS_LIMIT * 0.999)) < 1.0
    assert abs(rk4_amplification(-RK4_REAL_AXIS_LIMIT * 1.001)) > 1.0
    # critical damping: the double pole -wn; overdamped: the fast pole wn (zeta + sqrt(zeta^2-1))
    assert rk4_stability_limit(1.0) == pytest.approx(RK4_REAL_AXIS_LIMIT, rel=1e-12)
    fast = 3.0 + math.sqrt(8.0)
    assert rk4_stability_limit(3.0) == pytest.approx(RK4_REAL_AXIS_LIMIT / fast, rel=1e-12)


def _error_growth(wn_dt: float, zeta: float, law: str, steps: int = 4000) -> float:
    """|x| after ``steps`` RK4 steps of the error dynamics from x = (1, 0, 0), the project's
    tableau (pipeweld.simulation.integrators.rk4_tableau) with computed torque's exact
    cancellation: q'' = u - kp q - kd v + ki xi, desired 0."""
    h, wn = 1.0, wn_dt  # time in units of dt
    kp, kd, ki = ControlGains(wn, zeta).feedback_gains(law)
    w, w_end = rk4_tableau(h, kp, kd, ki)
    x = np.array([1.0, 0.0, 0.0])
    for _ in range(steps):
        z = np.zeros(13)
        z[:3] = x
        for s in range(4):
            z[3 + s] = w[s, 2] @ z  # the stage acceleration is the control input
        x = w_end @ z
        if not np.all(np.isfinite(x)) or np.abs(x).max() > 1e6:
            return math.inf
    return float(np.abs(x[:2] if ki == 0.0 else x).max())  # xi holds a constant under PD


@pytest.mark.parametrize("zeta", [0.3, 0.7, 1.0, 1.5, 4.0])
@pytest.mark.parametrize("law", ["computed_torque", "computed_torque_pid"])
def test_rk4_just_below_the_bound_is_stable_and_just_above_grows(zeta, law):
    bound = rk4_stability_limit(zeta, law)
    assert _error_growth(0.98 * bound, zeta, law) < 1.0
    assert _error_growth(1.02 * bound, zeta, law) == math.inf


def test_unstable_rk4_step_is_refused_up_front():
    with pytest.raises(ConfigError) as info:
        load_config(None, {"verify.dt": 0.2, "verify.natural_frequency": 100.0})
    assert info.value.field == "verify.dt" and info.value.value == 0.2
    assert "2.785" in str(info.value) and "verify.natural_frequency" in str(info.value)
    with pytest.raises(ConfigError) as info:
        load_config(None, {"verify.natural_frequency": 300.0})  # 300 rad/s * 0.01 s = 3
    assert info.value.field == "verify.natural_frequency"
    load_config(None, {"verify.natural_frequency": 270.0})  # 2.7: stable
    load_config(None, {"verify.natural_frequency": 300.0, "verify.law": "open_loop"})  # no loop


def test_rung_spacing_matches_the_planner():
    from pipeweld.config.workload import RUNG_STEPS as ESTIMATED
    from pipeweld.planning.search import RUNG_STEPS

    assert ESTIMATED == RUNG_STEPS


def test_a_procedures_work_bounds_its_arcs_from_above():
    """The bound from the numbers alone against the arcs as the procedure times them."""
    from pipeweld.config.job_config import work_inputs
    from pipeweld.procedure.wps_table import procedure_timings
    from tests.procedure_support import example_config

    cfg = example_config()
    inputs = work_inputs(cfg)
    timings = procedure_timings(cfg)
    actual = sum(t.law.duration for t in timings)
    assert actual <= inputs.duration <= 1.1 * actual  # 2958.5 s within 3063 s
    assert inputs.seam_angle_span == pytest.approx(max(t.arc.span for t in timings), rel=1e-12)
    assert inputs.travel_speed == min(r.path.travel_speed for t in timings for r in t.rows)


def test_a_procedure_too_slow_to_sample_names_its_slowest_sector():
    from pipeweld.config.job_config import config_from_dict
    from tests.procedure_support import example_data

    data = example_data()
    data["procedure"]["passes"][2]["sectors"][1]["travel_speed"] = 1e-7
    data["procedure"]["travel_speed_range"] = [1e-8, 0.01]
    with pytest.raises(ConfigError) as caught:
        config_from_dict(data)
    assert caught.value.field == "procedure.passes[2].sectors[1].travel_speed"
    assert "weld.max_samples" in str(caught.value)
