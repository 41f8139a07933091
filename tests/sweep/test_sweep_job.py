"""The sweep on an embedded LocalCluster: outputs, determinism, single runs, resume."""

from __future__ import annotations

import shutil

import numpy as np
import pyarrow.parquet as pq
import pytest

from pipeweld.cli import main
from pipeweld.config.job_config import config_from_dict
from pipeweld.exceptions import OutputPathError
from pipeweld.robot.description import render_robot_urdf
from pipeweld.sweep.points import sweep_points
from pipeweld.sweep.runner import ModelCache, PointTask, run_point
from pipeweld.sweep.spec import load_spec
from pipeweld.sweep.sweep_job import run_sweep, urdf_name
from pipeweld.sweep.table import TABLE_CSV, TABLE_PARQUET, input_cells
from tests.sweep.support import without_time, write_spec

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def two_workers(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sweep")
    spec_path = write_spec(folder)
    outcome = run_sweep(spec_path, folder / "out", workers=2, urdf=True, quiet=True)
    return spec_path, outcome


def test_sweep_on_a_local_cluster_writes_the_table_and_the_atlas(two_workers):
    spec_path, outcome = two_workers
    out, rows = outcome.out_dir, outcome.rows
    assert (outcome.ran, outcome.resumed, outcome.errors, outcome.info["workers"]) == (4, 0, 0, 2)
    assert [r["index"] for r in rows] == [0, 1, 2, 3]
    assert [(r["pipe.diameter"], r["pipe.distance"]) for r in rows] == [
        (0.8, 0.3), (0.8, 3.0), (1.0, 0.3), (1.0, 3.0)]
    assert [r["feasible"] for r in rows] == [False, True, False, True]
    assert [r["reason"] for r in rows] == ["planner", "", "planner", ""]
    table = pq.read_table(out / TABLE_PARQUET).to_pylist()
    assert table == rows
    csv_lines = (out / TABLE_CSV).read_text().splitlines()
    assert len(csv_lines) == 5 and csv_lines[1].startswith("0,")
    assert sorted(p.name for p in (out / "urdf").iterdir()) == [urdf_name(1), urdf_name(3)]
    point = sweep_points(load_spec(spec_path))[3]
    assert (out / "urdf" / urdf_name(3)).read_text() == render_robot_urdf(
        config_from_dict(point.data))
    assert (out / "spec.yaml").read_bytes() == spec_path.read_bytes()
    for name in ("feasibility", "peak_tau2", "min_clearance"):
        assert (out / "plots" / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    atlas = (out / "atlas.md").read_text()
    assert "pipe.diameter ∈ [0.8, 1] m, pipe.distance = 3 m" in atlas
    assert "- pipe.diameter = 0.8 m: pipe.distance = 3 (1 of 2 points feasible)" in atlas
    assert "| planner | 2 |" in atlas
    best_08 = f"{rows[1]['peak_effort_q2']:.4g}"
    assert f"| 0.8 | 1 | 3 | {best_08} | " in atlas
    # The models are built once per worker: one robot (only the pipe moves), so at most
    # one build per worker for the four points (the model is loaded before the plan),
    # and for each of the two feasible points the arm with its chosen motors mounted
    # (motors.include_masses), at most one build each.
    cache = outcome.info["cache"]
    assert sum(c["misses"] for c in cache.values()) <= 4
    assert sum(c["hits"] + c["misses"] for c in cache.values()) == 6


def test_same_table_with_one_worker(two_workers, tmp_path):
    spec_path, outcome = two_workers
    alone = run_sweep(spec_path, tmp_path / "one", workers=1, quiet=True)
    assert without_time(alone.rows) == without_time(outcome.rows)
    assert not any(r["seconds"] is None for r in alone.rows)


def test_rows_equal_single_point_runs(two_workers):
    spec_path, outcome = two_workers
    spec = load_spec(spec_path)
    points = sweep_points(spec)
    rng = np.random.default_rng(15)
    for index in rng.choice([1, 3], size=1, replace=False).tolist() + [0]:
        p = points[index]
        task = PointTask(p.index, p.digest, input_cells(spec, p.values), p.data, spec.name)
        row, _ = run_point(task, ModelCache())
        assert without_time([row]) == without_time([outcome.rows[index]])


def test_resume_runs_only_the_missing_points(two_workers, tmp_path):
    spec_path, outcome = two_workers
    folder = tmp_path / "resumed"
    shutil.copytree(outcome.out_dir, folder)
    again = run_sweep(spec_path, folder, resume=True, quiet=True)  # nothing left: no cluster
    assert (again.ran, again.resumed, again.info["workers"]) == (0, 4, 0)
    assert again.rows == outcome.rows
    import pyarrow as pa

    table = pq.read_table(folder / TABLE_PARQUET)
    kept = table.filter(pa.compute.not_equal(table["index"], 3))
    pq.write_table(kept, folder / TABLE_PARQUET)
    urdf_1 = folder / "urdf" / urdf_name(1)
    text_1 = urdf_1.read_text()
    urdf_1.unlink()  # a resumed feasible point's URDF is rendered again
    resumed = run_sweep(spec_path, folder, workers=1, resume=True, urdf=True, quiet=True)
    assert (resumed.ran, resumed.resumed) == (1, 3)
    assert without_time(resumed.rows) == without_time(outcome.rows)
    assert resumed.rows[:3] == outcome.rows[:3]  # kept as they were, time included
    assert urdf_1.read_text() == text_1
    # Without --resume, a folder holding a sweep is refused, and nothing is touched.
    with pytest.raises(OutputPathError, match="--resume"):
        run_sweep(spec_path, folder, workers=1, quiet=True)


def test_cli_sweep_errors_are_one_line(tmp_path, capsys):
    spec_path = write_spec(tmp_path)
    assert main(["sweep", str(spec_path), "-o", str(tmp_path / "o"), "--design"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not per sweep point" in err
    bad = write_spec(tmp_path, {"pipe.diameter": [1.0, -1.0]}, name="bad.yaml")
    assert main(["sweep", str(bad), "-o", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "axes.pipe.diameter[1]: invalid value -1.0" in err
    assert main(["sweep", str(spec_path), "-o", str(tmp_path / "o"), "--workers", "2",
                 "--scheduler", "tcp://127.0.0.1:1"]) == 2
    assert "--workers" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()  # nothing written


def test_every_name_a_sweep_writes_may_be_replaced_in_an_output_folder():
    """An existing folder is replaced only when it holds nothing but PIPEWELD_OUTPUTS."""
    import fnmatch

    from pipeweld.outputs.location import PIPEWELD_OUTPUTS
    from pipeweld.sweep.sweep_job import SWEEP_OUTPUTS

    assert len(set(SWEEP_OUTPUTS)) == len(SWEEP_OUTPUTS)
    for name in SWEEP_OUTPUTS:
        assert any(fnmatch.fnmatchcase(name, p) for p in PIPEWELD_OUTPUTS), name
