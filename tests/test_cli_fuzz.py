"""CLI fuzz test (issue 12): adversarial values and files end in exit 0, 1 or 2, cleanly.

Every case runs the installed ``pipeweld`` command in a subprocess, in a fresh working
folder, with a timeout and a 6 GB address-space limit (so that a case that would
allocate without bound fails fast instead of taking the machine down). Each must

* exit with 0, 1 or 2 (no crash, no kill, no timeout);
* print at most 3 lines on stderr, and no ``Traceback``;
* leave nothing half-written: no new entry in the working folder, and in the output's
  parent folder at most the complete output (a parseable URDF for ``urdf`` on exit 0; a
  folder with every file for ``plan`` on exit 0 and for ``weld`` on exit 0 or 1, or, for
  a seam the planner cannot follow, the diagnosis folder on exit 1), with no non-finite
  number in it;
* on exit 2, name in its message what the user set (the field, the option or the file);
* for ``weld``, make the exit status follow the summary: 0 only when the path is feasible
  and within the URDF limits.

Values that are refused before any planning use ``pipeweld urdf`` (0.5 s a case); the
planner's fields use ``pipeweld plan``; the few cases only the weld job reaches run
``pipeweld weld --no-verify`` (or a cheap verification).
"""

from __future__ import annotations

import json
import math
import os
import resource
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

EXE = Path(sys.executable).parent / "pipeweld"
TIMEOUT = 150.0  # [s] per case; a refused case takes < 1 s, a full weld ~20 s
MEMORY_LIMIT = 6 * 1024**3  # [B] address space of a case
MAX_STDERR_LINES = 3

#: Files a complete output folder holds, per command.
WELD_FILES = {"report.md", "trajectory.csv", "summary.json", "robot.urdf", "workcell.urdf",
              "config.yaml", "plots", "animation.html"}
PLAN_FILES = {"path.csv", "poses.png"}
DIAGNOSIS_FILES = {"diagnosis.md", "diagnosis.json", "plots"}

#: Config files the cases can name with ``@name`` (written into the input folder), and what
#: an exit-2 message must name: the field at fault, or the file when the whole file is.
CONFIG_FILES = {
    "empty.yaml": (b"", "empty.yaml"),
    "comment.yaml": (b"# nothing but a comment\n", "comment.yaml"),
    "list.yaml": (b"- robot\n- pipe\n", "list.yaml"),
    "scalar.yaml": (b"42\n", "scalar.yaml"),
    "binary.yaml": (bytes(range(256)) * 4, "binary.yaml"),
    "latin1.yaml": ("robot:\n  density: 1190.0  # 1,19 g/cm³ ± 1 %\n".encode("latin-1"),
                    "latin1.yaml"),
    "utf16.yaml": ("robot:\n  density: 1190.0\n".encode("utf-16"), "utf16.yaml"),
    "broken.yaml": (b"robot:\n  density: [1190\n", "broken.yaml"),
    "badsection.yaml": (b"robot: 12\n", "robot"),
    "nan.yaml": (b"robot:\n  density: .nan\n", "robot.density"),
    "unknown.yaml": (b"robots:\n  density: 1190.0\n", "robots"),
    "lengths.yaml": (b"robot:\n  link_lengths: [1.0, 2.0]\n", "robot.link_lengths"),
}

# (id, command, arguments, what the exit-2 message must name). "{out}" is the output
# path in the output folder, "@name" a config file of CONFIG_FILES.
S = "--set"
URDF_VALUES = [
    ("density", "nan"), ("density", ".inf"), ("density", "-.inf"), ("density", "1e300"),
    ("density", "1e-300"), ("density", "-1190"), ("density", "0"), ("density", "abc"),
    ("density", "[1, 2]"), ("density", "{a: 1}"), ("density", "true"), ("density", "''"),
    ("width", "1e-300"), ("width", "nan"), ("width", "-0.03"), ("width", "1e300"),
    ("thickness", ".inf"), ("thickness", "0"),
    ("link_lengths", "[1.0, 2.0]"), ("link_lengths", "[1e300, 2.99, 2.76, 2.53, 2.3]"),
    ("link_lengths", "[.nan, 2.99, 2.76, 2.53, 2.3]"),
    ("link_lengths", "[-1, 2.99, 2.76, 2.53, 2.3]"),
    ("link_lengths", "[1e-300, 2.99, 2.76, 2.53, 2.3]"), ("link_lengths", "abc"),
    ("link_lengths", "[1, 2, 3, 4, 5, 6]"), ("link_lengths", "[a, b, c, d, e]"),
    ("torch_mass", "-1"), ("torch_mass", ".inf"), ("torch_mass", "1e300"),
    ("joint_limit", "nan"), ("joint_limit", "-1"), ("effort_limit", "-5"),
    ("velocity_limit", "1e-300"), ("plinth_travel", "[10.0, 0.0]"), ("plinth_travel", "[0.0]"),
    ("plinth_effort_limit", ".inf"),
]
CASES = [(f"urdf-robot.{k}={v}", "urdf", [S, f"robot.{k}={v}", "-o", "{out}"], f"robot.{k}")
         for k, v in URDF_VALUES]
