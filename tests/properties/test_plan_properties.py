"""Property tests of ``pipeweld plan`` (issue 23): a path, a diagnosis, or a one-line refusal.

Draws the fields the planner reads (the pipe's placement, the seam, every planner
setting, the construction, the link lengths) on a coarse planner (5 deg samples, 15 deg
grid: about 1 s a plan), and ``--poses``. Most draws set one field out of range and
must be refused before any planning. A plan (exit 0) is ``path.csv`` of finite numbers
and ``poses.png``; a seam the arm cannot follow (exit 1) is the diagnosis folder with
a three-line summary on stderr.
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
    entries,
    folder_command_ends_well,
    overrides,
    set_args,
    strict_json,
)

L = load_config().robot.link_lengths
#: The coarsest planner the ranges allow (about 1 s a plan on the paper's arm).
COARSE = {"planner.sample_spacing": 0.087, "planner.grid_step": 0.26}
PATH_COLUMNS = ["phi"] + [f"q{i}" for i in range(1, 7)] + ["clearance"]
PLAN_FILES = {"path.csv", "poses.png"}
DIAGNOSIS_FILES = {"diagnosis.md", "diagnosis.json", "plots"}

INSIDE = {
    "pipe.diameter": st.floats(0.6, 1.4),
    "pipe.distance": st.floats(1.0, 9.5),
    "pipe.centre_height": st.floats(2.5, 4.5),
    "weld.start_angle": st.floats(-7.0, 7.0),
    "weld.direction": st.sampled_from(["ccw", "cw"]),
    "weld.overlap": st.floats(0.0, 0.5),
    "weld.standoff": st.floats(0.002, 0.02),
    "planner.elbow": st.sampled_from(["auto", "up", "down"]),
    "planner.clearance_margin": st.floats(0.0, 0.2),
    "planner.floor_margin": st.floats(0.0, 0.2),
    "planner.min_elbow_sine": st.floats(0.0, 0.3),
    "planner.max_joint_rate": st.floats(0.5, 5.0),
    "planner.knot_spacing": st.floats(0.1, 1.0),
    "planner.objective": st.sampled_from(["torque", "weighted", "clearance"]),
    "planner.effort_weights": st.lists(st.floats(0.1, 10.0), min_size=5, max_size=5),
    "planner.sample_spacing": st.floats(0.06, 0.087),
    "planner.grid_step": st.floats(0.2, 0.26),
    "robot.link_lengths": st.tuples(*(st.floats(0.8 * v, 1.2 * v) for v in L)).map(list),
}

OUTSIDE = {
    "pipe.diameter": [*NON_FINITE, 0.0, -1.0, 1e300],
    "pipe.distance": [*NON_FINITE, -3.0, 0.0, 1e300],
    "pipe.centre_height": [*NON_FINITE, 0.0, 0.2, 1e300],
    "weld.start_angle": [*NON_FINITE, 1e300, -1e4],
    "weld.direction": ["up", 1, None],
    "weld.overlap": [*NON_FINITE, -7.0, 1e300, 4.0],
    "weld.standoff": [*NON_FINITE, -1.0, 1e300],
    "planner.elbow": ["sideways", 0, None],
    "planner.clearance_margin": [*NON_FINITE, -0.1, 1e300],
    "planner.floor_margin": [math.nan, -0.1],
    "planner.plinth_margin": [math.inf, -1.0],
    "planner.min_elbow_sine": [2.0, -0.1, math.nan],
    "planner.max_joint_rate": [0.0, -1.0, math.inf],
    "planner.knot_spacing": [0.0, 1e-9, 10.0],
    "planner.objective": ["fast", 3],
    "planner.effort_weights": [[1.0] * 4, [0.0] * 5, [math.nan] * 5],
    "planner.sample_spacing": [*NON_FINITE, 0.0, 1e-9, -0.01, 10.0],
    "planner.grid_step": [*NON_FINITE, 1e-9, -1.0, 1.0],
    "planner.clearance_target": [0.0, math.inf],
    "planner.link_margin": [-1.0, 1e300],
    "robot.link_lengths": [[1.0, 2.0], [math.nan, *L[1:]], [-1.0, *L[1:]], "abc"],
    "construction.kind": ["layered"],
}


def _complete_plan(out: Path, status: int) -> None:
    assert out.is_dir()
    if status == 1:  # the seam cannot be followed: the diagnosis only
        assert entries(out) == DIAGNOSIS_FILES, sorted(entries(out))
        strict_json((out / "diagnosis.json").read_text(encoding="utf-8"), "diagnosis.json")
        assert (out / "plots" / "closest_poses.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert_finite_files(out)
        return
    assert entries(out) == PLAN_FILES, sorted(entries(out))
    columns = assert_finite_csv(out / "path.csv", PATH_COLUMNS)
    phi = columns["phi"]
    assert len(phi) >= 2 and (abs(phi[-1] - phi[0]) >= 2 * math.pi - 1e-9), (phi[0], phi[-1])
    assert (out / "poses.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@st.composite
def plan_arguments(draw: st.DrawFn) -> tuple[list[str], list[str]]:
    """Arguments of ``pipeweld plan`` (less -o) and what a refusal must name."""
    fields, bad = draw(overrides(INSIDE, OUTSIDE, p_inside=0.15, p_outside=0.7))
    args = set_args({**COARSE, **fields})
    names = [] if bad is None else [bad]
    if draw(st.integers(0, 4)) == 0:
        poses = draw(st.sampled_from([1, 24, 0, -1, 25, 1000]))
        args += ["--poses", str(poses)]
        if not 1 <= poses <= 24:
            names.append("--poses")
    return args, names


def _plan_ends_well(args: list[str], names: list[str]) -> str:
    return folder_command_ends_well("plan", args, names, _complete_plan)


@pytest.mark.slow
@settings(max_examples=10, deadline=None, phases=[Phase.explicit, Phase.generate],
          suppress_health_check=[HealthCheck.too_slow])
@example(args=(set_args({**COARSE, "pipe.distance": 9.0}), []))  # out of reach: exit 1
@example(args=(set_args({**COARSE, "weld.direction": "cw", "weld.start_angle": 3.0}), []))
@given(args=plan_arguments())
def test_every_plan_input_gives_a_path_a_diagnosis_or_a_one_line_refusal(args):
    event(_plan_ends_well(*args))
