"""Tests of the weld job (pipeweld.weld.weld_job): CLI bad input, the output folder and its files,
the paper's weld with the real planner, progress, atomic writing.

Most output tests use the exact analytic stand-in path of tests.weld_support, so
they do not depend on the planner; the paper-job tests run the real one.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from pipeweld.config.job_config import Config
from pipeweld.config.loading import load_config
from pipeweld.geometry.kinematics import forward_kinematics, task_jacobian
from pipeweld.motion.trajectory import TRAJECTORY_COLUMNS, joint_trajectory
from pipeweld.outputs.text_formats import json_text
from pipeweld.reports.summary_types import WeldSummary
from pipeweld.reports.weld_report import JOINT_STATISTICS
from pipeweld.weld.weld_job import run_weld
from pipeweld.weld.weld_outputs import write_weld_outputs
from tests.typed_keys_support import mismatches
from tests.weld_support import StandInPath, StandInWeldPath
from tests.weld_support import normal as _n
from tests.weld_support import unit as _u


@pytest.fixture(scope="module")
def fast_cfg() -> Config:
    return load_config(None, {"weld.travel_speed": 0.05, "weld.ramp_time": 3.0})


# --------------------------------------------------------------------------- CLI bad input
@pytest.mark.parametrize(
    ("argv", "field"),
    [
        (["--set", "weld.travel_speed=0"], "weld.travel_speed"),
        (["--set", "weld.travel_speed=-0.01"], "weld.travel_speed"),
        (["--speed-mm-min", "0"], "--speed-mm-min"),
        (["--set", "weld.standoff=-0.001"], "weld.standoff"),
        (["--set", "weld.ramp_time=700"], "weld.ramp_time"),
        (["--set", "weld.travel_speed=0.1", "--set", "weld.ramp_time=40"], "weld.ramp_time"),
        (["--set", "weld.dt=0"], "weld.dt"),
        (["--set", "weld.dt=-0.1"], "weld.dt"),
        (["--set", "weld.bogus=1"], "weld.bogus"),
        (["--set", "nosuch.key=1"], "nosuch"),
    ],
)
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, capsys, argv, field):
    from pipeweld.cli import main

    out = tmp_path / "job"
    assert main(["weld", *argv, "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("pipeweld weld: error: ")
    assert field in err
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []


def test_bad_input_leaves_an_existing_folder_unchanged(tmp_path, capsys):
    from pipeweld.cli import main

    out = tmp_path / "job"
    out.mkdir()
    (out / "summary.json").write_text("previous run")
    assert main(["weld", "--set", "weld.ramp_time=1000", "-o", str(out)]) == 2
    assert "weld.ramp_time" in capsys.readouterr().err
    assert [p.name for p in out.iterdir()] == ["summary.json"]
    assert (out / "summary.json").read_text() == "previous run"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["job"]


def test_output_path_that_is_a_file_is_refused(tmp_path, capsys):
    from pipeweld.cli import main

    target = tmp_path / "file"
    target.write_text("x")
    assert main(["weld", "-o", str(target)]) == 2
    assert "is not a folder" in capsys.readouterr().err
    assert target.read_text() == "x"


SUMMARY_KEYS = (
    "feasible", "pipe_diameter", "pipe_centre", "travel_speed", "standoff", "duration",
    "samples", "min_clearance", "max_tip_error", "max_tool_angle_error", "timings",
)  # fmt: skip


@pytest.fixture(scope="module")
def stand_in_job(fast_cfg, tmp_path_factory):
    result = run_weld(fast_cfg, plan=lambda cfg: StandInWeldPath(StandInPath(cfg)))
    out = write_weld_outputs(result, tmp_path_factory.mktemp("weld") / "nested" / "job")
    return result, out


def test_trajectory_csv_header_and_full_precision_round_trip(stand_in_job):
    from pipeweld.outputs.text_formats import read_csv_columns

    result, out = stand_in_job
    tr = result.trajectory
    header = (out / "trajectory.csv").read_text().splitlines()[0].split(",")
    assert header == list(TRAJECTORY_COLUMNS)
    cols = read_csv_columns(out / "trajectory.csv")
    assert len(cols["t"]) == len(tr.t) == result.summary["samples"]
    np.testing.assert_array_equal(cols["t"], tr.t)
    np.testing.assert_array_equal(cols["phi"], tr.phi)
    np.testing.assert_array_equal(cols["tip_x"], tr.tip_position_in_world[:, 0])
    np.testing.assert_array_equal(cols["tool_angle"], tr.tool_angle)
    for i in range(6):
        np.testing.assert_array_equal(cols[f"q{i + 1}"], tr.q[:, i])
        np.testing.assert_array_equal(cols[f"dq{i + 1}"], tr.dq[:, i])
        np.testing.assert_array_equal(cols[f"ddq{i + 1}"], tr.ddq[:, i])
        np.testing.assert_array_equal(cols[f"tau{i + 1}"], tr.dynamics.effort[:, i])
        np.testing.assert_array_equal(cols[f"fx{i + 1}"], tr.dynamics.force_in_world[:, i, 0])
        np.testing.assert_array_equal(cols[f"fz{i + 1}"], tr.dynamics.force_in_world[:, i, 2])
    np.testing.assert_array_equal(cols["clearance"], tr.clearance)


def test_csv_is_consistent_with_the_model(stand_in_job, fast_cfg):
    """Recompute from the CSV alone: FK tip on the seam, RNEA efforts, static joint-1 force."""
    import pinocchio as pin

    from pipeweld.outputs.text_formats import read_csv_columns
    from pipeweld.robot.model import build_model

    result, out = stand_in_job
    cols = read_csv_columns(out / "trajectory.csv")
    q = np.column_stack([cols[f"q{i}"] for i in range(1, 7)])
    dq = np.column_stack([cols[f"dq{i}"] for i in range(1, 7)])
    ddq = np.column_stack([cols[f"ddq{i}"] for i in range(1, 7)])
    tau = np.column_stack([cols[f"tau{i}"] for i in range(1, 7)])
    pose = forward_kinematics(q, fast_cfg.robot.lengths)
    centre = np.array([fast_cfg.pipe.distance, fast_cfg.pipe.centre_height])
    target = centre + fast_cfg.seam_radius * _u(cols["phi"])
    np.testing.assert_allclose(pose.tip_position_in_world, target, atol=1e-9)
    np.testing.assert_allclose(np.column_stack([cols["tip_x"], cols["tip_z"]]), target, atol=1e-9)
    np.testing.assert_allclose(cols["tool_angle"], cols["phi"] + np.pi, atol=1e-9)
    model = build_model((out / "robot.urdf").read_text())
    data = model.createData()
    rng = np.random.default_rng(3)
    for k in rng.choice(len(q), 25, replace=False):
        expected = pin.rnea(model, data, q[k], dq[k], ddq[k])
        np.testing.assert_allclose(tau[k], expected, rtol=1e-9, atol=1e-9)
    # Clearance of links 2..5 to the pipe, by dense sampling of every link (20 rows).
    u = np.linspace(0.0, 1.0, 4001)[:, None]
    for k in rng.choice(len(q), 20, replace=False):
        joints = pose.joint_positions_in_world[k]
        points = np.concatenate([joints[i] + u * (joints[i + 1] - joints[i]) for i in range(4)])
        dense = np.min(np.linalg.norm(points - centre, axis=1)) - fast_cfg.pipe.radius
        dense -= fast_cfg.robot.width / 2  # a surface distance: the link's half-width off
        assert cols["clearance"][k] == pytest.approx(dense, abs=1e-5)  # sampling: 0.75 mm
    # At rest (first and last samples) joint 1 carries the weight of the whole arm.
    weight = 9.81 * sum(model.inertias[j].mass for j in range(1, model.njoints))
    for k in (0, -1):
        assert cols["fz1"][k] == pytest.approx(weight, rel=1e-9)
        assert cols["tau1"][k] == pytest.approx(weight, rel=1e-9)
        assert cols["fx1"][k] == pytest.approx(0.0, abs=1e-9 * weight)


def test_summary_json_has_all_keys_and_matches_the_trajectory(stand_in_job, fast_cfg):
    result, out = stand_in_job
    summary = json.loads((out / "summary.json").read_text())
    for key in SUMMARY_KEYS:
        assert key in summary, key
    tr = result.trajectory
    assert summary["samples"] == len(tr.t)
    assert summary["duration"] == pytest.approx(tr.t[-1], rel=1e-15)
    assert summary["pipe_centre"] == [fast_cfg.pipe.distance, fast_cfg.pipe.centre_height]
    assert summary["travel_speed"] == 0.05 and summary["standoff"] == 0.005
    assert summary["ramp_arc_length"] == pytest.approx(0.05 * 3.0 / 2)  # V T_r / 2
    assert summary["peak_tangential_acceleration"] == pytest.approx(15 * 0.05 / (8 * 3.0))
    assert summary["max_tip_error"] < 1e-9
    assert summary["min_clearance"] == np.min(tr.clearance)
    assert summary["min_floor_clearance"] == np.min(tr.floor_clearance)
    for j in range(6):
        stats = summary[f"q{j + 1}"]
        for key in JOINT_STATISTICS:
            assert isinstance(stats[key], float), (j, key)
        effort = tr.dynamics.effort[:, j]
        assert stats["peak_abs_effort"] == np.max(np.abs(effort))
        assert stats["peak_abs_velocity"] == np.max(np.abs(tr.dq[:, j]))
        assert stats["peak_abs_acceleration"] == np.max(np.abs(tr.ddq[:, j]))
        assert stats["peak_abs_power"] == pytest.approx(np.max(np.abs(effort * tr.dq[:, j])))
        # rms lies between the mean absolute effort and the peak.
        assert np.mean(np.abs(effort)) * 0.99 <= stats["rms_effort"] <= stats["peak_abs_effort"]
    assert set(summary["timings"]) >= {"time law", "plan weld path", "dynamics"}
    assert summary["q1"]["peak_abs_velocity"] == 0.0
    assert summary["q1"]["position_limits"] == list(fast_cfg.robot.plinth_travel)
    for j in range(2, 7):
        stats = summary[f"q{j}"]
        inside = max(abs(stats["min_position"]), abs(stats["max_position"])) <= 4 * np.pi
        assert stats["within_position_limits"] is inside


def test_output_folder_contents_and_report(stand_in_job):
    result, out = stand_in_job
    names = {p.name for p in out.iterdir()}
    assert names >= {"robot.urdf", "workcell.urdf", "trajectory.csv", "summary.json",
                     "report.md", "config.yaml"}
    assert (out / "robot.urdf").read_text() == result.robot_urdf
    report = (out / "report.md").read_text()
    for heading in ("## Configuration", "## Feasibility", "## Joint peaks"):
        assert heading in report
    assert "| q6 |" in report and "minimum clearance" in report
    assert not any(p.name.startswith(".") for p in out.parent.iterdir())  # no temp folders left
    reloaded = load_config(out / "config.yaml")
    assert reloaded.to_dict() == result.cfg.to_dict()


def test_the_weld_exports_for_ros_only_when_asked(stand_in_job, fast_cfg):
    result, out = stand_in_job
    assert result.exports == {} and not (out / "ros").exists()
    assert "ros/" not in result.report and "controller export" not in result.timings
    asked = run_weld(fast_cfg, plan=lambda cfg: StandInWeldPath(StandInPath(cfg)), export=True)
    assert set(asked.exports) >= {"ros/joint_states.csv", "ros/joint_trajectory.yaml",
                                  "ros/bag/metadata.yaml", "ros/bag/bag.db3"}
    assert "ros/joint_states.csv" in asked.report
    np.testing.assert_allclose(asked.trajectory.q, result.trajectory.q, rtol=0, atol=0)


# --------------------------------------------------------------------------- the real planner
@pytest.fixture(scope="module")
def paper_job(paper_plan):
    """The paper's weld at its 300 mm/min, with the real planner (planned once per session)."""
    cfg = load_config(None, {"verify.enabled": False})
    return run_weld(cfg, plan=lambda _: paper_plan, plot_format=None)