CASES += [
    (f"urdf-{k}={v}", "urdf", [S, f"{k}={v}", "-o", "{out}"], k)
    for k, v in [
        ("pipe.diameter", "0"), ("pipe.diameter", "-1"), ("pipe.diameter", "1e300"),
        ("pipe.diameter", "nan"), ("pipe.centre_height", ".inf"), ("pipe.distance", "-3"),
        ("pipe.length", "1e-300"), ("structure.stations", "'41'"), ("structure.stations", "1.5"),
        ("structure.stations", "-3"), ("structure.stations", "1e300"),
        ("structure.material", "unobtainium"), ("structure.material", "5"),
        ("motors.gear_ratios", "[1.0, 2.0]"), ("motors.efficiencies", "[2, 2, 2, 2, 2, 2]"),
        ("motors.screw_lead", "nan"), ("weld.travel_speed", "-1"), ("weld.dt", "nan"),
        ("weld.direction", "up"), ("weld.overlap", ".inf"), ("weld.start_angle", "nan"),
        ("verify.law", "magic"), ("verify.natural_frequency", "-10"), ("verify.seed", "1.5"),
        ("planner.elbow", "sideways"), ("planner.sample_spacing", "0"),
        ("robot.colour", "red"),
    ]
]
CASES += [
    ("urdf-unknown-section", "urdf", [S, "nosection.key=1", "-o", "{out}"], "nosection"),
    ("urdf-set-no-dot", "urdf", [S, "density=1", "-o", "{out}"], "--set"),
    ("urdf-set-no-equals", "urdf", [S, "robot.density", "-o", "{out}"], "--set"),
    ("urdf-scale-nan", "urdf", ["--scale-links", "nan", "-o", "{out}"], "--scale-links"),
    ("urdf-scale-neg", "urdf", ["--scale-links", "-1", "-o", "{out}"], "--scale-links"),
    ("urdf-scale-huge", "urdf", ["--scale-links", "1e300", "-o", "{out}"], "robot.link_lengths"),
    ("urdf-diameter-inf", "urdf", ["--pipe-diameter", "inf", "-o", "{out}"], "pipe.diameter"),
    ("urdf-diameter-tiny", "urdf", ["--pipe-diameter", "1e-300", "-o", "{out}"],
     "pipe.diameter"),
]
CASES += [(f"urdf-config-{name}", "urdf", ["--config", f"@{name}", "-o", "{out}"], field)
          for name, (_, field) in CONFIG_FILES.items()]
