from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.config.job_config import config_from_dict
from pipeweld.sweep.points import sweep_points
from pipeweld.sweep.runner import RESULT_COLUMNS, ModelCache, PointTask, run_point
from pipeweld.sweep.spec import load_spec
from pipeweld.sweep.table import input_cells, table_columns
from pipeweld.weld.weld_job import run_weld
from tests.sweep.support import write_spec


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    folder = tmp_path_factory.mktemp("runner")
    spec = load_spec(write_spec(folder, {"pipe.diameter": [0.8], "pipe.distance": [0.3, 3.0],
                                         "pipe.centre_height": [3.45, 0.3]}))
    return spec, sweep_points(spec)


def _task(spec, point, urdf=False):
    return PointTask(point.index, point.digest, input_cells(spec, point.values), point.data,
                     spec.name, urdf)


def test_feasible_point_row_equals_a_single_weld_run(small):
    spec, points = small
    point = next(p for p in points if p.values == (0.8, 3.0, 3.45))
    cache = ModelCache()
    row, urdf = run_point(_task(spec, point, urdf=True), cache)
    assert [n for n, _ in table_columns(spec)] == list(row)  # every column, in order
    cfg = config_from_dict(point.data)
    alone = run_weld(cfg)  # its own robot model: no cache
    s = alone.summary
    assert row["feasible"] is s["feasible"] is True and row["reason"] == ""
    assert row["min_clearance"] == s["min_clearance"]
    # What `pipeweld plan` prints as the min clearance: the planner's own check.
    assert row["path_min_clearance"] == alone.path.min_fine_clearance
    for j in range(1, 7):
        assert row[f"peak_effort_q{j}"] == s[f"q{j}"]["peak_abs_effort"]
        assert row[f"motor_q{j}"] == s["motors"]["joints"][f"q{j}"]["motor"]
    assert row["torque_bound_q2"] == s["torque_bound"]["continuous"][0] > 0.0
    # The ratio to the torque bound: peak |tau2| over the least peak of a continuous path.
    np.testing.assert_allclose(row["torque_ratio"],
                               row["peak_effort_q2"] / row["torque_bound_q2"], rtol=1e-12)
    structure = s["structure"]
    assert row["min_safety_factor"] == structure["min_safety_factor"]
    assert row["structure_ok"] is not (structure["fails_strength"] or
                                       structure["fails_deflection"] or
                                       structure["fails_stability"])
    assert urdf == alone.robot_urdf and row["error"] == "" and row["seconds"] > 0.0
    # The worker's cache builds one model per robot (the arm, and the arm with its chosen
    # motors mounted: motors.include_masses) and gives the same row again.
    again, _ = run_point(_task(spec, point), cache)
    assert (cache.misses, cache.hits) == (2, 2)
    assert {k: v for k, v in row.items() if k != "seconds"} == {
        k: v for k, v in again.items() if k != "seconds"}


def test_planner_and_config_failures_are_rows(small):
    spec, points = small
    cache = ModelCache()
    in_pipe = next(p for p in points if p.values == (0.8, 0.3, 3.45))
    row, urdf = run_point(_task(spec, in_pipe, urdf=True), cache)
    assert (row["feasible"], row["reason"], urdf) == (False, "planner", None)
    assert "joint 2" in row["reason_text"] and row["min_clearance"] is None
    low = next(p for p in points if p.values == (0.8, 0.3, 0.3))  # 0.3 m < R: pipe in the floor
    row, _ = run_point(_task(spec, low), cache)
    assert (row["feasible"], row["reason"], row["error"]) == (False, "config", "")
    assert "pipe.centre_height" in row["reason_text"]


def test_a_point_that_raises_is_an_error_row(small):
    spec, points = small

    def broken_planner(cfg):
        raise RuntimeError("planner crashed\non two lines")

    row, urdf = run_point(_task(spec, points[0]), ModelCache(), plan=broken_planner)
    assert (row["feasible"], row["reason"], urdf) == (False, "error", None)
    assert row["error"].startswith("RuntimeError: planner crashed on two lines (at test_runner.py:")
    assert "\n" not in row["error"]
    results = [name for name, _ in RESULT_COLUMNS if name not in
               ("feasible", "reason", "reason_text", "error", "seconds")]
    assert all(row[name] is None for name in results)
    assert math.isfinite(row["seconds"]) and np.isscalar(row["index"])