def test_paper_weld_is_feasible_exact_and_clear(paper_job):
    cfg, s, tr = paper_job.cfg, paper_job.summary, paper_job.trajectory
    law = paper_job.time_law
    assert s["feasible"] is True
    assert s["samples"] == len(tr.t) == 6368
    assert tr.t[-1] == law.duration and s["duration"] == law.duration
    assert s["max_tip_error"] <= 1e-9 and s["max_tool_angle_error"] <= 1e-9
    assert np.max(tr.tip_error) <= 1e-9
    assert s["min_clearance"] >= cfg.planner.clearance_margin
    assert s["max_tip_speed_error"] <= 1e-9
    # independent of the code under test: distance from the pipe centre to each of the
    # segments of links 2..5 (joints 2..6 from the CSV's q by Eq. (4)), minus R and the
    # links' half-width (a surface distance)
    pts = forward_kinematics(tr.q, cfg.robot.link_lengths).joint_positions_in_world
    centre = np.array([cfg.pipe.distance, cfg.pipe.centre_height])
    a, b = pts[:, :4, :], pts[:, 1:5, :]
    u = np.clip(np.einsum("nki,nki->nk", centre - a, b - a) / np.einsum(
        "nki,nki->nk", b - a, b - a), 0.0, 1.0)
    nearest = a + u[..., None] * (b - a)
    by_hand = np.linalg.norm(nearest - centre, axis=-1).min(axis=1) - cfg.pipe.radius
    by_hand -= cfg.robot.width / 2
    np.testing.assert_allclose(tr.clearance, by_hand, atol=1e-12)
    assert s["min_clearance"] == pytest.approx(by_hand.min(), abs=1e-12)
    jp = paper_job.path.joint_path
    assert (jp.phi_start, jp.phi_end) == (pytest.approx(law.phi_start), pytest.approx(law.phi_end))
    np.testing.assert_array_equal(tr.q[:, 0], cfg.pipe.centre_height)
    np.testing.assert_array_equal(tr.dq[:, 0], 0.0)


