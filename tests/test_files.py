"""Atomic writers: nothing half-written, old outputs kept on failure, readable modes."""

from __future__ import annotations

import os
import stat

import numpy as np
import pytest

from pipeweld.exceptions import OutputPathError
from pipeweld.files import (
    atomic_output_dir,
    atomic_write_text,
    csv_text,
    json_text,
    read_csv_columns,
)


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
        (tmp / "x.csv").write_text("first")
    assert (out / "x.csv").read_text() == "first"
    with pytest.raises(RuntimeError):
        with atomic_output_dir(out) as tmp:
            (tmp / "x.csv").write_text("half")
            raise RuntimeError("stage failed")
    assert (out / "x.csv").read_text() == "first"  # the old folder is untouched
    assert sorted(p.name for p in tmp_path.iterdir()) == ["job"]
    with atomic_output_dir(out) as tmp:
        (tmp / "y.csv").write_text("second")
    assert sorted(p.name for p in out.iterdir()) == ["y.csv"]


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
