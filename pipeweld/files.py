"""Atomic file and folder writers: a reader never sees a half-written output.

A file is written to a temporary sibling and renamed over the target. A whole
output folder is built in a temporary sibling folder and swapped in at the end,
so a failed job leaves the previous folder (or none) in place.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import os
import shutil
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from pipeweld.exceptions import OutputPathError


def _umask_mode(base: int) -> int:
    """Return ``base`` (0o666 for files, 0o777 for folders) less the process umask."""
    mask = os.umask(0)
    os.umask(mask)
    return base & ~mask


def check_output_file(path: str | Path) -> Path:
    """Return ``path`` as a Path after checking that its folder exists.

    Raises:
        OutputPathError: when the parent folder is missing or the path is a folder.
    """
    path = Path(path)
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise OutputPathError(path, f"folder {str(parent)!r} does not exist")
    if path.is_dir():
        raise OutputPathError(path, "is a folder, expected a file name")
    return path


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file + rename).

    Raises:
        OutputPathError: when the folder is missing.
    """
    path = check_output_file(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or ".")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(tmp, _umask_mode(0o666))  # mkstemp makes 0600; outputs are for everyone
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    return path


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Write UTF-8 ``text`` to ``path`` atomically."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def json_text(data: Any) -> str:
    """Serialise ``data`` (with numpy scalars and arrays) as indented JSON text."""

    def default(obj: Any) -> Any:
        if isinstance(obj, np.ndarray):
            return obj.tolist()
        if isinstance(obj, np.generic):
            return obj.item()
        if isinstance(obj, Path):
            return str(obj)
        raise TypeError(f"not JSON serialisable: {type(obj).__name__}")

    return json.dumps(data, indent=2, default=default, allow_nan=False) + "\n"


def csv_text(header: Sequence[str], columns: Sequence[np.ndarray]) -> str:
    """Return CSV text: a header row and one row per sample, floats in full precision (repr).

    Args:
        header: column names.
        columns: one 1-D array per column, all of the same length.
    """
    if len(header) != len(columns):
        raise ValueError(f"{len(header)} names for {len(columns)} columns")
    matrix = np.column_stack([np.asarray(c, dtype=float) for c in columns])
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    for row in matrix:
        writer.writerow([repr(float(v)) for v in row])
    return buf.getvalue()


def read_csv_columns(path: str | Path) -> dict[str, np.ndarray]:
    """Read a CSV written by :func:`csv_text` back into named float columns."""
    with open(path, newline="", encoding="utf-8") as fh:
        reader = csv.reader(fh)
        header = next(reader)
        rows = np.array([[float(v) for v in row] for row in reader], dtype=float)
    rows = rows.reshape(-1, len(header))
    return {name: rows[:, i] for i, name in enumerate(header)}


@contextlib.contextmanager
def atomic_output_dir(final_dir: str | Path) -> Iterator[Path]:
    """Build an output folder in a temporary sibling, then swap it in on success.

    On an exception the temporary folder is removed and ``final_dir`` is left
    as it was.

    Yields:
        The temporary folder to write into.

    Raises:
        OutputPathError: when the parent of ``final_dir`` does not exist.
    """
    final_dir = Path(final_dir)
    parent = final_dir.parent
    if not parent.is_dir():
        raise OutputPathError(final_dir, f"folder {str(parent)!r} does not exist")
    if final_dir.exists() and not final_dir.is_dir():
        raise OutputPathError(final_dir, "exists and is not a folder")
    tmp = Path(tempfile.mkdtemp(prefix=f".{final_dir.name}.", suffix=".tmp", dir=parent))
    os.chmod(tmp, _umask_mode(0o777))  # mkdtemp makes 0700
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = None
    if final_dir.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{final_dir.name}.", suffix=".old", dir=parent))
        os.replace(final_dir, old / final_dir.name)
    os.replace(tmp, final_dir)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