def test_paper_weld_checks_its_motors_with_their_masses_mounted(paper_job):
    """motors.include_masses: the chosen motors mounted, the same path's dynamics again."""
    import pinocchio as pin

    from pipeweld.parts.motors import motors_by_name
    from pipeweld.robot.model import load_model

    s, tr = paper_job.summary, paper_job.trajectory
    m = s["motors_mounted"]
    chosen = [s["motors"]["joints"][f"q{k}"]["motor"] for k in range(1, 7)]
    assert m["actuators"] == [c or "" for c in chosen]
    assert m["mounted_mass"] == pytest.approx(sum(motors_by_name()[c].mass for c in chosen if c))
    # the same path on the model with the motors: the peaks, from Pinocchio directly
    cfg_with = paper_job.cfg.replace(**{"robot.actuators": m["actuators"]})
    model = load_model(cfg_with).model
    data = model.createData()
    rows = range(0, len(tr.t), 97)
    tau = np.array([pin.rnea(model, data, tr.q[i], tr.dq[i], tr.ddq[i]) for i in rows])
    for k in range(6):
        j = m["joints"][f"q{k + 1}"]
        assert j["peak_effort_without"] == pytest.approx(np.max(np.abs(tr.dynamics.effort[:, k])))
        assert j["peak_effort_with"] >= np.max(np.abs(tau[:, k])) - 1e-9
    # nothing mounted outboard of joint 6 (its own motor sits on link 5): q6 is unchanged
    q6 = m["joints"]["q6"]
    assert q6["factor_with"] == pytest.approx(q6["factor_without"], rel=1e-6)
    # where the re-sizing keeps the motor, its margin is the factor measured with the masses
    for k in range(1, 7):
        again = m["resized"]["joints"][f"q{k}"]
        if again["motor"] == m["joints"][f"q{k}"]["motor"]:
            assert again["margin"] == pytest.approx(m["joints"][f"q{k}"]["factor_with"])
    factors = {k: m["joints"][f"q{k}"]["factor_with"] for k in range(1, 7)}
    failing = [k for k, f in factors.items() if f is not None and f < 2.0]
    assert m["consistent"] is (not failing)
    for k in failing:
        assert any(msg.startswith(f"inconsistent: joint {k}'s motor fails with the masses "
                                  "mounted (factor ") for msg in m["messages"])
        assert f"| q{k} |" in paper_job.report
    assert "## Motors with their masses mounted" in paper_job.report
    # the links carry the housings too: weaker and more deflected than without them
    links, st = m["links_with"], s["structure"]
    assert links["min_von_mises_safety_factor"] < st["min_von_mises_safety_factor"]
    assert links["varying_tip_deflection"] > st["tip_normal_deflection_range_m"]
    assert links["varying_deflection_limit"] == pytest.approx(st["varying_deflection_limit_m"])
    assert "The links with the motors mounted" in paper_job.report