CASES += [
    ("urdf-config-missing", "urdf", ["--config", "@missing.yaml", "-o", "{out}"], "missing.yaml"),
    ("urdf-config-folder", "urdf", ["--config", "@", "-o", "{out}"], "{in}"),
    ("urdf-config-devnull", "urdf", ["--config", "/dev/null", "-o", "{out}"], "/dev/null"),
    # Output paths that cannot be written.
    ("urdf-out-proc", "urdf", ["-o", "/proc/x"], "/proc/x"),
    ("urdf-out-proc-sub", "urdf", ["-o", "/proc/x/robot.urdf"], "/proc/x"),
    ("urdf-out-sys", "urdf", ["-o", "/sys/x"], "/sys/x"),
    ("urdf-out-empty", "urdf", ["-o", ""], "output"),
    ("urdf-out-dot", "urdf", ["-o", "."], "output"),
    ("urdf-out-300", "urdf", ["-o", "{parent}/" + "r" * 300 + ".urdf"], "output"),
    ("urdf-out-5000", "urdf", ["-o", "{parent}/" + "/".join(["d" * 200] * 26)], "output"),
    ("urdf-workcell-proc", "urdf", ["-o", "{out}", "--workcell", "/proc/x"], "/proc/x"),
    # The planner's fields: refused, infeasible (exit 2 naming the reason) or planned.
    ("plan-sample_spacing-tiny", "plan", [S, "planner.sample_spacing=1e-9", "-o", "{out}"],
     "planner.sample_spacing"),
    ("plan-sample_spacing-huge", "plan", [S, "planner.sample_spacing=10", "-o", "{out}"],
     "planner.sample_spacing"),
    ("plan-grid_step-tiny", "plan", [S, "planner.grid_step=1e-9", "-o", "{out}"],
     "planner.grid_step"),
    ("plan-grid_step-neg", "plan", [S, "planner.grid_step=-1", "-o", "{out}"],
     "planner.grid_step"),
    ("plan-knot_spacing-0", "plan", [S, "planner.knot_spacing=0", "-o", "{out}"],
     "planner.knot_spacing"),
    ("plan-clearance_margin-nan", "plan", [S, "planner.clearance_margin=nan", "-o", "{out}"],
     "planner.clearance_margin"),
    ("plan-min_elbow_sine-2", "plan", [S, "planner.min_elbow_sine=2", "-o", "{out}"],
     "planner.min_elbow_sine"),
    ("plan-start-1e300", "plan", [S, "weld.start_angle=1e300", "-o", "{out}"],
     "weld.start_angle"),
    ("plan-overlap-neg", "plan", [S, "weld.overlap=-7", "-o", "{out}"], "weld.overlap"),
    ("plan-overlap-huge", "plan", [S, "weld.overlap=1e300", "-o", "{out}"], "weld.overlap"),
    ("plan-standoff-neg", "plan", [S, "weld.standoff=-1", "-o", "{out}"], "weld.standoff"),
    ("plan-standoff-huge", "plan", [S, "weld.standoff=1e300", "-o", "{out}"], "weld.standoff"),
    ("plan-poses-0", "plan", ["--poses", "0", "-o", "{out}"], "--poses"),
    ("plan-out-empty", "plan", ["-o", ""], "output"),
    ("plan-out-proc", "plan", ["-o", "/proc/x"], "/proc/x"),
    ("plan-out-300", "plan", ["-o", "{parent}/" + "p" * 300], "output"),
    # Only the weld job reaches these (unbounded work, non-finite results, limits).
    ("weld-travel_speed-1e-7", "weld", [S, "weld.travel_speed=1e-7", "--no-verify", "-o",
                                        "{out}"], "weld.travel_speed"),
    ("weld-dt-1e-7", "weld", [S, "weld.dt=1e-7", "--no-verify", "-o", "{out}"], "weld.dt"),
    ("weld-dt-1e6", "weld", [S, "weld.dt=1e6", "--no-verify", "-o", "{out}"], "weld.dt"),
    ("weld-speed-mm-min-1e-300", "weld", ["--speed-mm-min", "1e-300", "--no-verify", "-o",
                                          "{out}"], "--speed-mm-min"),
    ("weld-verify-dt-1e-9", "weld", [S, "verify.dt=1e-9", "-o", "{out}"], "verify.dt"),
    ("weld-verify-unstable", "weld", [S, "verify.dt=0.2", S, "verify.natural_frequency=100",
                                      "-o", "{out}"], "verify.dt"),
    ("weld-density-1e300", "weld", [S, "robot.density=1e300", "--no-verify", "-o", "{out}"],
     "robot.density"),
    ("weld-torch-1e6", "weld", [S, "robot.torch_mass=1e6", "--no-verify", "-o", "{out}"],
     "robot.torch_mass"),
    ("weld-out-empty", "weld", [S, "weld.travel_speed=0.05", "--no-verify", "-o", ""],
     "output"),
    ("weld-out-proc", "weld", [S, "weld.travel_speed=0.05", "--no-verify", "-o", "/proc/x"],
     "/proc/x"),
]

