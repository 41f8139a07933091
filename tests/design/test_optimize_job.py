"""design/optimize_job: the search's files, and the design folder's manifest with them."""

from __future__ import annotations

import dataclasses
import io
from types import SimpleNamespace

import pyarrow.parquet as pq
import pytest

from pipeweld.config.loading import load_config
from pipeweld.design.design_job import DESIGN_OUTPUTS, DesignFolder, SearchFiles
from pipeweld.design.history import history_csv
from pipeweld.design.optimize_job import choose, progress_line, search_files
from pipeweld.design.pareto import pareto_csv, pareto_front
from pipeweld.exceptions import ConfigError
from tests.design.optimize_support import priced_candidate
from tests.design.refusal_support import refused
from tests.design.test_history import RESULTS


def test_search_files_are_the_history_twice_and_the_convergence_plot():
    files = search_files(RESULTS)
    assert files.history_csv == history_csv(RESULTS)
    table = pq.read_table(io.BytesIO(files.history_parquet))
    assert table.column("trial").to_pylist() == [r.number for r in RESULTS]
    assert table.column("moving_mass").to_pylist() == [r.moving_mass for r in RESULTS]
    assert files.convergence_png[:8] == b"\x89PNG\r\n\x1a\n"
    # trial 2 works and has a price: the front is written, whatever the objective
    assert files.pareto_csv == pareto_csv(pareto_front(RESULTS))
    assert files.pareto_csv.splitlines()[1].startswith("2,11.0,1234.5,1,1.25,motor_factor,")
    assert files.pareto_png is not None and files.pareto_png[:4] == b"\x89PNG"


def test_without_a_priced_working_candidate_no_front_is_written():
    unpriced = [dataclasses.replace(r, price=None) for r in RESULTS]
    files = search_files(unpriced)
    assert files.pareto_csv is None and files.pareto_png is None


def test_pareto_returns_the_front_member_with_the_largest_least_margin():
    results = [priced_candidate(0, 5.0, 900.0, 1.1), priced_candidate(1, 6.0, 700.0, 1.8),
               priced_candidate(2, 7.0, 800.0, 3.0),  # dominated by 1: not on the front
               priced_candidate(3, 8.0, 500.0, 1.4)]
    assert choose(results, "pareto").number == 1
    assert choose(results, "mass").number == 0 == choose(results, "price").number
    unpriced = [dataclasses.replace(r, price=None) for r in results]
    assert choose(unpriced, "pareto").number == 0  # no front: the lightest


@pytest.mark.slow
def test_an_optimize_run_writes_the_search_files_where_a_rerun_may_replace_them(tmp_path):
    """One candidate, screened out (the pipe on the plinth): the folder, end to end."""
    import csv
    import fnmatch

    from pipeweld.cli import main
    from pipeweld.outputs.location import PIPEWELD_OUTPUTS, check_output_dir

    out = tmp_path / "o"
    status = main(["design", "--optimize", "--quiet", "--workers", "1", "--set",
                   "design.trials=1", "--set", "design.batch=1", "--set",
                   "design.distance_range=[0.05, 0.1]", "-o", str(out)])
    assert status == 1  # nothing works
    names = sorted(str(p.relative_to(out)) for p in out.rglob("*") if p.is_file())
    assert names == ["design.json", "design_report.md", "history.csv", "history.parquet",
                     "plots/best_arm.png", "plots/convergence.png"]
    assert all(any(fnmatch.fnmatchcase(n.split("/")[0], pat) for pat in PIPEWELD_OUTPUTS)
               for n in names)
    assert check_output_dir(out, "-o") == out  # only pipeweld's names: a rerun replaces it
    rows = list(csv.DictReader((out / "history.csv").open()))
    table = pq.read_table(out / "history.parquet").to_pylist()
    assert len(rows) == len(table) == 1 and table[0]["verdict"] == rows[0]["verdict"]
    assert table[0]["moving_mass"] is None and rows[0]["moving_mass"] == ""
    assert (out / "plots" / "convergence.png").read_bytes()[:4] == b"\x89PNG"
    assert "history.parquet" in (out / "design_report.md").read_text()


def _names(feasible: bool, search: SearchFiles | None) -> list[str]:
    folder = DesignFolder({}, SimpleNamespace(feasible=feasible), None, [], search)
    return DESIGN_OUTPUTS.names(folder)


def test_the_manifest_lists_the_search_files_only_after_a_search():
    search = SearchFiles("trial\n", b"PAR1", b"\x89PNG")
    searched = ["history.csv", "history.parquet", "plots/convergence.png"]
    assert _names(False, search) == ["design_report.md", "design.json", *searched]
    assert _names(False, None) == ["design_report.md", "design.json"]
    assert _names(True, search)[-3:] == searched
    folder = DesignFolder({}, SimpleNamespace(feasible=False), None, [], search)
    files = {k: v for e in DESIGN_OUTPUTS.entries if e.name in searched
             for k, v in e.files(folder).items()}
    assert files == {"history.csv": "trial\n", "history.parquet": b"PAR1",
                     "plots/convergence.png": b"\x89PNG"}
    fronted = SearchFiles("trial\n", b"PAR1", b"\x89PNG", "trial,mass_kg\n", b"\x89PNG2")
    assert _names(False, fronted) == ["design_report.md", "design.json", *searched,
                                      "pareto.csv", "plots/pareto.png"]
    folder = DesignFolder({}, SimpleNamespace(feasible=False), None, [], fronted)
    files = {k: v for e in DESIGN_OUTPUTS.entries if e.name.endswith(("pareto.csv", ".png"))
             for k, v in e.files(folder).items()}
    assert files["pareto.csv"] == "trial,mass_kg\n" and files["plots/pareto.png"] == b"\x89PNG2"