def test_given_actuators_are_in_the_model_from_the_start(paper_plan):
    acts = ["", "NEMA34-9.0Nm-CL+CSG-32-100", "NEMA23-3.0Nm+CSG-25-100",
            "NEMA23-1.9Nm+CSG-20-100", "NEMA23-1.26Nm+CSG-17-100", "NEMA17-0.59Nm+CSG-14-50"]
    cfg = load_config(None, {"verify.enabled": False, "robot.actuators": acts})
    result = run_weld(cfg, plan=lambda _: paper_plan, plot_format=None)
    assert result.summary["motors_mounted"] is None  # nothing to mount: they are there
    assert "housing_q2" in result.robot_urdf
    q2 = result.summary["motors"]["joints"]["q2"]
    assert (q2["gear_ratio"], q2["efficiency"]) == (100.0, 0.7)  # the CSG-32-100's


def test_paper_weld_tip_velocity_and_speed(paper_job):
    cfg, tr, law = paper_job.cfg, paper_job.trajectory, paper_job.time_law
    twist = np.einsum("nij,nj->ni", task_jacobian(tr.q, cfg.robot.lengths), tr.dq)
    commanded = cfg.seam_radius * tr.dphi[:, None] * _n(tr.phi)
    np.testing.assert_allclose(twist[:, :2], commanded, rtol=0, atol=1e-9)
    np.testing.assert_allclose(twist[:, 2], tr.dphi, rtol=0, atol=1e-9)
    cruise = (tr.t >= law.ramp_time) & (tr.t <= law.duration - law.ramp_time)
    speed = np.linalg.norm(twist[cruise, :2], axis=1)
    np.testing.assert_allclose(speed, cfg.weld.travel_speed, rtol=0, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(twist[[0, -1], :2], axis=1), 0.0, atol=1e-15)


