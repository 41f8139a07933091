"""Atomic writers: nothing half-written, old outputs kept on failure, readable modes."""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pipeweld.exceptions import OutputPathError
from pipeweld.outputs.atomic import atomic_output_dir, atomic_write_text
from pipeweld.outputs.text_formats import csv_text, json_text, read_csv_columns


def test_atomic_write_replaces_and_is_readable(tmp_path):
    path = tmp_path / "a.txt"
    atomic_write_text(path, "one")
    atomic_write_text(path, "two")
    assert path.read_text() == "two"
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~mask
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]  # no temporary left


def test_missing_folder_is_an_error(tmp_path):
    with pytest.raises(OutputPathError, match="does not exist"):
        atomic_write_text(tmp_path / "no" / "a.txt", "x")
    with pytest.raises(OutputPathError, match="does not exist"):
        with atomic_output_dir(tmp_path / "no" / "dir"):
            pass


def test_output_dir_is_swapped_in_only_on_success(tmp_path):
    out = tmp_path / "job"
    with atomic_output_dir(out) as tmp:
        (tmp / "trajectory.csv").write_text("first")
    assert (out / "trajectory.csv").read_text() == "first"
    with pytest.raises(RuntimeError):
        with atomic_output_dir(out) as tmp:
            (tmp / "trajectory.csv").write_text("half")
            raise RuntimeError("stage failed")
    assert (out / "trajectory.csv").read_text() == "first"  # the old folder is untouched
    assert sorted(p.name for p in tmp_path.iterdir()) == ["job"]
    with atomic_output_dir(out) as tmp:
        (tmp / "path.csv").write_text("second")
    assert sorted(p.name for p in out.iterdir()) == ["path.csv"]


def test_csv_round_trips_bit_exact(tmp_path):
    rng = np.random.default_rng(3)
    cols = [rng.normal(size=7) * 10.0 ** rng.integers(-12, 12, size=7) for _ in range(3)]
    path = tmp_path / "c.csv"
    atomic_write_text(path, csv_text(["a", "b", "c"], cols))
    back = read_csv_columns(path)
    for name, col in zip("abc", cols, strict=True):
        assert np.array_equal(back[name], col)
    with pytest.raises(ValueError):
        csv_text(["a"], cols)


def test_json_handles_numpy_and_refuses_nan():
    assert json_text({"a": np.float64(1.5), "b": np.arange(2)}) == (
        '{\n  "a": 1.5,\n  "b": [\n    0,\n    1\n  ]\n}\n'
    )
    with pytest.raises(ValueError):
        json_text({"a": float("nan")})


# --------------------------------------------------------------------------- non-finite numbers
def test_json_refuses_nan_and_inf_naming_the_key_path():
    from pipeweld.exceptions import NonFiniteValueError, PipeweldError

    cases = [
        ({"a": float("nan")}, "key 'a'", "nan"),
        ({"motors": {"q2": {"peak": [1.0, float("inf")]}}}, "key 'motors.q2.peak[1]'", "inf"),
        ({"t": np.array([[0.0, 1.0], [2.0, -np.inf]])}, "key 't[1][1]'", "-inf"),
        ([{"x": np.float32("nan")}], "key '[0].x'", "nan"),
    ]
    for data, where, value in cases:
        with pytest.raises(NonFiniteValueError) as info:
            json_text(data, "summary.json")
        err = info.value
        assert isinstance(err, PipeweldError) and isinstance(err, ValueError)
        assert err.document == "summary.json" and err.where == where
        assert repr(err.value) == repr(float(value))
        assert str(err) == f"summary.json: {where} is {float(value)!r} (expected a finite number)"
    # Finite numbers, ints, bools, strings, None and big floats pass, and read back exactly.
    data = {"big": 1e308, "tiny": 5e-324, "n": np.int64(3), "ok": True, "s": "nan", "z": None,
            "a": np.array([1.5, -2.0])}
    assert json.loads(json_text(data)) == {**data, "n": 3, "a": [1.5, -2.0]}


