"""Property tests of ``pipeweld design`` (issue 23): a design, a report of none, or one line.

Each sizing round plans and sizes a weld (1-3 s on the coarse planner), so the loop is
held to one round and most draws set one field the design reads out of range (the
design settings, the parts named in ``robot.*``, the motor and structure criteria),
which must be refused before the first round. The issue's case (a pipe 1.2 m off, the
paper's link ratios at 0.21: no round finds a path) is an explicit example; it ended
in a TypeError. A design that runs writes design.json (strict JSON, its verdict the
exit status) and design_report.md (no "None", no NaN), and, when it works, a
design.yaml that loads again.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, event, example, given, settings
from hypothesis import strategies as st

from pipeweld.config.loading import load_config
from pipeweld.design.design_report import NO_PATH
from pipeweld.parts.actuators import all_actuators
from tests.properties.cli_support import (
    NON_FINITE,
    assert_finite_files,
    check_ends_well,
    entries,
    folder_command_ends_well,
    overrides,
    run_cli,
    set_args,
    strict_json,
    workspace,
)

#: A coarse planner, a fast weld and one round: 1-3 s (exit 1: one round is no fixed point).
CHEAP = {"planner.sample_spacing": 0.087, "planner.grid_step": 0.26,
         "weld.travel_speed": 0.01, "weld.dt": 0.5, "design.max_rounds": 1}
#: The issue's case: the planner finds no pose at the seam's start, in any round.
NO_PATH_CASE = {"pipe.distance": 1.2, "robot.link_lengths": [0.6762, 0.6279, 0.5796, 0.5313,
                                                             0.4830]}
DESIGN_FILES = {"design.yaml", "robot.urdf", "bom.csv", "bom.md", "design_report.md",
                "design.json", "plots"}
REPORT_FILES = {"design_report.md", "design.json", "plots"}  # plots/best_arm.png
ACTUATORS = sorted(a.name for a in all_actuators())

INSIDE = {
    "design.objective": st.sampled_from(["mass", "price"]),
    "robot.actuators": st.lists(st.sampled_from(["", *ACTUATORS]), min_size=6, max_size=6),
    "motors.safety_factor": st.floats(1.0, 4.0),
    "motors.inertia_ratio_limit": st.floats(3.0, 30.0),
    "structure.target_factor": st.floats(1.0, 4.0),
    "structure.deflection_fraction": st.floats(0.05, 1.0),
    "pipe.distance": st.floats(1.0, 3.4),
}

OUTSIDE = {
    "design.max_rounds": [0, 11, 1.5, "two", -1, 10**30],
    "design.objective": ["cheap", 0, None],
    "design.scale_lengths": ["yes", 1],
    "design.length_scale_range": [[1.0, 0.5], [0.0, 1.0], [0.5], [0.5, math.inf], [0.5, 0.5]],
    "design.scale_tolerance": [0.0, 1.0, math.nan],
    "robot.actuators": [["nope"] * 6, ["NEMA17-0.59Nm"] * 5, ["NEMA17-0.59Nm+CSG-99-1"] * 6],
    "robot.profiles": [["nope"] * 5, ["pmma_bar_20x3"] * 4, ["pmma_bar_120x3"] * 5],
    "motors.safety_factor": [0.0, -1.0, math.inf, 1e300],
    "motors.inertia_ratio_limit": [0.0, math.nan],
    "motors.gear_ratios": [[1.0] * 5, [-1.0] * 6],
    "structure.buckling_factor": [1.0, math.nan],
    "structure.deflection_fraction": [0.0, 2.0],
    "structure.target_factor": [0.0, -math.inf],
    "structure.material": ["balsa"],
    "structure.deflection_limit": [-1.0, *NON_FINITE],
    "pipe.distance": [*NON_FINITE, 0.0],
}


def _complete_design(out: Path, status: int) -> None:
    summary = strict_json((out / "design.json").read_text(encoding="utf-8"), "design.json")
    assert status == (0 if summary["feasible"] else 1), (status, summary["feasible"])
    assert entries(out) == (DESIGN_FILES if status == 0 else REPORT_FILES), sorted(entries(out))
    report = (out / "design_report.md").read_text(encoding="utf-8")
    assert "None" not in report
    if summary["binding"] is not None:
        assert summary["binding"]["message"] in report
    assert_finite_files(out)
    assert isinstance(summary["path_found"], bool)
    if not summary["path_found"]:
        assert summary["design"]["moving_mass"] is None and not summary["feasible"]
        assert f"| moving mass [kg] | {NO_PATH} | {NO_PATH} | |" in report
    else:
        assert re.search(r"\| moving mass \[kg\] \| \d", report), report[:2000]
    if status == 0:
        load_config(out / "design.yaml")  # runs as is: `pipeweld weld --config design.yaml`


@st.composite
def design_arguments(draw: st.DrawFn) -> tuple[list[str], list[str]]:
    """Arguments of ``pipeweld design`` (less -o) and what a refusal must name."""
    fields, bad = draw(overrides(INSIDE, OUTSIDE, p_inside=0.2, p_outside=0.75))
    args = set_args({**CHEAP, **fields})
    if bad is not None and draw(st.booleans()):  # the length search only where refused
        args.append("--scale-lengths")
    return args, [] if bad is None else [bad]


def _design_ends_well(args: list[str], names: list[str]) -> str:
    return folder_command_ends_well("design", args, names, _complete_design)


@pytest.mark.slow
@settings(max_examples=6, deadline=None, phases=[Phase.explicit, Phase.generate],
          suppress_health_check=[HealthCheck.too_slow])
@example(args=(set_args({**CHEAP, **NO_PATH_CASE}), []))  # the issue's: no round has a path
@example(args=(set_args(CHEAP), []))  # the paper's arm, one round: no fixed point, exit 1
@given(args=design_arguments())
def test_every_design_input_gives_a_design_a_report_or_a_one_line_error(args):
    event(_design_ends_well(*args))


def test_the_issues_design_ends_in_a_report_that_no_round_had_a_path():
    # The issue's command as given (default planner; the planner refuses round 1 at once).
    args = set_args(NO_PATH_CASE)
    with workspace() as ws:
        run = run_cli(["design", *args, "-o", str(ws.out)])
        assert check_ends_well(run, "design", ws, ws.out, _complete_design) == "exit 1"
    assert "design round 1: refused" in run.stdout
    assert run.err_lines[0].startswith("pipeweld design: no working design: weld path")
