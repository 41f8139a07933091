"""Atomic file and folder writers: a reader never sees a half-written output.

A file is written to a temporary sibling and renamed over the target. A whole
output folder is built in a temporary sibling folder and swapped in at the end,
so a failed job leaves the previous folder (or none) in place; its location is
checked first by :mod:`pipeweld.output_location`. :func:`json_text` and
:func:`csv_text` (and :func:`yaml_text`) refuse NaN and infinities, naming the key or
the column and row. :func:`read_csv_columns` and :func:`read_trajectory_csv` read
such CSVs back (the latter checks a weld's trajectory.csv row by row, with bounds).

What a user may find after a run killed by ``kill -9`` or a power cut (no code runs
then, so nothing can clean up): hidden siblings of the output folder ``DIR`` named
``.DIR.<random>.tmp``, a half-built folder (the run died while writing; ``DIR`` is
the previous folder, untouched), or ``.DIR.<random>.old``, whose ``previous/`` is the
previous folder (the run died in the microseconds between moving it aside and
renaming the new one in). pipeweld never reads them: the names start with a dot and
end in ``.tmp``/``.old``, never a name pipeweld writes. They may be deleted. On any
other failure, Ctrl-C included (and SIGTERM, which the CLI raises like Ctrl-C), they are
removed and ``DIR`` is as it was.
"""

from __future__ import annotations

import array
import contextlib
import csv
import errno
import io
import json
import math
import os
import shutil
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from pipeweld.exceptions import ConfigError, NonFiniteValueError, OutputPathError
from pipeweld.output_location import check_output_dir, temp_prefix