#: Cases the issue says must be refused (exit 2), not run: unbounded work, a sample period
#: that does not resolve the motion, an unstable verification step, degenerate geometry,
#: a string where a number belongs.
MUST_REFUSE = {
    "weld-travel_speed-1e-7", "weld-dt-1e-7", "weld-dt-1e6", "weld-speed-mm-min-1e-300",
    "weld-verify-dt-1e-9", "weld-verify-unstable", "urdf-robot.width=1e-300",
    "urdf-structure.stations='41'", "plan-sample_spacing-tiny", "plan-grid_step-tiny",
}


def _limit_memory() -> None:  # runs in the child before exec
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def _entries(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir()}


def _finite_text(text: str) -> bool:
    low = text.lower()
    return not any(word in low for word in ("nan", "inf"))


def _check_output(command: str, out: Path, status: int) -> None:
    """The output is complete and finite."""
    if command == "urdf":
        root = ET.parse(out).getroot()
        assert root.tag == "robot"
        values = [v for el in root.iter() for k, v in el.attrib.items()
                  if k in {"xyz", "rpy", "value", "lower", "upper", "effort", "velocity",
                           "mass", "ixx", "iyy", "izz", "ixy", "ixz", "iyz", "size", "length",
                           "radius"}]
        for v in values:
            assert all(math.isfinite(float(x)) for x in v.split()), v
        return
    assert out.is_dir()
    if (out / "diagnosis.json").exists():  # the planner refused: a diagnosis, exit 1
        assert _entries(out) == DIAGNOSIS_FILES, sorted(_entries(out))
        json.loads((out / "diagnosis.json").read_text(),
                   parse_constant=lambda c: pytest.fail(f"diagnosis.json holds {c}"))
        assert status == 1
        return
    expected = PLAN_FILES if command == "plan" else WELD_FILES
    assert expected <= _entries(out), sorted(expected - _entries(out))
    assert not any(p.name.startswith(".") for p in out.iterdir())
    if command == "plan":
        assert _finite_text((out / "path.csv").read_text())
        return
    summary = json.loads((out / "summary.json").read_text(),
                         parse_constant=lambda c: pytest.fail(f"summary.json holds {c}"))
    assert _finite_text((out / "trajectory.csv").read_text())
    good = bool(summary["feasible"]) and bool(summary["within_limits"])
    assert status == (0 if good else 1), (status, summary["feasible"], summary["within_limits"])


@pytest.mark.slow
@pytest.mark.parametrize(("case", "command", "args", "names"), CASES, ids=[c[0] for c in CASES])
def test_adversarial_input_ends_cleanly(tmp_path, case, command, args, names):
    inputs, cwd, parent = tmp_path / "in", tmp_path / "cwd", tmp_path / "out"
    for folder in (inputs, cwd, parent):
        folder.mkdir()
    for name, (data, _) in CONFIG_FILES.items():
        (inputs / name).write_bytes(data)
    out = parent / ("robot.urdf" if command == "urdf" else "result")
    argv = [str(EXE), command]
    for a in args:
        if a.startswith("@"):
            a = str(inputs / a[1:])
        argv.append(a.replace("{out}", str(out)).replace("{parent}", str(parent)))
    if command != "urdf" and "--quiet" not in argv:
        argv.append("--quiet")
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    try:
        run = subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True,
                             errors="replace", timeout=TIMEOUT, preexec_fn=_limit_memory)
    except subprocess.TimeoutExpired:
        pytest.fail(f"no answer within {TIMEOUT:.0f} s")
    err = run.stderr
    assert "Traceback" not in err, err[-2000:]
    assert run.returncode in (0, 1, 2), (run.returncode, err[-2000:])
    assert len(err.splitlines()) <= MAX_STDERR_LINES, err[-2000:]
    assert _entries(cwd) == set(), sorted(_entries(cwd))
    written = _entries(parent)
    complete = run.returncode == 0 or (run.returncode == 1 and command in ("weld", "plan"))
    if complete and out.name in written:
        _check_output(command, out, run.returncode)
        written.discard(out.name)
    assert written == set(), sorted(written)
    if case in MUST_REFUSE:
        assert run.returncode == 2, f"accepted (exit {run.returncode}); must be refused"
    if run.returncode == 2:
        assert names.replace("{in}", str(inputs)) in err, err
    if command == "weld" and run.returncode in (0, 1):
        assert out.exists(), "weld exit 0/1 writes its outputs"
