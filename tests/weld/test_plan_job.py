"""The plan job (pipeweld.weld.plan_job): path.csv holds the planner's samples as planned."""

from __future__ import annotations

import io

import numpy as np

from pipeweld.weld.plan_job import PATH_COLUMNS, PLAN_OUTPUTS, PlanResult, path_csv


def test_path_csv_reads_back_as_the_planners_samples(paper_cfg, paper_plan):
    text = path_csv(paper_plan)
    header, *rows = text.splitlines()
    assert header.split(",") == list(PATH_COLUMNS)
    table = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1)
    assert table.shape == (len(paper_plan.phi), 8) and len(rows) == len(paper_plan.phi)
    np.testing.assert_array_equal(table[:, 0], paper_plan.phi)  # repr: exact round trip
    np.testing.assert_array_equal(table[:, 1:7], paper_plan.q)
    np.testing.assert_array_equal(table[:, 7], paper_plan.clearance)


def test_the_plan_folder_is_path_csv_and_poses_png(paper_cfg, paper_plan):
    result = PlanResult(paper_cfg, paper_plan, "phi\n", b"\x89PNG")
    assert PLAN_OUTPUTS.files(result) == {"path.csv": "phi\n", "poses.png": b"\x89PNG"}
