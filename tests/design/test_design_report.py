"""design_report.md from design.json: every cell renders, a missing value says so (issue 23)."""

from __future__ import annotations

import json
import re

from pipeweld.cli import main
from pipeweld.design.design_report import MISSING, NO_PATH, design_report, side_by_side

#: The issue's case: a pipe 1.2 m from the plinth, the paper's link ratios at 0.21 of their
#: length. The planner finds no pose at the seam's start, so no round has a path.
NO_PATH_ARGS = ["--set", "pipe.distance=1.2",
                "--set", "robot.link_lengths=[0.6762,0.6279,0.5796,0.5313,0.4830]"]


def _summary_without_path() -> dict:
    column = {"link_lengths": [1.0] * 5, "sections": "solid", "actuators": [],
              "profiles": [], "moving_mass": None, "peak_efforts": None, "checks": {}}
    limits = {"motor_factor": 2.0, "gearbox_factor": 1.0, "inertia_ratio": 10.0,
              "link_factor": 2.0, "buckling_factor": 2.0, "varying_deflection": 0.001}
    binding = {"message": "weld path (the planner finds no path: out of reach)"}
    refused = {"index": 1, "seconds": 0.5, "moving_mass": None, "peak_efforts": None,
               "ok": None, "refusal": "out of reach", "checked": False, "changed": "",
               "failures": []}
    return {"config_name": "c", "feasible": False, "path_found": False, "binding": binding,
            "objective": "mass", "seconds": 0.5, "limits": limits,
            "configured": dict(column), "design": dict(column), "rounds": [refused]}


def test_a_column_without_a_path_says_no_path_in_every_cell():
    rows = side_by_side(_summary_without_path())
    mass = next(r for r in rows if r.startswith("| moving mass"))
    assert mass == f"| moving mass [kg] | {NO_PATH} | {NO_PATH} | |"
    efforts = [r for r in rows if r.startswith("| peak abs(tau")]
    assert len(efforts) == 6 and all(r.count(NO_PATH) == 2 for r in efforts)
    report = design_report(_summary_without_path())
    assert "No round found a weld path" in report and "None" not in report


def test_a_missing_criterion_of_a_planned_column_is_a_dash():
    summary = _summary_without_path()
    summary["design"].update(moving_mass=12.5, peak_efforts=[1.0] * 6,
                             checks={"motor_factor": 3.0})
    rows = side_by_side(summary)
    motor = next(r for r in rows if r.startswith("| least motor"))
    assert motor.endswith(f"| {NO_PATH} | 3 | >= 2 |")
    link = next(r for r in rows if r.startswith("| least link"))
    assert link.endswith(f"| {NO_PATH} | {MISSING} | >= 2 |")
    assert "| moving mass [kg] | no path | 12.50 | |" in rows


def test_the_issues_design_without_a_path_ends_in_exit_1_and_an_honest_report(tmp_path,
                                                                             capsys):
    # It ended in "TypeError: unsupported format string passed to NoneType.__format__".
    out = tmp_path / "design"
    assert main(["design", *NO_PATH_ARGS, "--quiet", "-o", str(out)]) == 1
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and "no working design" in err[0] and "no path" in err[0], err
    assert sorted(p.name for p in out.iterdir()) == ["design.json", "design_report.md", "plots"]
    # both columns without a path: the picture of the cell, each panel with its note
    assert (out / "plots" / "best_arm.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    summary = json.loads((out / "design.json").read_text(),
                         parse_constant=lambda c: f"non-finite {c}")
    assert summary["path_found"] is False and summary["feasible"] is False
    assert summary["design"]["moving_mass"] is None
    assert "non-finite" not in json.dumps(summary)
    report = (out / "design_report.md").read_text()
    assert f"| moving mass [kg] | {NO_PATH} | {NO_PATH} | |" in report
    assert "None" not in report and not re.search(r"\b(nan|inf)\b", report, re.I)


def test_a_design_without_a_path_says_so():
    from pipeweld.config.loading import load_config
    from pipeweld.design.design_job import run_design

    cfg = load_config(None, {"pipe.distance": 1.2,
                             "robot.link_lengths": [0.6762, 0.6279, 0.5796, 0.5313, 0.4830]})
    result = run_design(cfg)
    assert not result.path_found and not result.feasible
    assert result.outcome.rounds[0].refusal is not None
    assert sorted(result.files) == ["design.json", "design_report.md", "plots/best_arm.png"]


def test_the_pareto_section_lists_every_member_and_marks_the_returned_one():
    from pipeweld.design.design_report import pareto_section
    from pipeweld.design.pareto import pareto_front, pareto_summary
    from tests.design.optimize_support import priced_candidate

    results = [priced_candidate(0, 5.0, 900.0, 1.1), priced_candidate(1, 6.0, 700.0, 1.8),
               priced_candidate(2, 7.0, 800.0, 3.0), priced_candidate(3, 8.0, 500.0, 1.4)]
    pareto = pareto_summary(pareto_front(results))
    lines = pareto_section({"objective": "pareto", "best": 1, "pareto": pareto})
    rows = [x for x in lines if re.match(r"\| \d", x)]
    assert [int(r.split()[1]) for r in rows] == [0, 1, 3]  # 2 is dominated by 1
    assert "← returned" in rows[1] and "1.8 |" in rows[1] and "| 700 |" in rows[1]
    assert "3 of the 4 working candidates with a price" in "\n".join(lines)
    empty = pareto_summary(pareto_front([]))
    assert "no front" in "\n".join(pareto_section({"objective": "mass", "best": None,
                                                   "pareto": empty}))