def test_paper_weld_chain_rule_matches_central_differences(paper_job):
    law, jp, tr = paper_job.time_law, paper_job.path.joint_path, paper_job.trajectory
    rng = np.random.default_rng(11)
    h = 5e-4  # [s]; truncation h^2/6 * jerk of the ramps stays below 1e-6 of the peaks
    t = np.concatenate([rng.uniform(h, law.duration - h, 200), rng.uniform(h, law.ramp_time, 20),
                        law.duration - rng.uniform(h, law.ramp_time, 20)])
    a, p, m = (joint_trajectory(jp, law, x) for x in (t, t + h, t - h))
    scale_v, scale_a = np.max(np.abs(tr.dq)), np.max(np.abs(tr.ddq))
    np.testing.assert_allclose((p.q - m.q) / (2 * h), a.dq, rtol=0, atol=1e-6 * scale_v)
    np.testing.assert_allclose((p.dq - m.dq) / (2 * h), a.ddq, rtol=0, atol=1e-6 * scale_a)


def test_cli_weld_end_to_end_fast(tmp_path, capsys, monkeypatch):
    from pipeweld.cli import main
    from pipeweld.outputs.text_formats import read_csv_columns

    out = tmp_path / "fast"
    status = main(["weld", "--speed-mm-min", "3000", "--set", "verify.enabled=false",
                   "-o", str(out)])
    assert status == 0
    printed = capsys.readouterr().out
    for stage in ("time law", "plan weld path", "dynamics", "write outputs"):
        assert f"[pipeweld] {stage} ..." in printed
    assert f"outputs in {out}/" in printed
    names = {p.name for p in out.iterdir()}
    assert names >= {"robot.urdf", "workcell.urdf", "trajectory.csv", "summary.json",
                     "report.md"}
    summary = json.loads((out / "summary.json").read_text())
    assert summary["travel_speed"] == pytest.approx(0.05, rel=1e-15)
    cols = read_csv_columns(out / "trajectory.csv")
    assert len(cols["t"]) == summary["samples"]
    assert cols["t"][-1] == summary["duration"]
    # Quiet, and the default folder out/<config name>/ (created with its parent).
    monkeypatch.chdir(tmp_path)
    assert main(["weld", "--quiet", "--speed-mm-min", "3000", "--set", "verify.enabled=false"]) == 0
    assert capsys.readouterr().out == ""
    again = read_csv_columns(tmp_path / "out" / "paper" / "trajectory.csv")
    np.testing.assert_array_equal(again["q4"], cols["q4"])  # deterministic
    _check_figures_provenance_and_units(out, tmp_path / "out" / "paper")


