"""diagnosis.md, diagnosis.json and the stderr lines carry the diagnosis's numbers."""

from __future__ import annotations

import json
import math

from pipeweld.outputs.text_formats import json_text
from pipeweld.reports.diagnosis_report import (
    diagnosis_markdown,
    diagnosis_summary,
    fix_text,
    summary_lines,
)
from tests.diagnosis_support import made_diagnosis, rate_diagnosis


def test_summary_lines_name_where_what_binds_and_the_fix(paper_cfg):
    where, fix = summary_lines(made_diagnosis(paper_cfg))
    assert where == "no feasible pose at phi 10.0 deg to 20.0 deg; binding: floor"
    assert fix == "nearest fix: pipe.centre_height = 2.9 m (now 1 m, +1.9 m) (diagnosis 2.5 s)"
    _, fix = summary_lines(rate_diagnosis(paper_cfg))
    assert fix.startswith("nearest fix: planner.max_joint_rate >= 1.25; pipe.centre_height")


def test_markdown_has_the_interval_the_ranges_and_the_time(paper_cfg):
    text = diagnosis_markdown(made_diagnosis(paper_cfg), "paper")
    assert "| 10.0 deg | 20.0 deg | 9.5 deg | 20.5 deg | floor | floor 42 |" in text
    assert "| `pipe.centre_height` | 1 m | 2.87 m to 10 m | 2.9 m to 10 m | 2.9 m" in text
    assert "Diagnosis time 2.50 s, of which the 1-D searches 2.00 s (33 searches)." in text
    assert "![closest poses](plots/closest_poses.png)" in text
    text = diagnosis_markdown(rate_diagnosis(paper_cfg), "paper")
    assert "planner.max_joint_rate = 1.25 rad/rad" in text


def test_json_is_finite_and_round_trips_the_numbers(paper_cfg):
    d = made_diagnosis(paper_cfg)
    data = json.loads(json_text(diagnosis_summary(d), "diagnosis.json"))
    assert data["feasible"] is False and data["best_fix"] == {"field": "pipe.centre_height",
                                                              "value": 2.9}
    assert math.isclose(data["intervals"][0]["phi_to"], math.radians(20.0), rel_tol=1e-15)
    assert data["fixes"][1]["ranges"] == [{"low": 2.9, "high": 10.0, "below": 2.88,
                                           "above": None}]
    assert data["closest_poses"][0]["joints_in_world"] == d.closest[0].joints_in_world.tolist()


def test_fix_text_in_degrees_for_angles(paper_cfg):
    start = made_diagnosis(paper_cfg).fixes[2]
    assert fix_text(start) == "weld.start_angle: no value in -180.00 deg...137.51 deg works"