def test_csv_refuses_nan_and_inf_naming_the_column_and_row():
    from pipeweld.exceptions import NonFiniteValueError

    cols = [np.arange(5.0), np.arange(5.0), np.arange(5.0)]
    cols[1] = cols[1].copy()
    cols[1][3] = np.inf
    cols[2] = cols[2].copy()
    cols[2][1] = np.nan  # an earlier row in a later column is found first
    with pytest.raises(NonFiniteValueError) as info:
        csv_text(["t", "q1", "q2"], cols, "trajectory.csv")
    assert info.value.where == "column 'q2', row 1 (line 3, after the header)"
    assert np.isnan(info.value.value) and str(info.value).startswith("trajectory.csv: column")
    cols[2][1] = 0.0
    with pytest.raises(NonFiniteValueError, match=r"column 'q1', row 3 \(line 5.*inf"):
        csv_text(["t", "q1", "q2"], cols)
    lines = csv_text(["t"], [np.arange(5.0)]).splitlines()
    assert lines[0] == "t" and lines[3 + 1] == "3.0"  # row 3 is line 5 (1-based)


# --------------------------------------------------------------------------- cleanup on failure
def test_ctrl_c_while_building_removes_the_temporary_and_keeps_the_previous(tmp_path):
    out = tmp_path / "job"
    with atomic_output_dir(out) as tmp:
        (tmp / "trajectory.csv").write_text("first")
    with pytest.raises(KeyboardInterrupt):
        with atomic_output_dir(out) as tmp:
            (tmp / "trajectory.csv").write_text("half")
            raise KeyboardInterrupt
    assert sorted(p.name for p in tmp_path.iterdir()) == ["job"]
    assert [p.name for p in out.iterdir()] == ["trajectory.csv"]
    assert (out / "trajectory.csv").read_text() == "first"


@pytest.mark.parametrize("error", [KeyboardInterrupt(), OSError(28, "No space left on device")])
def test_failure_in_the_swap_puts_the_previous_folder_back(tmp_path, monkeypatch, error):
    import pipeweld.outputs.atomic

    out = tmp_path / "job"
    with atomic_output_dir(out) as tmp:
        (tmp / "trajectory.csv").write_text("first")
    real = os.replace
    calls = []

    def replace(src, dst):
        calls.append((Path(src).name, Path(dst).name))
        if len(calls) == 2:  # previous moved aside; now the new folder would be renamed in
            raise error
        return real(src, dst)

    monkeypatch.setattr(pipeweld.outputs.atomic.os, "replace", replace)
    with pytest.raises(type(error)):
        with atomic_output_dir(out) as tmp:
            (tmp / "trajectory.csv").write_text("second")
    assert calls[0] == ("job", "previous") and calls[1][1] == "job"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["job"]
    assert (out / "trajectory.csv").read_text() == "first"


def test_an_oserror_while_writing_becomes_an_output_path_error(tmp_path):
    out = tmp_path / "job"
    with pytest.raises(OutputPathError, match="'.*job': writing failed \\(No space left"):
        with atomic_output_dir(out, "-o") as tmp:
            (tmp / "trajectory.csv").write_text("half")
            raise OSError(28, "No space left on device")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("char", ["n", "é", "焊"])  # 1, 2 and 3 bytes in UTF-8