def _check_figures_provenance_and_units(out, again):
    """report.md's pictures exist; the provenance is right; a second run differs only in
    the date and the timings; one spelling of N·m."""
    import re
    from datetime import datetime
    from importlib.metadata import version

    from pipeweld.config.job_config import config_digest

    report = (out / "report.md").read_text()
    links = re.findall(r"\]\((plots/[^)]+)\)", report)
    images = re.findall(r"!\[[^]]*\]\((plots/[^)]+)\)", report)
    assert {"plots/overview_poses.png", "plots/tip_path.png"} <= set(images) <= set(links)
    assert len(links) >= 10 and all((out / link).is_file() for link in links)
    assert not re.search(r"\bN m\b", report) and "N·m" in report
    prov = json.loads((out / "summary.json").read_text())["provenance"]
    assert prov["pipeweld_version"] == version("pipeweld")
    assert prov["config_sha256"] == config_digest(load_config(out / "config.yaml"))
    created = datetime.fromisoformat(prov["created_utc"].replace("Z", "+00:00"))
    assert created.utcoffset().total_seconds() == 0.0
    assert f"run on {prov['created_utc']} (UTC)" in report
    # Everything else is the same bytes run to run (figures rendered by the worker pool),
    # animation.html too (its meshcat ids are derived from the scene, not the clock).
    for path in sorted(p for p in out.rglob("*") if p.is_file()):
        other = again / path.relative_to(out)
        if path.name not in ("summary.json", "report.md"):
            assert other.read_bytes() == path.read_bytes(), path.name
    varying = re.compile(r"^- run on .*$|^## Timings\n\n.*$", re.M)
    assert varying.sub("", (again / "report.md").read_text()) == varying.sub("", report)
    a, b = (json.loads((d / "summary.json").read_text()) for d in (out, again))
    for s in (a, b):
        del s["timings"], s["provenance"]["created_utc"]
    assert a == b


@pytest.mark.slow
def test_figures_in_workers_equal_figures_in_process(fast_cfg):
    cfg = fast_cfg.replace(**{"verify.enabled": False})
    plan = lambda _cfg: StandInWeldPath(StandInPath(_cfg))  # noqa: E731
    pooled = run_weld(cfg, plan=plan, plot_format="svg")
    local = run_weld(cfg, plan=plan, plot_format="svg", plot_workers=0)
    assert len(pooled.plots) == 10 and pooled.plots == local.plots


@pytest.mark.slow
def test_a_failing_figure_worker_fails_the_job_with_its_error(fast_cfg, monkeypatch, tmp_path):
    import multiprocessing

    import pipeweld.weld.weld_job
    from pipeweld.exceptions import ConfigError
    from tests.plots.test_figure_pool import failing_figure

    tasks = pipeweld.weld.weld_job.diagram_tasks
    monkeypatch.setattr(pipeweld.weld.weld_job, "diagram_tasks",
                        lambda *a: {**tasks(*a), "bad": (failing_figure, (-2.0,))})
    cfg = fast_cfg.replace(**{"verify.enabled": False})
    with pytest.raises(ConfigError, match="weld.ramp_time: invalid value -2.0"):
        run_weld(cfg, plan=lambda c: StandInWeldPath(StandInPath(c)), plot_format="png")
    assert not multiprocessing.active_children()


def test_failure_while_writing_leaves_the_previous_folder(stand_in_job, tmp_path, monkeypatch):
    import pipeweld.outputs.atomic
    import pipeweld.weld.output_folder

    result, _ = stand_in_job
    out = tmp_path / "job"
    write_weld_outputs(result, out)
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    real = pipeweld.outputs.atomic.atomic_write_bytes
    calls = []

    def failing(path, data):
        calls.append(path)
        if len(calls) == 3:
            raise OSError(28, "No space left on device")
        return real(path, data)

    monkeypatch.setattr(pipeweld.weld.output_folder, "atomic_write_bytes", failing)
    with pytest.raises(OSError, match="No space"):
        write_weld_outputs(result, out)
    assert len(calls) == 3
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before
    assert [p.name for p in tmp_path.iterdir()] == ["job"]  # no temporary folder left


def test_cli_weld_beyond_the_urdf_limits_exits_1_with_outputs_and_reasons(tmp_path, capsys):
    """feasible = collision-free with the margins AND within the URDF limits: a 1e4 kg torch
    (the largest robot.torch_mass the config takes)
    breaks the effort limits, so exit 1, every output written, and the reasons (checked here
    against the efforts of trajectory.csv) in summary.json, report.md and on stderr."""
    from pipeweld.cli import main
    from pipeweld.outputs.text_formats import read_csv_columns

    out = tmp_path / "heavy"
    status = main(["weld", "--quiet", "--speed-mm-min", "3000", "--set", "verify.enabled=false",
                   "--set", "robot.torch_mass=1e4", "--format", "svg", "-o", str(out)])
    assert status == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "the weld is not feasible: q1 peak |effort|" in err[0]
    assert {"report.md", "summary.json", "trajectory.csv", "animation.html"} <= {
        p.name for p in out.iterdir()}
    s = json.loads((out / "summary.json").read_text())
    assert s["feasible"] is False and s["within_limits"] is False and s["collision_free"]
    cols = read_csv_columns(out / "trajectory.csv")
    cfg = load_config(out / "config.yaml")
    broken = set()
    for j in range(1, 7):
        tau = np.abs(cols[f"tau{j}"])
        limit = cfg.robot.plinth_effort_limit if j == 1 else cfg.robot.effort_limit
        if tau.max() > limit:
            broken.add(f"q{j}")
            (r,) = [r for r in s["reasons"] if r["subject"] == f"q{j}"]
            assert r["check"] == "effort_limit" and r["limit"] == limit
            assert r["value"] == tau.max() and r["time"] == cols["t"][np.argmax(tau)]
    assert broken == {r["subject"] for r in s["reasons"]} and "q2" in broken
    report = (out / "report.md").read_text()
    assert f"The weld is **NOT feasible** ({len(s['reasons'])} reasons below)" in report
    assert "- **q2 peak |effort| " in report and "above its URDF limit 2000 N·m at t = " in report


