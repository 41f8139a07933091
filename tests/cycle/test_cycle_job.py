"""The cycle job (pipeweld.cycle.cycle_job) and ``pipeweld cycle``: the outputs, the bag
read back with rosbags' reader, the verification, exit statuses."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from pipeweld.cli import main
from pipeweld.config.loading import load_config
from pipeweld.cycle.cycle_job import cycle_files, run_cycle
from pipeweld.cycle.cycle_report import CycleSummary
from pipeweld.robot.description import JOINT_NAMES
from pipeweld.weld.output_folder import write_output_folder
from tests.cycle.conftest import reduced_config
from tests.procedure_support import EXAMPLE_PATH
from tests.typed_keys_support import mismatches

FAST = {"weld.travel_speed": 0.05, "weld.ramp_time": 3.0}  # a 64 s weld


@pytest.fixture(scope="module")
def fast_cycle(paper_plan, tmp_path_factory):
    cfg = load_config(None, FAST)
    result = run_cycle(cfg, plan=lambda _: paper_plan, animation=True, plot_format="png")
    out = write_output_folder(cycle_files(result), tmp_path_factory.mktemp("cycle") / "job")
    return result, out


def _read_csv(path):
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    phase = [r[1] for r in rows]
    values = np.array([[float(v) for i, v in enumerate(r) if i != 1] for r in rows])
    return header, phase, values


def test_trajectory_csv_has_the_phase_of_each_row_and_the_analytic_states(fast_cycle):
    result, out = fast_cycle
    header, phase, values = _read_csv(out / "trajectory.csv")
    assert header[:3] == ["t", "phase", "q1"] and header[-1] == "tau6"
    t = values[:, 0]
    assert (np.diff(t) > 0).all()  # a join is one row, the later phase's
    plan = result.plan
    assert list(dict.fromkeys(phase)) == list(plan.names)  # each phase once, in order
    want = [plan.names[k] for k in plan.phase_index(t)]
    assert phase == want
    s = plan.states(t)
    np.testing.assert_array_equal(values[:, 1:7], s.q)  # full precision round trip
    np.testing.assert_array_equal(values[:, 7:13], s.dq)
    assert t[-1] == plan.duration


def test_the_summary_has_the_cycle_time_and_the_peaks_by_phase(fast_cycle, paper_robot):
    import pinocchio as pin

    result, out = fast_cycle
    s = result.summary
    durations = [p["duration"] for p in s["phases"].values()]
    assert s["cycle_time"] == pytest.approx(sum(durations), rel=1e-12)
    assert s["feasible"] and s["collision_3d"]["ok"]
    _, phase, values = _read_csv(out / "trajectory.csv")
    tau = values[:, 19:25]
    for name, p in s["phases"].items():
        at = np.array(phase) == name
        np.testing.assert_allclose(p["peak_effort"], np.abs(tau[at]).max(axis=0), rtol=1e-15)
    # At rest (the park dwell) the effort is gravity alone: Pinocchio's own gravity vector.
    model = paper_robot.model
    g = pin.computeGeneralizedGravity(model, model.createData(), values[0, 1:7])
    np.testing.assert_allclose(tau[0], g, rtol=1e-9, atol=1e-9)
    report = (out / "report.md").read_text()
    for text in ("## Cycle time by phase", "## Peak efforts by phase", "| unwind |",
                 "Motor sizing", "over the whole cycle"):
        assert text in report
    assert (out / "plots" / "phase_timeline.png").read_bytes()[:4] == b"\x89PNG"
    assert (out / "animation.html").stat().st_size > 10_000


def test_the_bag_read_back_is_the_cycle(fast_cycle):
    from rosbags.rosbag2 import Reader

    from pipeweld.export.ros_bag import JOINT_STATES_TOPIC, TRAJECTORY_TOPIC, typestore

    result, out = fast_cycle
    store, topics = typestore(), {}
    with Reader(out / "ros" / "bag") as reader:
        for connection, stamp, raw in reader.messages():
            msg = store.deserialize_cdr(raw, connection.msgtype)
            topics.setdefault(connection.topic, []).append((stamp, msg))
    plan, rate = result.plan, result.cfg.export.rate
    states = topics[JOINT_STATES_TOPIC]
    assert len(states) == math.floor(plan.duration * rate) + 2  # the ticks and the end
    t = np.array([m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec for _, m in states])
    assert all(list(m.name) == list(JOINT_NAMES) for _, m in states[:: 1000])
    exact = plan.states(t)
    np.testing.assert_allclose(np.array([m.position for _, m in states]), exact.q, rtol=0,
                               atol=1e-9)  # the stamps are whole nanoseconds
    np.testing.assert_allclose(np.array([m.velocity for _, m in states]), exact.dq, rtol=0,
                               atol=1e-6)
    (_, traj), = topics[TRAJECTORY_TOPIC]
    assert list(traj.joint_names) == list(JOINT_NAMES)
    tp = np.array([p.time_from_start.sec + 1e-9 * p.time_from_start.nanosec for p in traj.points])
    np.testing.assert_allclose(np.array([p.positions for p in traj.points]), plan.states(tp).q,
                               rtol=0, atol=1e-9)
    assert tp[-1] == pytest.approx(plan.duration, abs=1e-9)
    csv = (out / "ros" / "joint_states.csv").read_text().splitlines()
    assert len(csv) == len(states) + 1


def test_the_simulated_cycle_stays_on_the_seam_while_welding(fast_cycle):
    v = fast_cycle[0].summary["verification"]
    assert v["completed"] and v["on_seam"] and v["weld_standoff_error"] <= 1e-4
    assert set(v["phases"]) == set(fast_cycle[0].plan.names)
    for name, p in v["phases"].items():
        assert p["min_pipe_clearance"] >= 0.05 - 1e-4, name  # the margin, as simulated
        assert p["tip_tracking_error"] < 1e-3, name


def test_cli_cycle_with_a_colliding_park_exits_1_naming_the_phase(tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["cycle", "--set", "cycle.park=[3.45, 1.82, -2.31, 0.04, 0.23, 2.15]",
                 "--set", "verify.enabled=false", "-o", str(out), "--quiet"])
    err = capsys.readouterr().err
    assert code == 1 and "cycle phase 'approach'" in err and "q = [" in err
    assert not out.exists()


@pytest.mark.parametrize(("setting", "field"), [
    ("cycle.lift=0", "cycle.lift"),
    ("cycle.velocity_limits=[0.05, 0.5, 0.5]", "cycle.velocity_limits"),
    ("cycle.effort_limits=[5000, 2000, 2000, 2000, 2000, 1e6]", "cycle.effort_limits[5]"),
])
def test_cli_cycle_bad_input_exits_2_with_one_line(tmp_path, capsys, setting, field):
    code = main(["cycle", "--set", setting, "-o", str(tmp_path / "o"), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2 and field in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_summary_json_has_the_keys_and_types_cycle_summary_names(fast_cycle):
    _, out = fast_cycle
    written = json.loads((out / "summary.json").read_text())
    assert written["verification"] is not None and "provenance" in written
    assert mismatches(CycleSummary, written) == []
    broken = {**written, "phases": {**written["phases"], "weld": {"start": 0.0}}}
    assert mismatches(CycleSummary, broken)[0] == "$.phases.weld.clearance: missing"


def test_a_procedure_cycle_writes_pass_sector_columns_and_the_time_split(tmp_path):
    cfg = reduced_config(**{"verify.enabled": False})
    result = run_cycle(cfg, animation=False, plot_format=None, export_workers=0)
    out = write_output_folder(cycle_files(result), tmp_path / "job")
    header, phase, values = _read_csv(out / "trajectory.csv")
    assert header[-2:] == ["pass", "sector"]
    passes, sectors = values[:, -2], values[:, -1]
    assert np.array_equal(passes, np.round(passes)) and np.array_equal(sectors, np.round(sectors))
    weld = np.array(phase) == "weld"
    assert (passes[~weld] == 0).all() and (sectors[~weld] == 0).all()
    assert set(passes[weld]) == {1.0, 2.0} and set(sectors[weld]) == {1.0, 2.0}
    s = json.loads((out / "summary.json").read_text())
    assert s["feasible"]
    assert math.isclose(sum(s["time_split"].values()), s["cycle_time"], rel_tol=1e-12)
    assert math.isclose(sum(s["pass_times"].values()), s["weld_time"], rel_tol=1e-12)
    assert len(s["phases"]) == len(result.plan.phases)  # one key per phase, arcs named
    # each pass's arc-on time from trajectory.csv's own rows: one weld.dt per row
    t = values[:, 0]
    for number, arc_on in s["pass_times"].items():
        rows = t[weld & (passes == float(number))]
        assert abs(rows[-1] - rows[0] - arc_on) <= cfg.weld.dt
    report = (out / "report.md").read_text()
    assert "## Cycle time split" in report and "pass 2 cap: interpass" in report


def test_cli_cycle_takes_a_procedure_and_checks_its_settings_before_planning(tmp_path, capsys):
    code = main(["cycle", "--config", str(EXAMPLE_PATH), "-o", str(tmp_path / "x"), "--quiet",
                 "--set", "cycle.park_lift=0.01"])  # below cycle.lift: refused before planning
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "cycle.park_lift" in err and "procedure" not in err
    assert not (tmp_path / "x").exists()
