"""Output texts that refuse NaN and infinities, and the CSVs read back.

:func:`json_text` and :func:`csv_text` (and :func:`yaml_text`) name the key, or the
column and row, of a non-finite value. :func:`read_csv_columns` and
:func:`read_trajectory_csv` read such CSVs back (the latter checks a weld's
trajectory.csv row by row, with bounds).
"""

from __future__ import annotations

import array
import csv
import io
import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from pipeweld.exceptions import ConfigError, NonFiniteValueError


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
    found = _non_finite(data)
    if found is not None:
        raise NonFiniteValueError(name, f"key {found[0]!r}", found[1])
    return yaml.safe_dump(data, sort_keys=False)


def csv_text(header: Sequence[str], columns: Sequence[np.ndarray], name: str = "CSV") -> str:
    """Return CSV text: a header row and one row per sample, floats in full precision (repr).

    Args:
        header: column names.
        columns: one 1-D array per column, all of the same length; an integer array is
            written as integers.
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
    rows = matrix.tolist()
    integer = [k for k, c in enumerate(columns) if np.issubdtype(np.asarray(c).dtype, np.integer)]
    if integer:  # integer columns (e.g. trajectory.csv's pass and sector) as integers
        for row_values in rows:
            for k in integer:
                row_values[k] = int(row_values[k])
    # A finite float's repr has only digits, '.', '-', '+' and 'e': the csv writer would
    # not quote it, so joining the reprs gives its bytes without its per-field work.
    buf.writelines(",".join(map(repr, row_values)) + "\n" for row_values in rows)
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