def test_a_joint_path_beyond_the_position_limits_is_not_feasible(fast_cfg):
    """The planner refuses such a path itself; a path from elsewhere (the stand-in, with
    the revolute limits cut to 1 rad) is reported with each joint's farthest position.
    The stand-in ignores the obstacles too (it passes through the pipe): not collision-free,
    with the smallest pipe clearance of the samples as the reason."""
    cfg = fast_cfg.replace(**{"robot.joint_limit": 1.0, "verify.enabled": False})
    result = run_weld(cfg, plan=lambda c: StandInWeldPath(StandInPath(c)))
    s, tr = result.summary, result.trajectory
    assert s["feasible"] is False and s["within_limits"] is False
    assert s["collision_free"] is False
    (pipe,) = [r for r in s["reasons"] if r["check"] == "pipe_clearance"]
    assert pipe["value"] == tr.clearance.min() < 0.0 and pipe["limit"] == 0.05
    positions = [r for r in s["reasons"] if r["check"] == "position_limit"]
    assert positions and {r["limit"] for r in positions} <= {-1.0, 1.0}
    for r in positions:
        j = int(r["subject"][1:]) - 1
        far = tr.q[:, j].max() if r["limit"] > 0 else tr.q[:, j].min()
        assert r["value"] == far and abs(far) > 1.0
        assert r["time"] == tr.t[np.flatnonzero(tr.q[:, j] == far)[0]]
    beyond = {f"q{j + 1}" for j in range(1, 6) if np.abs(tr.q[:, j]).max() > 1.0}
    assert {r["subject"] for r in positions} == beyond


# --------------------------------------------------------------------------- never NaN or inf
def _with_non_finite(result, value=float("nan")):
    import dataclasses

    summary = {**result.summary, "motors": {**result.summary["motors"], "injected": [1.0, value]}}
    return dataclasses.replace(result, summary=summary)


def test_a_nan_in_the_summary_writes_nothing_and_keeps_the_previous_folder(stand_in_job,
                                                                           tmp_path):
    from pipeweld.exceptions import NonFiniteValueError

    result, _ = stand_in_job
    out = tmp_path / "job"
    write_weld_outputs(result, out)
    before = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    with pytest.raises(NonFiniteValueError) as info:
        write_weld_outputs(_with_non_finite(result), out)
    assert str(info.value) == ("summary.json: key 'motors.injected[1]' is nan "
                               "(expected a finite number)")
    assert {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()} == before
    assert [p.name for p in tmp_path.iterdir()] == ["job"]
    # Into a new folder: neither it nor the parents it would have made.
    with pytest.raises(NonFiniteValueError):
        write_weld_outputs(_with_non_finite(result, float("inf")), tmp_path / "a" / "b" / "c")
    assert [p.name for p in tmp_path.iterdir()] == ["job"]


def test_cli_weld_with_an_infinite_result_exits_2_with_one_line(stand_in_job, tmp_path,
                                                                 capsys, monkeypatch):
    import pipeweld.cli

    result, _ = stand_in_job
    monkeypatch.setattr(pipeweld.cli, "run_weld",
                        lambda *a, **k: _with_non_finite(result, float("-inf")))
    assert pipeweld.cli.main(["weld", "--quiet", "-o", str(tmp_path / "new" / "job")]) == 2
    err = capsys.readouterr().err
    assert err == ("pipeweld weld: error: summary.json: key 'motors.injected[1]' is -inf "
                   "(expected a finite number)\n")
    assert list(tmp_path.iterdir()) == []