def test_names_at_name_max_are_written(tmp_path, char):
    """A name of NAME_MAX bytes works: the temporary siblings cut the name they copy."""
    name = char * (os.pathconf(tmp_path, "PC_NAME_MAX") // len(char.encode()))
    with atomic_output_dir(tmp_path / name) as tmp:
        atomic_write_text(tmp / "report.md", "deep")
    with atomic_output_dir(tmp_path / name) as tmp:
        atomic_write_text(tmp / "report.md", "again")
    assert (tmp_path / name / "report.md").read_text() == "again"
    assert [p.name for p in tmp_path.iterdir()] == [name]


# --------------------------------------------------------------------- killed and concurrent runs
_CHILD = """
import os, sys, time
import pipeweld.outputs.atomic
from pipeweld.outputs.atomic import atomic_output_dir
out, where = sys.argv[1], sys.argv[2]
if where == "swap":  # stop for good between moving the previous folder aside and renaming in
    real = os.replace
    def replace(src, dst):
        if os.path.basename(dst) == os.path.basename(out):
            print("swapping", flush=True)
            time.sleep(60)
        return real(src, dst)
    pipeweld.outputs.atomic.os.replace = replace
with atomic_output_dir(out) as tmp:
    (tmp / "trajectory.csv").write_text("half")
    if where == "write":
        print("writing", flush=True)
        time.sleep(60)
"""


@pytest.mark.parametrize("where", ["write", "swap"])
def test_kill_9_leaves_the_previous_folder_and_one_hidden_leftover(tmp_path, where):
    out = tmp_path / "job"
    with atomic_output_dir(out) as tmp:
        (tmp / "trajectory.csv").write_text("first")
    proc = subprocess.Popen([sys.executable, "-c", _CHILD, str(out), where],
                            stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None
        assert proc.stdout.readline().strip() in ("writing", "swapping")
    finally:
        proc.kill()  # SIGKILL: no cleanup can run
        proc.wait(timeout=30)
    leftovers = {p.suffix: p for p in tmp_path.iterdir() if p.name != "job"}
    assert all(p.name.startswith(".job.") for p in leftovers.values())
    if where == "write":  # the documented states: the previous folder untouched ...
        assert sorted(leftovers) == [".tmp"] and (out / "trajectory.csv").read_text() == "first"
    else:  # ... or, killed inside the swap, the previous in .old/previous, the new in .tmp
        assert sorted(leftovers) == [".old", ".tmp"] and not out.exists()
        assert (leftovers[".old"] / "previous" / "trajectory.csv").read_text() == "first"
        assert (leftovers[".tmp"] / "trajectory.csv").read_text() == "half"
    # The next run is not confused by the leftover, and leaves it alone.
    with atomic_output_dir(out) as tmp:
        (tmp / "trajectory.csv").write_text("next")
    assert (out / "trajectory.csv").read_text() == "next"
    assert all(p.exists() for p in leftovers.values())


_WRITER = """
import sys, time
from pipeweld.outputs.atomic import atomic_output_dir
out, me = sys.argv[1], sys.argv[2]
NAMES = ("config.yaml", "path.csv", "report.md", "summary.json", "trajectory.csv")
for run in range(8):
    with atomic_output_dir(out) as tmp:
        for name in NAMES:
            (tmp / name).write_text(f"{me}.{run}")
"""


def test_concurrent_runs_into_one_folder_leave_one_complete_run(tmp_path):
    out = tmp_path / "job"
    procs = [subprocess.Popen([sys.executable, "-c", _WRITER, str(out), str(me)],
                              stderr=subprocess.PIPE, text=True) for me in range(4)]
    errs = [p.communicate(timeout=120)[1] for p in procs]
    assert [p.returncode for p in procs] == [0] * 4, errs
    contents = {p.name: p.read_text() for p in out.iterdir()}
    assert sorted(contents) == ["config.yaml", "path.csv", "report.md", "summary.json",
                                "trajectory.csv"] and len(set(contents.values())) == 1
    assert contents["report.md"].endswith(".7")  # some writer's last run won, whole
    assert [p.name for p in tmp_path.iterdir()] == ["job"]  # no .tmp or .old left


def test_yaml_refuses_nan_and_inf_and_otherwise_is_safe_dump():
    import yaml

    from pipeweld.exceptions import NonFiniteValueError
    from pipeweld.outputs.text_formats import yaml_text

    data = {"robot": {"density": 1190.0, "link_lengths": [0.5, 0.4]}, "name": "paper"}
    assert yaml_text(data) == yaml.safe_dump(data, sort_keys=False)
    data["robot"]["link_lengths"][1] = float("inf")
    with pytest.raises(NonFiniteValueError, match=r"^config.yaml: key 'robot.link_lengths\[1\]'"):
        yaml_text(data, "config.yaml")
