import math

import numpy as np
import pytest
import yaml

from pipeweld.config.loading import load_config
from pipeweld.exceptions import ConfigError
from pipeweld.export.controller_export import (
    CONTROLLER_COLUMNS,
    EXPORT_NOTES,
    controller_export,
    controller_table,
)
from pipeweld.motion.trajectory import joint_trajectory
from pipeweld.outputs.text_formats import csv_text, read_csv_columns
from pipeweld.robot.description import JOINT_NAMES
from pipeweld.weld.weld_job import run_weld
from pipeweld.weld.weld_outputs import write_weld_outputs
from tests.export.export_support import fast_weld
from tests.weld_support import StandInPath, StandInWeldPath


def test_export_files_and_the_csv_at_the_controller_rate(paper_cfg, paper_robot, tmp_path):
    cfg, motion = fast_weld(paper_cfg)
    cfg = cfg.replace(**{"export.rate": 100.0, "export.waypoint_step": 0.5})
    export = controller_export(motion, paper_robot.model, cfg)
    assert sorted(export.files) == sorted(EXPORT_NOTES)  # every file has its note
    assert export.files["ros/joint_states.csv"] == csv_text(*controller_table(export.samples))
    (tmp_path / "s.csv").write_text(export.files["ros/joint_states.csv"])
    table = read_csv_columns(tmp_path / "s.csv")
    assert tuple(table) == CONTROLLER_COLUMNS
    assert table["t"].size == math.floor(motion.duration * 100.0) + 2
    ref = joint_trajectory(motion.joint_path, motion.law, table["t"])
    got = np.column_stack([table[f"q{i}"] for i in range(1, 7)])
    np.testing.assert_array_equal(got, ref.q)  # repr round-trips every float
    msg = yaml.safe_load(export.files["ros/joint_trajectory.yaml"])
    assert len(msg["points"]) == math.floor(motion.duration * 2.0) + 2
    assert msg["joint_names"] == list(JOINT_NAMES)


def test_too_many_samples_are_refused_before_the_planner_runs():
    cfg = load_config(None, {"export.rate": 10000.0})  # 636 s x 10 kHz = 6.4e6 samples
    with pytest.raises(ConfigError) as info:
        run_weld(cfg, plan=lambda c: pytest.fail("planned"), export=True)
    assert info.value.field == "export.rate" and "weld.max_samples" in str(info.value)
    run_weld(cfg.replace(**{"weld.travel_speed": 0.05, "verify.enabled": False}),
             plan=lambda c: StandInWeldPath(StandInPath(c)))  # not exporting: not refused


def test_too_many_cycle_samples_are_refused_before_the_planner_runs():
    from pipeweld.cycle.cycle_job import run_cycle

    cfg = load_config(None, {"export.rate": 10000.0})  # the cycle is longer than the weld
    with pytest.raises(ConfigError) as info:
        run_cycle(cfg, plan=lambda c: pytest.fail("planned"), export_workers=0)
    assert info.value.field == "export.rate"


def test_the_weld_job_asked_to_export_writes_the_ros_folder_and_lists_it(tmp_path):
    cfg = load_config(None, {"weld.travel_speed": 0.05, "weld.ramp_time": 3.0,
                             "verify.enabled": False})
    result = run_weld(cfg, plan=lambda c: StandInWeldPath(StandInPath(c)), export=True)
    out = write_weld_outputs(result, tmp_path / "job")
    written = sorted(str(p.relative_to(out)) for p in (out / "ros").rglob("*") if p.is_file())
    assert written == sorted(EXPORT_NOTES)
    report = (out / "report.md").read_text()
    for name, note in EXPORT_NOTES.items():
        assert f"- `{name}`: {note}" in report
    states = read_csv_columns(out / "ros" / "joint_states.csv")
    assert states["t"].size == math.floor(result.time_law.duration * 250.0) + 2
    every_25th = states["q3"][::25]  # the 250 Hz ticks on weld.dt = 0.1 s
    np.testing.assert_allclose(every_25th, result.trajectory.q[: every_25th.size, 2],
                               rtol=0, atol=1e-12)