def test_a_failed_write_removes_the_parent_folders_it_made(stand_in_job, tmp_path, monkeypatch):
    import pipeweld.weld.output_folder
    from pipeweld.exceptions import OutputPathError

    def full(path, data):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(pipeweld.weld.output_folder, "atomic_write_bytes", full)
    with pytest.raises(OutputPathError, match=r"-o: output path .*c': writing failed \(No space"):
        write_weld_outputs(stand_in_job[0], tmp_path / "a" / "b" / "c", "-o")
    assert list(tmp_path.iterdir()) == []


_TERMINATED_CHILD = """
import sys, time
sys.path.insert(0, sys.argv[2])
import pipeweld.cli, pipeweld.weld.output_folder, pipeweld.weld.weld_job
from tests.typed_keys_support import mismatches
from tests.weld_support import StandInPath, StandInWeldPath

real_run = pipeweld.weld.weld_job.run_weld
real_write = pipeweld.weld.output_folder.atomic_write_bytes
def run(cfg, stages, **kwargs):  # the stand-in path, no figures: the test is the writing
    return real_run(cfg, stages, plan=lambda c: StandInWeldPath(StandInPath(c)))
def write(path, data):
    real_write(path, data)
    print("writing", flush=True)
    time.sleep(60)
pipeweld.cli.run_weld, pipeweld.weld.output_folder.atomic_write_bytes = run, write
sys.exit(pipeweld.cli.main(["weld", "--quiet", "--speed-mm-min", "3000", "-o", sys.argv[1]]))
"""


def test_sigterm_while_writing_cleans_up_and_keeps_the_previous_folder(tmp_path):
    import signal
    import subprocess
    import sys
    from pathlib import Path

    out = tmp_path / "job"
    out.mkdir()
    (out / "summary.json").write_text("previous run")
    root = str(Path(__file__).resolve().parents[2])
    proc = subprocess.Popen([sys.executable, "-c", _TERMINATED_CHILD, str(out), root],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline() == "writing\n"
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 143 and err == "pipeweld weld: terminated\n"
    assert [p.name for p in tmp_path.iterdir()] == ["job"]  # no .tmp or .old left
    assert [p.name for p in out.iterdir()] == ["summary.json"]


def test_the_default_output_folder_is_checked_and_named_as_the_default(tmp_path, capsys,
                                                                        monkeypatch):
    from pipeweld.cli import main

    monkeypatch.chdir(tmp_path)
    (tmp_path / "out").write_text("a file where out/ would go")
    assert main(["weld", "--quiet"]) == 2
    assert capsys.readouterr().err == (
        "pipeweld weld: error: -o (default out/<config name>): output path 'out/paper': "
        "'out' is a file, not a folder\n")
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


# --------------------------------------------------------------------------- summary.json's type
def test_summary_json_has_the_keys_and_types_weld_summary_names(stand_in_job, paper_job):
    """Both summaries as written (with and without the verification and the torque bound)."""
    _, out = stand_in_job
    written = json.loads((out / "summary.json").read_text())
    assert "verification" in written and written["torque_bound"] is None
    assert mismatches(WeldSummary, written) == []
    paper = json.loads(json_text(paper_job.summary, "summary.json"))
    assert paper["torque_bound"] is not None and "verification" not in paper
    assert mismatches(WeldSummary, paper) == []
    # the check can fail: a key dropped, a key unknown, a number where a list goes
    broken = {k: v for k, v in paper.items() if k != "samples"}
    broken["extra"] = 1
    broken["q3"] = {**paper["q3"], "position_limits": 0.5}
    assert mismatches(WeldSummary, broken) == [
        "$.samples: missing", "$.extra: not in WeldSummary",
        "$.q3.position_limits: float, not an array"]


def test_csv_texts_made_while_the_figures_render_are_the_files_written(fast_cfg, tmp_path):
    """With a figure pool the job makes the CSV texts before waiting for the figures; the
    files written are those texts, equal to the texts made from the result afterwards."""
    from pipeweld.weld.weld_outputs import trajectory_csv_text, verification_csv_text

    cfg = fast_cfg.replace(**{"verify.enabled": True})
    result = run_weld(cfg, plan=lambda c: StandInWeldPath(StandInPath(c)), plot_format="png",
                      plot_workers=0)
    assert set(result.csv_texts) == {"trajectory.csv", "verification.csv"}
    assert result.csv_texts["trajectory.csv"] == trajectory_csv_text(
        result.trajectory, result.passes, result.arcs)
    assert result.csv_texts["verification.csv"] == verification_csv_text(
        cfg.weld.dt, result.verification, result.arc_runs, result.arcs)
    out = write_weld_outputs(result, tmp_path / "job")
    assert (out / "trajectory.csv").read_text() == result.csv_texts["trajectory.csv"]