@pytest.mark.parametrize("value", ["cheapest", "Pareto"])
def test_a_bad_objective_is_exit_2_naming_design_objective(tmp_path, capsys, value):
    line = refused(tmp_path, capsys, f"design.objective={value}")
    assert "design.objective" in line and "pareto" in line, line
    with pytest.raises(ConfigError) as info:
        load_config(None, {"design.objective": value})
    assert info.value.field == "design.objective"
    assert load_config(None, {"design.objective": "pareto"}).design.objective == "pareto"


def test_pareto_without_optimize_is_exit_2_naming_design_objective(tmp_path, capsys):
    line = refused(tmp_path, capsys, "design.objective=pareto", optimize=False)
    assert "design.objective" in line and "--optimize" in line, line


@pytest.mark.parametrize(("setting", "field"), [
    ('robot.actuators=["NEMA34-9.0Nm-CL", "NEMA99-1Nm", "", "", "", ""]', "robot.actuators[1]"),
    ('robot.actuators=["", "NEMA23-1.26Nm+CSG-99-100", "", "", "", ""]', "robot.actuators[1]"),
    ('robot.profiles=["pmma_bar_20x3", "pmma_bar_nope", "pmma_bar_20x3", "pmma_bar_20x3", '
     '"pmma_bar_20x3"]', "robot.profiles[1]"),
])
def test_an_unknown_part_is_exit_2_naming_its_slot(tmp_path, capsys, setting, field):
    line = refused(tmp_path, capsys, setting)
    assert field in line, line


def test_the_checkpoint_holds_every_result_so_far_and_reads_back(tmp_path):
    from pipeweld.design.history import read_history
    from pipeweld.design.optimize_job import _recorder, checkpoint_path

    path = checkpoint_path(tmp_path / "run")
    assert path == tmp_path / "run.history.partial.csv"  # beside the folder, not in it
    seen = []
    record = _recorder(seen.append, path)
    for k, r in enumerate(RESULTS):
        record(r)
        assert path.read_text() == history_csv(RESULTS[:k + 1])  # the whole history so far
    assert seen == list(RESULTS)
    back = read_history(path)
    assert [r.variables for r in back] == [r.variables for r in RESULTS]
    assert [r.verdict for r in back] == [r.verdict for r in RESULTS]
    assert _recorder(seen.append, None) == seen.append  # no checkpoint: the report alone


@pytest.mark.slow
def test_an_interrupted_search_resumes_from_its_checkpoint(tmp_path, monkeypatch):
    """Two one-candidate batches; the run dies in the second: --resume replays the first."""
    import pipeweld.design.optimize_job as job
    from pipeweld.cli import main

    out = tmp_path / "o"
    args = ["design", "--optimize", "--quiet", "--workers", "1", "--set", "design.trials=2",
            "--set", "design.batch=1", "--set", "design.distance_range=[0.05, 0.1]", "-o",
            str(out)]
    real = job.evaluate_candidate
    calls = []

    def dies_second(task):
        calls.append(task.number)
        if task.number == 1:
            raise KeyboardInterrupt
        return real(task)

    monkeypatch.setattr(job, "evaluate_candidate", dies_second)
    monkeypatch.setattr(job, "map_in_order", lambda client, fn, tasks, key: [fn(t) for t in tasks])
    assert main(args) == 130  # interrupted, as by Ctrl-C
    partial = job.checkpoint_path(out)
    assert not out.exists() and partial.read_text().count("\n") == 2  # header and trial 0
    calls.clear()

    def counted(task):
        calls.append(task.number)
        return real(task)

    monkeypatch.setattr(job, "evaluate_candidate", counted)
    assert main([*args, "--resume"]) == 1  # nothing works (the pipe on the plinth)
    assert calls == [1]  # trial 0 replayed from the checkpoint, not evaluated again
    assert not partial.exists()  # the folder has the whole history now
    assert (out / "history.csv").read_text().count("\n") == 3


def test_the_progress_line_counts_leads_and_estimates_the_time_left():
    works = [r for r in RESULTS if r.feasible and r.moving_mass is not None]
    r, best = RESULTS[0], min(works, key=lambda c: (c.moving_mass, c.number))
    line = progress_line(r, 5, 20, best, 12.5)
    assert f"candidate 5/20 ({r.seconds:.2f} s): {r.verdict}" in line
    assert "[" + "#" * 5 + " " * 15 + "]" in line  # a quarter of the bar
    assert f"best {best.moving_mass:.2f} kg (candidate {best.number + 1})" in line
    assert line.endswith("; about 38 s left")  # 12.5 s / 5 x 15 left = 37.5 s
    assert "no working design yet" in progress_line(r, 1, 1, None, 1.0)
    assert progress_line(r, 20, 20, best, 60.0).endswith("about 0 s left")