def _umask_mode(base: int) -> int:
    """Return ``base`` (0o666 for files, 0o777 for folders) less the process umask."""
    mask = os.umask(0)
    os.umask(mask)
    return base & ~mask


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file + rename).

    Only the folder is checked (it must exist); callers check the location up front
    with :func:`pipeweld.output_location.check_output_file`.

    Raises:
        OutputPathError: when the folder is missing, ``path`` is a folder, or writing fails.
    """
    path = Path(path)
    if not str(path) or path.is_dir():
        raise OutputPathError(path, "is a folder, expected a file name")
    if not path.parent.is_dir():
        raise OutputPathError(path, f"folder {str(path.parent)!r} does not exist")
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(prefix=temp_prefix(path.name), suffix=".tmp", dir=path.parent)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(tmp, _umask_mode(0o666))  # mkstemp makes 0600; outputs are for everyone
        os.replace(tmp, path)
    except BaseException as exc:
        if tmp is not None:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(tmp)
        if isinstance(exc, OSError) and not isinstance(exc, OutputPathError):
            raise OutputPathError(path, f"writing failed ({exc.strerror})") from exc
        raise
    return path


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Write UTF-8 ``text`` to ``path`` atomically."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def _non_finite(data: Any, where: str = "") -> tuple[str, Any] | None:
    """The key path (``a.b[2]``) and value of the first NaN or infinity in ``data``, or None."""
    if isinstance(data, (float, np.floating)):
        return None if math.isfinite(data) else (where, float(data))
    if isinstance(data, np.ndarray):
        if data.dtype.kind not in "fc" or np.isfinite(data).all():
            return None
        index = tuple(int(i) for i in np.argwhere(~np.isfinite(data))[0])
        return where + "".join(f"[{i}]" for i in index), data[index].item()
    if isinstance(data, dict):
        items: Any = ((f"{where}.{k}" if where else str(k), v) for k, v in data.items())
    elif isinstance(data, (list, tuple)):
        items = ((f"{where}[{i}]", v) for i, v in enumerate(data))
    else:
        return None
    for key, value in items:
        found = _non_finite(value, key)
        if found is not None:
            return found
    return None


def json_text(data: Any, name: str = "JSON") -> str:
    """Serialise ``data`` (with numpy scalars and arrays) as indented JSON text.

    Args:
        data: dicts, lists, numbers, strings, numpy scalars and arrays, Paths.
        name: the document's name for the error (e.g. ``summary.json``).

    Raises:
        NonFiniteValueError: naming the key path of the first NaN or infinity (JSON has
            none; ``json.dumps`` would write ``NaN``, which no strict reader takes).
    """
    found = _non_finite(data)
    if found is not None:
        raise NonFiniteValueError(name, f"key {found[0]!r}", found[1])

    def default(obj: Any) -> Any:
        if isinstance(obj, np.ndarray):
            return obj.tolist()
        if isinstance(obj, np.generic):
            return obj.item()
        if isinstance(obj, Path):
            return str(obj)
        raise TypeError(f"not JSON serialisable: {type(obj).__name__}")

    return json.dumps(data, indent=2, default=default, allow_nan=False) + "\n"


def yaml_text(data: Any, name: str = "YAML") -> str:
    """Serialise plain ``data`` (dicts, lists, numbers, strings) as YAML, keys in order.

    Raises:
        NonFiniteValueError: naming the key path of the first NaN or infinity (YAML
            would write ``.nan``/``.inf``, which pipeweld never writes).
    """
    import yaml

    found = _non_finite(data)
    if found is not None:
        raise NonFiniteValueError(name, f"key {found[0]!r}", found[1])
    return yaml.safe_dump(data, sort_keys=False)


def csv_text(header: Sequence[str], columns: Sequence[np.ndarray], name: str = "CSV") -> str:
    """Return CSV text: a header row and one row per sample, floats in full precision (repr).

    Args:
        header: column names.
        columns: one 1-D array per column, all of the same length.
        name: the document's name for the error (e.g. ``trajectory.csv``).

    Raises:
        ValueError: when there are not as many names as columns.
        NonFiniteValueError: naming the column and row of the first NaN or infinity.
    """
    if len(header) != len(columns):
        raise ValueError(f"{len(header)} names for {len(columns)} columns")
    matrix = np.column_stack([np.asarray(c, dtype=float) for c in columns])
    finite = np.isfinite(matrix)
    if not finite.all():
        row, col = (int(i) for i in np.argwhere(~finite)[0])
        where = f"column {header[col]!r}, row {row} (line {row + 2}, after the header)"
        raise NonFiniteValueError(name, where, float(matrix[row, col]))
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    # A finite float's repr has only digits, '.', '-', '+' and 'e': the csv writer would
    # not quote it, so joining the reprs gives its bytes without its per-field work.
    buf.writelines(",".join(map(repr, row_values)) + "\n" for row_values in matrix.tolist())
    return buf.getvalue()


def read_csv_columns(path: str | Path) -> dict[str, np.ndarray]:
    """Read a CSV written by :func:`csv_text` back into named float columns."""
    with open(path, newline="", encoding="utf-8") as fh:
        reader = csv.reader(fh)
        header = next(reader)
        rows = np.array([[float(v) for v in row] for row in reader], dtype=float)
    rows = rows.reshape(-1, len(header))
    return {name: rows[:, i] for i, name in enumerate(header)}


#: What a weld trajectory.csv read back must be (``pipeweld animate --from``).
_TRAJECTORY = "a `pipeweld weld` trajectory.csv: columns t, q1..q6 of finite numbers, t rising"
_TRAJECTORY_COLUMNS = ("t", "q1", "q2", "q3", "q4", "q5", "q6")


def read_trajectory_csv(path: Path, max_rows: int) -> tuple[np.ndarray, np.ndarray]:
    """Times t (N,) [s] and joint positions q (N, 6) [m, rad] of a weld's trajectory.csv.

    Only the columns t, q1..q6 are kept, row by row as the file is read (8 bytes a
    value); the others may hold anything. A file of more rows than ``max_rows`` (the
    configuration's ``weld.max_samples``, the most a weld job writes) is refused before
    they are read.

    Raises:
        ConfigError: naming the file and the line of the first bad row when it is not
            UTF-8 CSV, lacks t or q1..q6, has a row of another length than the header or
            a value there that is not a finite number, fewer than 2 or more than
            ``max_rows`` rows, or times that do not increase.
    """
    name = str(path)
    values = array.array("d")
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            reader = csv.reader(fh)
            header = next(reader, None)
            if header is None:
                raise ConfigError(name, "an empty file", _TRAJECTORY)
            missing = [c for c in _TRAJECTORY_COLUMNS if c not in header]
            if missing:
                raise ConfigError(name, f"no column {missing[0]!r}", _TRAJECTORY)
            index = [header.index(c) for c in _TRAJECTORY_COLUMNS]
            for line, row in enumerate(reader, start=2):
                if line - 1 > max_rows:
                    raise ConfigError(name, f"more than {max_rows} rows",
                                      f"{_TRAJECTORY}, at most weld.max_samples rows")
                if len(row) != len(header):
                    raise ConfigError(name, f"line {line}: {len(row)} values, the header "
                                      f"has {len(header)}", _TRAJECTORY)
                for i in index:
                    try:
                        value = float(row[i])
                    except ValueError:
                        value = math.nan
                    if not math.isfinite(value):
                        raise ConfigError(name, f"line {line}: {header[i]} = {row[i]!r}",
                                          _TRAJECTORY)
                    values.append(value)
    except OSError as exc:
        raise ConfigError(name, exc.strerror, _TRAJECTORY) from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise ConfigError(name, str(exc)[:80], _TRAJECTORY) from None
    rows = np.frombuffer(values, dtype=float).reshape(-1, len(_TRAJECTORY_COLUMNS))
    if len(rows) < 2:
        raise ConfigError(name, f"{len(rows)} rows", _TRAJECTORY + ", at least 2 rows")
    t = rows[:, 0]
    back = np.flatnonzero(np.diff(t) <= 0.0)
    if back.size:
        i = int(back[0])
        raise ConfigError(name, f"line {i + 3}: t = {float(t[i + 1])!r} after "
                          f"{float(t[i])!r}", _TRAJECTORY)
    return t.copy(), rows[:, 1:].copy()


@contextlib.contextmanager
def atomic_output_dir(final_dir: str | Path, option: str | None = None) -> Iterator[Path]:
    """Build an output folder in a temporary sibling, then swap it in on success.

    The location is checked first (:func:`check_output_dir`; its parent must exist).
    On any exception, Ctrl-C included, the temporary folder is removed and
    ``final_dir`` is left as it was. Concurrent runs into one folder leave one run's
    complete folder (the last to finish).

    Args:
        final_dir: the output folder.
        option: the option that named it, for the error (e.g. ``-o``).

    Yields:
        The temporary folder to write into.

    Raises:
        OutputPathError: when the location is refused, or writing or swapping fails
            (an OSError in the body becomes one, with its reason).
    """
    final_dir = check_output_dir(final_dir, option)
    prefix = temp_prefix(final_dir.name)
    try:
        tmp = Path(tempfile.mkdtemp(prefix=prefix, suffix=".tmp", dir=final_dir.parent))
    except OSError as exc:
        reason = f"cannot create a folder ({exc.strerror})"
        raise OutputPathError(final_dir, reason, option) from None
    try:
        os.chmod(tmp, _umask_mode(0o777))  # mkdtemp makes 0700
        yield tmp
        _swap_in(tmp, final_dir, prefix)
    except BaseException as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        if isinstance(exc, OSError) and not isinstance(exc, OutputPathError):
            raise OutputPathError(final_dir, f"writing failed ({exc.strerror})", option) from exc
        raise


#: Times a swap is retried while concurrent runs keep swapping their folders in.
_SWAP_ATTEMPTS = 20


def _swap_in(tmp: Path, final_dir: Path, prefix: str) -> None:
    """Rename ``tmp`` to ``final_dir``, moving a previous folder aside and then removing it.

    A previous folder goes to ``.<name>.<random>.old/previous``; if the swap fails
    (Ctrl-C included) it is moved back.
    """
    olds: list[Path] = []
    try:
        for _ in range(_SWAP_ATTEMPTS):
            if os.path.lexists(final_dir):
                olds.append(Path(tempfile.mkdtemp(prefix=prefix, suffix=".old",
                                                  dir=final_dir.parent)))
                with contextlib.suppress(FileNotFoundError):  # a concurrent run moved it
                    os.replace(final_dir, olds[-1] / "previous")
            try:
                os.replace(tmp, final_dir)
                break
            except OSError as exc:  # a concurrent run swapped its folder in meanwhile
                if exc.errno not in (errno.ENOTEMPTY, errno.EEXIST):
                    raise
        else:
            raise OutputPathError(final_dir, "other runs kept replacing it; try again")
    except BaseException:
        previous = [old / "previous" for old in olds if (old / "previous").exists()]
        if previous and not os.path.lexists(final_dir):
            os.replace(previous[-1], final_dir)
        for old in olds:
            shutil.rmtree(old, ignore_errors=True)
        raise
    for old in olds:
        shutil.rmtree(old, ignore_errors=True)
