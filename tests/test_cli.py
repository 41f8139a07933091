"""The command line: the urdf subcommand, its errors, and the regenerate script."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from pipeweld.cli import main
from pipeweld.robot.description import render_robot_urdf, render_workcell_urdf

ROOT = Path(__file__).resolve().parent.parent


def test_urdf_writes_robot_and_workcell(tmp_path, paper_cfg, capsys):
    robot, workcell = tmp_path / "r.urdf", tmp_path / "w.urdf"
    assert main(["urdf", "-o", str(robot), "--workcell", str(workcell)]) == 0
    assert robot.read_text() == render_robot_urdf(paper_cfg)
    assert workcell.read_text() == render_workcell_urdf(paper_cfg)
    out = capsys.readouterr().out
    assert "total moving mass: 2.4633 kg" in out and "joint6" in out


def test_urdf_pipe_diameter_and_scaling(tmp_path, paper_cfg):
    from pipeweld.config.job_config import resize_pipe

    out = tmp_path / "r.urdf"
    assert main(["urdf", "--pipe-diameter", "1.5", "-o", str(out), "--quiet",
                 "--workcell", str(tmp_path / "w.urdf")]) == 0
    assert (tmp_path / "w.urdf").read_text() == render_workcell_urdf(resize_pipe(paper_cfg, 1.5))
    assert main(["urdf", "--scale-links", "0.5", "-o", str(out), "--quiet"]) == 0
    scaled = paper_cfg.replace(**{"robot.link_lengths": [v / 2 for v in
                                                         paper_cfg.robot.link_lengths]})
    assert out.read_text() == render_robot_urdf(scaled)


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--set", "robot.density=-5"], "robot.density: invalid value -5.0"),
        (["--set", "robot.density=nan"], "robot.density"),
        (["--set", "robot.width=0"], "robot.width: invalid value 0.0"),
        (["--set", "robot.colour=red"], "robot.colour"),
        (["--set", "robot.link_lengths=[1, 2]"], "robot.link_lengths"),
        (["--pipe-diameter", "-1"], "pipe.diameter"),
        (["--scale-links", "0"], "--scale-links"),
        (["--config", "NOPE.yaml"], "--config"),
    ],
)
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, capsys, args, needle):
    out = tmp_path / "r.urdf"
    assert main(["urdf", *args, "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert needle in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


def test_malformed_yaml_and_missing_folder(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot:\n  density: [1190\n")
    assert main(["urdf", "--config", str(bad), "-o", str(tmp_path / "r.urdf")]) == 2
    assert "well-formed YAML" in capsys.readouterr().err
    assert main(["urdf", "-o", str(tmp_path / "missing" / "r.urdf"),
                 "--workcell", str(tmp_path / "w.urdf")]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml"]


def test_installed_command_exit_status_and_help(tmp_path):
    exe = Path(sys.executable).parent / "pipeweld"
    run = subprocess.run([str(exe), "urdf", "--set", "robot.density=0", "-o",
                          str(tmp_path / "x.urdf")], capture_output=True, text=True)
    assert run.returncode == 2 and run.stderr.count("\n") == 1
    assert not (tmp_path / "x.urdf").exists()
    assert subprocess.run([str(exe), "urdf", "--help"], capture_output=True).returncode == 0
    assert subprocess.run([str(exe), "--help"], capture_output=True).returncode == 0


def test_regenerate_script_writes_every_size(tmp_path, paper_cfg):
    from pipeweld.config.job_config import resize_pipe

    script = ROOT / "scripts" / "regenerate_urdf.py"
    out = tmp_path / "urdfs"
    run = subprocess.run([sys.executable, str(script), "--diameters", "0.3", "1.5", "-o",
                          str(out)], capture_output=True, text=True, check=True)
    assert "wrote 4 URDFs" in run.stdout
    assert (out / "workcell_D0.300.urdf").read_text() == render_workcell_urdf(
        resize_pipe(paper_cfg, 0.3))
    assert (out / "robot_D1.500.urdf").read_text() == render_robot_urdf(
        resize_pipe(paper_cfg, 1.5))
    bad = subprocess.run([sys.executable, str(script), "--diameters", "0", "-o",
                          str(tmp_path / "b")], capture_output=True, text=True)
    assert bad.returncode == 2 and "pipe.diameter" in bad.stderr
    assert not (tmp_path / "b").exists()


# --------------------------------------------------------------------------- input limits
@pytest.mark.parametrize(
    ("args", "field", "value"),
    [
        (["--set", "weld.travel_speed=1e-7"], "weld.travel_speed", "1e-07"),
        (["--set", "weld.travel_speed=1e-12"], "weld.travel_speed", "1e-12"),
        (["--set", "weld.dt=1e-7"], "weld.dt", "1e-07"),
        (["--set", "verify.dt=1e-9"], "verify.dt", "1e-09"),
        (["--speed-mm-min", "1e-300"], "--speed-mm-min 1e-300 (weld.travel_speed)",
         "1.6666666666666668e-305"),
        (["--set", "robot.density=1e300"], "robot.density", "1e+300"),
        (["--set", "verify.dt=0.2", "--set", "verify.natural_frequency=100"], "verify.dt", "0.2"),
        (["--set", "robot.width=1e-300"], "robot.width", "1e-300"),
        (["--set", "weld.start_angle=1e300"], "weld.start_angle", "1e+300"),
        (["--set", "robot.link_lengths=[1e300, 2.99, 2.76, 2.53, 2.3]"],
         "robot.link_lengths[0]", "1e+300"),
        (["--set", "structure.stations='41'"], "structure.stations", "'41'"),
        (["--set", "weld.dt=1e6"], "weld.dt", "1000000.0"),
        (["--set", "structure.stations=10001"], "structure.stations", "10001"),
    ],
)
def test_weld_refuses_before_any_work(tmp_path, capsys, monkeypatch, args, field, value):
    import pipeweld.cli

    def no_job(*a, **k):
        raise AssertionError("the job ran")

    monkeypatch.setattr(pipeweld.cli, "run_weld", no_job)
    out = tmp_path / "out"
    assert main(["weld", *args, "-o", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"pipeweld weld: error: {field}: invalid value {value} ")
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("command", ["plan", "animate", "urdf"])
def test_every_command_checks_the_work(tmp_path, capsys, command):
    args = [command, "--set", "weld.travel_speed=1e-12"]
    args += ["-o", str(tmp_path / "x")] if command != "animate" else ["--wait", "0"]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "weld.travel_speed: invalid value 1e-12" in err and "weld.max_samples" in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(
    ("content", "needle"),
    [
        ("robot:\n  density: 1190 # Plexiglas \xe0 1.19 g/cm\xb3\n".encode("latin-1"),
         "UTF-8 text (byte 35 is 0xe0"),  # 7 + 28 bytes before the \xe0
        (bytes(range(256)), "UTF-8 text (byte 128 is 0x80"),
        (b"", "not empty"),
        (b"# only a comment\n", "not empty"),
        (b"- robot\n- pipe\n", "not a list"),
        (b"42\n", "not a number"),
        (b"paper\n", "not a string"),
    ],
)
def test_bad_config_files_name_the_file(tmp_path, capsys, content, needle):
    path = tmp_path / "bad.yaml"
    path.write_bytes(content)
    assert main(["plan", "--config", str(path), "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert f"--config: invalid value {str(path)!r}" in err and needle in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not (tmp_path / "out").exists()


# --------------------------------------------------------------------------- output locations
_TAG = "pipeweld-cli-test"
_BAD_OUTPUTS = [
    "",
    ".",
    "..",
    f"/sys/{_TAG}",
    f"/proc/{_TAG}",
    f"/dev/{_TAG}",
    "f" * 300,
    "sub/" + "f" * 300,
    "/".join(["p" * 100] * 50),
]
_COMMANDS = {
    "weld": (["weld", "-o"], "-o"),
    "plan": (["plan", "--quiet", "-o"], "-o"),
    "urdf": (["urdf", "--quiet", "-o"], "-o"),
    "urdf --workcell": (["urdf", "--quiet", "-o", "ok.urdf", "--workcell"], "--workcell"),
    "regenerate_urdf.py": (["--diameters", "0.5", "-o"], "-o"),
}


# Every bad path for weld; three for the other commands (the check itself, shared by all,
# is tested path by path in tests/outputs/test_location.py).
_CASES = [("weld", p) for p in _BAD_OUTPUTS] + [
    (c, p) for c in _COMMANDS if c != "weld" for p in ("", f"/dev/{_TAG}", "sub/" + "f" * 300)
]


@pytest.mark.parametrize(("command", "path"), _CASES, ids=lambda p: repr(p[:20]))
def test_bad_output_paths_exit_2_before_the_work_and_leave_nothing(tmp_path, command, path):
    argv, option = _COMMANDS[command]
    if command == "regenerate_urdf.py":
        exe = [sys.executable, str(ROOT / "scripts" / "regenerate_urdf.py")]
    else:
        exe = [str(Path(sys.executable).parent / "pipeweld")]
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    before = {d: sorted(os.listdir(d)) for d in (cwd, tmp_path, "/dev")}
    run = subprocess.run([*exe, *argv, path], cwd=cwd, capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 2, run.stderr
    lines = run.stderr.strip().splitlines()
    assert 1 <= len(lines) <= 3 and "Traceback" not in run.stderr
    assert f"{option}: output path {repr(path[:60])[:-1]}" in lines[0]
    if len(path) > 160:
        assert f"...{path[-60:]}' ({len(path)} characters)" in lines[0]
    assert "plan weld path" not in run.stdout  # refused before the work
    assert {d: sorted(os.listdir(d)) for d in before} == before
    assert not os.path.lexists(f"/sys/{_TAG}") and not os.path.lexists(f"/proc/{_TAG}")


# --------------------------------------------------------------------------- refused welds
def _strict_json(path: Path) -> dict:
    import json

    return json.loads(path.read_text(), parse_constant=lambda c: pytest.fail(f"{path}: {c}"))


def _diagnosis_folder(out: Path) -> dict:
    assert sorted(p.name for p in out.iterdir()) == ["diagnosis.json", "diagnosis.md", "plots"]
    assert [p.name for p in (out / "plots").iterdir()] == ["closest_poses.png"]
    assert (out / "plots" / "closest_poses.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return _strict_json(out / "diagnosis.json")


@pytest.mark.slow
def test_plan_refused_exits_1_with_the_diagnosis(tmp_path, capsys):
    out = tmp_path / "plan"
    assert main(["plan", "--set", "pipe.distance=9", "-o", str(out), "--quiet"]) == 1
    data = _diagnosis_folder(out)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan"]  # no temporary sibling
    captured = capsys.readouterr()
    assert captured.out == ""
    err = captured.err.strip().splitlines()
    assert len(err) == 3 and "Traceback" not in captured.err
    assert err[0].startswith("pipeweld plan: infeasible weld path: out of reach")
    assert "phi=0" in err[0]
    assert "binding: reach" in err[1]
    # The fix is below the refusal's own limit ("pipe.distance <= 8.695 m") and is named.
    limit = float(err[0].split("pipe.distance <= ")[1].split(" m")[0])
    best = data["best_fix"]
    assert best["field"] == "pipe.distance" and 0.5 * limit < best["value"] < limit
    assert f"pipe.distance = {best['value']:.4g} m" in err[2]
    assert data["intervals"][0]["binding"] == ["reach"] and data["kind"] == "no feasible pose"
    report = (out / "diagnosis.md").read_text()
    assert "plots/closest_poses.png" in report and f"{best['value']:.4g} m" in report
    assert f"{data['seconds']:.2f} s" in report  # how long the diagnosis took


@pytest.mark.slow
def test_weld_refused_exits_1_with_the_diagnosis_in_a_new_folder(tmp_path, capsys):
    out = tmp_path / "new" / "job"
    argv = ["weld", "--set", "pipe.centre_height=1.0", "--no-verify", "--quiet", "-o", str(out)]
    assert main(argv) == 1
    data = _diagnosis_folder(out)
    assert data["intervals"][0]["binding"] == ["floor"]
    assert data["best_fix"]["field"] == "pipe.centre_height"
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 3 and err[0].startswith("pipeweld weld: infeasible weld path: joint 6")
    assert "binding: floor" in err[1] and "pipe.centre_height = 2.87 m" in err[2]


@pytest.mark.slow
def test_a_failed_diagnosis_write_leaves_nothing_half_written(tmp_path, capsys, monkeypatch):
    import pipeweld.weld.output_folder

    out = tmp_path / "plan"
    out.mkdir()
    (out / "poses.png").write_bytes(b"previous run")
    calls = []
    real = pipeweld.weld.output_folder.atomic_write_bytes

    def second_fails(path, data):
        calls.append(path)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        return real(path, data)

    monkeypatch.setattr(pipeweld.weld.output_folder, "atomic_write_bytes", second_fails)
    assert main(["plan", "--set", "pipe.distance=9", "-o", str(out), "--quiet"]) == 2
    assert len(calls) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "No space left on device" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan"]
    assert [p.name for p in out.iterdir()] == ["poses.png"]
    assert (out / "poses.png").read_bytes() == b"previous run"
