"""Property tests of ``pipeweld cycle`` (issue 23): a whole cycle, a refusal, or one line.

The cycle is the dearest command here (a plan, TOPP-RA moves, the clearance checks,
the animation and the ROS export: ~3 s of CPU on the coarse planner and a fast weld),
so few draws, most of them one ``cycle.*`` or ``export.*`` field out of range, which
must be refused before the planner runs. A cycle that runs (exit 0, or 1 when not
feasible) writes its whole folder, every number finite, ``config.yaml`` loadable again
and the exit status following ``summary.json``'s verdict; a phase that collides is
exit 1 with one line naming the phase and nothing written.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, event, example, given, settings
from hypothesis import strategies as st

from pipeweld.config.loading import load_config
from tests.properties.cli_support import (
    NON_FINITE,
    assert_finite_csv,
    assert_finite_files,
    check_ends_well,
    entries,
    overrides,
    run_cli,
    set_args,
    strict_json,
    workspace,
)

#: A coarse planner, a fast weld (10 s for the paper's seam) and no verification.
CHEAP = {"planner.sample_spacing": 0.087, "planner.grid_step": 0.26,
         "weld.travel_speed": 0.05, "weld.dt": 0.2, "verify.enabled": False}
CYCLE_FILES = {"trajectory.csv", "summary.json", "report.md", "robot.urdf", "workcell.urdf",
               "config.yaml", "plots", "animation.html", "ros"}
#: A park pose whose approach runs link 3 into the pipe (tests/cycle/test_cycle_job.py).
COLLIDING_PARK = [3.45, 1.82, -2.31, 0.04, 0.23, 2.15]

INSIDE = {
    "cycle.park_lift": st.floats(0.3, 1.5),
    "cycle.lift": st.floats(0.01, 0.1),
    "cycle.park_dwell": st.floats(0.0, 2.0),
    "cycle.pre_flow": st.floats(0.0, 1.0),
    "cycle.post_flow": st.floats(0.0, 1.0),
    "cycle.touch_speed": st.floats(0.005, 0.05),
    # within the URDF's: the plinth's 0.1 m/s, the revolute joints' 1 rad/s
    "cycle.velocity_limits": st.tuples(st.floats(0.02, 0.1), *[st.floats(0.05, 1.0)] * 5)
    .map(list),
    "cycle.acceleration_limits": st.lists(st.floats(0.05, 1.0), min_size=6, max_size=6),
    "cycle.ramp_time": st.floats(0.0, 0.5),
    "cycle.check_spacing": st.floats(0.003, 0.02),
    "export.rate": st.floats(20.0, 250.0),
    "export.waypoint_step": st.floats(0.1, 1.0),
}

OUTSIDE = {
    "cycle.park": [[1.0, 2.0], [math.nan] * 6, [1e4] * 6, "home", [[1.0]] * 6],
    "cycle.park_lift": [*NON_FINITE, 0.0, -1.0, 1e300, 6.0],
    "cycle.lift": [0.0, 5.0, math.nan],
    "cycle.park_dwell": [-1.0, 1e6, math.inf],
    "cycle.pre_flow": [math.nan, -1.0],
    "cycle.post_flow": [1e300, -0.5],
    "cycle.touch_speed": [0.0, 10.0, -math.inf],
    "cycle.velocity_limits": [[0.05, 0.5, 0.5], [0.0] * 6, [math.inf] * 6, "fast"],
    "cycle.acceleration_limits": [[-1.0] * 6, [1e300] * 6],
    "cycle.effort_limits": [[5000, 2000, 2000, 2000, 2000, 1e6], [0.0] * 6],
    "cycle.ramp_time": [61.0, -0.1, math.nan],
    "cycle.check_spacing": [0.0, 1.0, 1e-9],
    "export.rate": [0.0, 1e5, math.nan],
    "export.waypoint_step": [0.0, 1e3],
    "verify.dt": [0.0, math.nan, 100.0],
    "verify.law": ["magic"],
}


def _complete_cycle(out: Path, status: int) -> None:
    assert CYCLE_FILES <= entries(out), sorted(CYCLE_FILES - entries(out))
    assert not any(p.name.startswith(".") for p in out.rglob("*"))
    summary = strict_json((out / "summary.json").read_text(encoding="utf-8"), "summary.json")
    assert status == (0 if summary["feasible"] else 1), (status, summary["feasible"])
    table = assert_finite_csv(out / "trajectory.csv", ["t", "q1", "tau6"], text=["phase"])
    t = table["t"]
    assert t[0] == 0.0 and (t[1:] > t[:-1]).all()
    assert math.isclose(t[-1], summary["cycle_time"], rel_tol=0.0, abs_tol=1e-6)
    assert_finite_csv(out / "ros" / "joint_states.csv")
    assert_finite_files(out)
    load_config(out / "config.yaml")  # the cycle's configuration runs again as written


@st.composite
def cycle_arguments(draw: st.DrawFn) -> tuple[list[str], list[str]]:
    """Arguments of ``pipeweld cycle`` (less -o) and what a refusal must name."""
    fields, bad = draw(overrides(INSIDE, OUTSIDE, p_inside=0.2, p_outside=0.8))
    return set_args({**CHEAP, **fields}), [] if bad is None else [bad]


def _cycle_ends_well(args: list[str], names: list[str]) -> str:
    with workspace() as ws:
        run = run_cli(["cycle", *args, "-o", str(ws.out), "--quiet"])
        outcome = check_ends_well(run, "cycle", ws, ws.out, _complete_cycle, names,
                                  bare_refusal=True)
        if outcome == "exit 1, refused":
            assert "cycle phase" in run.stderr or "infeasible" in run.stderr, run.stderr
        return outcome


@pytest.mark.slow
@settings(max_examples=8, deadline=None, phases=[Phase.explicit, Phase.generate],
          suppress_health_check=[HealthCheck.too_slow])
# a whole cycle; its pre_flow shorter than 1e-9 of a sample period has no sample of its
# own (its summary ended in "zero-size array to reduction operation maximum")
@example(args=(set_args({**CHEAP, "cycle.park_lift": 0.5, "export.rate": 50.0,
                         "cycle.pre_flow": 1e-300}), []))
@example(args=(set_args({**CHEAP, "cycle.park": COLLIDING_PARK}), []))  # exit 1
@given(args=cycle_arguments())
def test_every_cycle_input_gives_a_cycle_a_refusal_or_a_one_line_error(args):
    event(_cycle_ends_well(*args))
