"""The procedure job: its folder, its verdict and the CLI's exit statuses."""

from __future__ import annotations

import csv

import pytest

from pipeweld.cli import main
from pipeweld.procedure.groove import total_area
from pipeweld.weld.procedure_job import PROCEDURE_OUTPUTS, run_procedure, timeline_segments
from tests.procedure_support import EXAMPLE_PATH, example_config


@pytest.fixture(scope="module")
def result():
    return run_procedure(example_config())


def test_the_folder_holds_the_report_the_table_and_three_figures(result):
    files = PROCEDURE_OUTPUTS.files(result)
    assert set(files) == {"report.md", "procedure.csv", "plots/heat_input.png",
                          "plots/groove.png", "plots/timeline.png"}
    for name in ("plots/heat_input.png", "plots/groove.png", "plots/timeline.png"):
        assert files[name][:8] == b"\x89PNG\r\n\x1a\n"
    report = files["report.md"]
    assert "feasible: true" in report and "EN 1011-1" in report and "QW-409.1" in report
    for name, _ in PROCEDURE_OUTPUTS.listed(result):
        assert f"`{name}`" in report


def test_totals_add_up(result):
    s = result.summary
    assert s.arc_time == pytest.approx(sum(t.law.duration for t in s.timings), rel=1e-12)
    assert s.cycle_time == pytest.approx(s.arc_time + 4 * 120.0, rel=1e-12)
    assert sum(p.wire_mass for p in s.passes) == pytest.approx(
        sum(r.wire_mass for r in s.rows), rel=1e-12)
    assert [p.radius for p in s.passes] == sorted({p.radius for p in s.passes})  # rising
    # the configured beads fill the groove (the example: 104 %), five passes as needed
    deposited = sum(p.bead_area for p in s.passes)
    assert 1.0 <= deposited / total_area(s.procedure.joint) <= 1.1
    segments = timeline_segments(s)
    assert segments[-1].t_end == pytest.approx(s.cycle_time, rel=1e-12)
    assert sum(seg.kind == "wait" for seg in segments) == 4


def test_cli_writes_the_folder_and_exits_0(tmp_path, capsys):
    out = tmp_path / "wps"
    assert main(["procedure", "--config", str(EXAMPLE_PATH), "-o", str(out), "--quiet"]) == 0
    with open(out / "procedure.csv", newline="") as fh:
        assert len(list(csv.DictReader(fh))) == 30


def test_cli_exits_1_naming_a_sector_outside_the_qualified_range(tmp_path, capsys):
    out = tmp_path / "wps"
    code = main(["procedure", "--config", str(EXAMPLE_PATH), "-o", str(out), "--quiet",
                 "--set", "procedure.travel_speed_range=[0.0045, 0.010]"])
    assert code == 1
    err = capsys.readouterr().err
    assert "travel speed" in err and "outside the qualified" in err
    assert "feasible: false" in (out / "report.md").read_text()


@pytest.mark.parametrize("command", ["plan", "cycle", "design"])
def test_other_commands_refuse_a_procedure_with_exit_2(tmp_path, capsys, command):
    code = main([command, "--config", str(EXAMPLE_PATH), "-o", str(tmp_path / "x"), "--quiet"])
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "procedure" in err and "pipeweld procedure" in err
    assert not (tmp_path / "x").exists()


def test_a_groove_the_beads_cannot_fill_is_exit_2(tmp_path, capsys):
    code = main(["procedure", "--config", str(EXAMPLE_PATH), "-o", str(tmp_path / "x"),
                 "--set", "procedure.joint.wall_thickness=0.02"])
    assert code == 2
    assert "procedure.passes" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
