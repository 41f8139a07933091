"""Shared pieces of the CLI property tests (issue 23): every command ends well.

Each test draws arguments for one command (``--set`` values in and out of their
ranges, options, files) and runs ``pipeweld.cli.main`` in-process, in a fresh
temporary workspace: an empty working folder ``cwd`` and an empty output parent
``parent`` in which the command's output ``parent/out`` (or ``parent/out.urdf``) is
the only thing it may write. :func:`check_ends_well` then requires one of two results:

* valid outputs: exit 0, or exit 1 with its report (at most three lines on stderr),
  and the output complete (the command's own check of it, ``complete``);
* a typed error: exit 2 with ONE stderr line ``pipeweld <command>: error: ...`` that
  names the field (or option, or file) at fault, and nothing written: no output, no
  temporary sibling, nothing in the working folder.

No stderr holds a traceback. Any exception out of ``main`` other than argparse's
``SystemExit`` fails the test as it is. Draws are derandomised by the project's profile
(tests/conftest.py).
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import os
import re
import sys
import tempfile
import warnings
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import strategies as st

from pipeweld.cli import main

NON_FINITE = [math.nan, math.inf, -math.inf]
#: Most stderr lines of an exit 1 (the refusal, where and what binds, the nearest fix).
MAX_REPORT_LINES = 3
#: A NaN or an infinity written as text (``nan``, ``-inf``, ``.inf``, ``Infinity``).
NON_FINITE_WORD = re.compile(r"(?<![a-z])[-+]?\.?(nan|inf|infinity)(?![a-z])", re.I)


@dataclass(frozen=True)
class Workspace:
    """An empty working folder and an empty output parent (see the module docstring)."""

    cwd: Path
    parent: Path

    @property
    def out(self) -> Path:
        """The output folder a command is told to write (``-o``)."""
        return self.parent / "out"


@contextlib.contextmanager
def workspace() -> Iterator[Workspace]:
    """A fresh workspace, the working directory inside it, removed afterwards."""
    with tempfile.TemporaryDirectory(prefix="pipeweld-props-") as tmp:
        ws = Workspace(Path(tmp) / "cwd", Path(tmp) / "parent")
        ws.cwd.mkdir()
        ws.parent.mkdir()
        before = os.getcwd()
        os.chdir(ws.cwd)
        try:
            yield ws
        finally:
            os.chdir(before)


@dataclass(frozen=True)
class Run:
    """One in-process run of the CLI."""

    argv: tuple[str, ...]
    status: int
    stdout: str
    stderr: str
    warnings: tuple[str, ...]

    @property
    def err_lines(self) -> list[str]:
        """The non-empty stderr lines."""
        return [line for line in self.stderr.splitlines() if line.strip()]


@contextlib.contextmanager
def _fd2_to(sink: io.StringIO) -> Iterator[None]:
    """File descriptor 2 into ``sink``: what C libraries print (urdfdom's errors) is caught."""
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            sink.write(tmp.read().decode("utf-8", "replace"))


def run_cli(argv: Sequence[str]) -> Run:
    """``pipeweld.cli.main(argv)`` with stdout and stderr captured (argparse's exit too).

    stderr is the Python-level stream and, after it, whatever reached file descriptor 2
    directly (a C library's messages), as a terminal would show both.
    """
    out, err, fd2 = io.StringIO(), io.StringIO(), io.StringIO()
    with (_fd2_to(fd2), contextlib.redirect_stdout(out), contextlib.redirect_stderr(err),
          warnings.catch_warnings(record=True) as caught):
        warnings.simplefilter("always", RuntimeWarning)
        try:
            status = main(list(argv))
        except SystemExit as exc:  # argparse's usage errors (exit 2) and --help
            status = exc.code if isinstance(exc.code, int) else 2
    runtime = tuple(str(w.message) for w in caught if issubclass(w.category, RuntimeWarning))
    return Run(tuple(argv), status, out.getvalue(), err.getvalue() + fd2.getvalue(), runtime)


def yaml_value(value: Any) -> str:
    """``value`` as the text of a ``--set KEY=TEXT`` (YAML: ``.nan``, ``.inf``, ``[a, b]``)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return ""
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join("null" if v is None else yaml_value(v) for v in value) + "]"
    if value == "":
        return "''"
    return str(value)


def set_args(overrides: dict[str, Any]) -> list[str]:
    """``--set key=value`` arguments of dotted-key overrides."""
    args: list[str] = []
    for key, value in overrides.items():
        args += ["--set", f"{key}={yaml_value(value)}"]
    return args


@st.composite
def overrides(draw: st.DrawFn, inside: dict[str, st.SearchStrategy],
              outside: dict[str, list[Any]], p_inside: float = 1 / 3,
              p_outside: float = 1 / 3) -> tuple[dict[str, Any], str | None]:
    """Dotted-key overrides: each field of ``inside`` with probability ``p_inside``, and
    with probability ``p_outside`` one field of ``outside`` set to a value out of range.

    Returns:
        The overrides, and the field set out of range (None when every value is inside).
    """
    # percentages as integers: hypothesis draws those about evenly (its floats lean on 0)
    chosen = {k: draw(v) for k, v in inside.items()
              if draw(st.integers(0, 99)) < 100 * p_inside}
    bad = None
    if draw(st.integers(0, 99)) < 100 * p_outside:
        bad = draw(st.sampled_from(sorted(outside)))
        chosen.pop(bad, None)
        chosen[bad] = draw(st.sampled_from(outside[bad]))
    return chosen, bad


def entries(folder: Path) -> set[str]:
    """Names in ``folder``."""
    return {p.name for p in folder.iterdir()}


def strict_json(text: str, name: str) -> Any:
    """Parse JSON that must hold no NaN or infinity."""
    return json.loads(text, parse_constant=lambda c: pytest.fail(f"{name} holds {c}"))


def assert_finite_text(text: str, name: str) -> None:
    """No NaN or infinity written as a word in ``text``."""
    found = NON_FINITE_WORD.search(text)
    if found is not None:
        context = text[max(0, found.start() - 80):found.end() + 20]
        pytest.fail(f"{name} holds {found.group(0)!r}: ...{context}")


def assert_finite_csv(path: Path, columns: Iterable[str] = (),
                      text: Iterable[str] = ()) -> dict[str, np.ndarray]:
    """Read a CSV of numbers: a header, equal rows, every value finite; return its columns.

    Args:
        path: the file.
        columns: names the header must hold.
        text: columns of text (e.g. ``phase``), left out of the numbers.
    """
    with open(path, newline="", encoding="utf-8") as fh:
        table = list(csv.reader(fh))
    header, body = table[0], table[1:]
    for name in columns:
        assert name in header, (path.name, name, header)
    assert body and all(len(row) == len(header) for row in body), path.name
    numeric = [i for i, name in enumerate(header) if name not in set(text)]
    rows = np.array([[float(row[i]) for i in numeric] for row in body], dtype=float)
    assert np.isfinite(rows).all(), f"{path.name}: non-finite values"
    return {header[i]: rows[:, k] for k, i in enumerate(numeric)}


def assert_finite_files(folder: Path) -> None:
    """Every text file under ``folder`` (.json, .csv, .md, .yaml, .urdf) holds no NaN/inf."""
    for path in folder.rglob("*"):
        if path.suffix == ".json":
            strict_json(path.read_text(encoding="utf-8"), path.name)
        elif path.suffix in (".csv", ".md", ".yaml", ".urdf"):
            assert_finite_text(path.read_text(encoding="utf-8"), str(path.relative_to(folder)))


def _check_value_shown(line: str, argv: Sequence[str], where: str) -> None:
    """A refusal of a ``--set key=text`` field shows the value it was given.

    Checked where the message is ``<key>: invalid value <shown> (...)`` for a key set
    with ``--set`` to a number or a string (a list's element is named ``key[i]``).
    """
    import yaml

    match = re.match(r"pipeweld \w+: error: ([\w.]+): invalid value (.*) \(expected ", line)
    if match is None:
        return
    field, shown = match.groups()
    given = {a.partition("=")[0]: a.partition("=")[2]
             for a, prev in zip(argv[1:], argv[:-1], strict=True) if prev == "--set"}
    if field not in given:
        return
    try:
        value = yaml.safe_load(given[field])
    except yaml.YAMLError:
        return
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        return
    if isinstance(value, int) and abs(value) >= 2**63:
        return  # shown by its number of digits
    accepted = {repr(value)}
    with contextlib.suppress(ValueError, OverflowError):
        accepted.add(repr(float(value)))
    assert shown in accepted, (shown, sorted(accepted), where)


def check_ends_well(run: Run, command: str, ws: Workspace, output: Path,
                    complete: Callable[[Path, int], None],
                    names: Sequence[str] = (), bare_refusal: bool = False,
                    writes: bool = True) -> str:
    """Valid outputs or a typed error (see the module docstring); return the outcome's name.

    Args:
        run: the run.
        command: the subcommand.
        ws: its workspace.
        output: what it was told to write (a folder or a file in ``ws.parent``).
        complete: checks a complete output, given the exit status (0 or 1).
        names: on exit 2, the message must name one of these (the field drawn out of
            range, the option, the file); empty: it must name a field all the same
            (``error: <field>: ...``, as every PipeweldError's message starts), not be a
            bare sentence.
        bare_refusal: exit 1 may also be one stderr line and nothing written (``cycle``
            refuses a phase that collides, or a weld it cannot plan, so).
        writes: the command writes ``output`` (``animate`` writes nothing at all).
    """
    err = run.stderr
    where = f"argv {list(run.argv)}\nstderr:\n{err[-3000:]}"
    assert "Traceback" not in err, where
    assert run.status in (0, 1, 2), where
    assert set(os.listdir(ws.cwd)) == set(), (sorted(os.listdir(ws.cwd)), where)
    written = entries(ws.parent)
    if run.status == 2:
        lines = run.err_lines
        assert len(lines) == 1, where
        assert lines[0].startswith(f"pipeweld {command}: error: "), where
        if names:
            assert any(n in lines[0] for n in names), (names, where)
        else:  # "error: <field>: invalid value ..." (the field, option or file first)
            assert re.match(rf"pipeweld {command}: error: [^\s:][^:]*: ", lines[0]), where
        assert written == set(), (sorted(written), where)
        _check_value_shown(lines[0], run.argv, where)
        return "exit 2"
    assert written <= ({output.name} if writes else set()), (sorted(written), where)
    if not writes:
        assert run.status == 0 and run.err_lines == [], where
        return "exit 0"
    if bare_refusal and run.status == 1 and not written:
        assert len(run.err_lines) == 1, where
        assert run.err_lines[0].startswith(f"pipeweld {command}: "), where
        return "exit 1, refused"
    assert output.name in written, f"exit {run.status} without output\n{where}"
    if run.status == 1:
        assert 1 <= len(run.err_lines) <= MAX_REPORT_LINES, where
    else:
        assert run.err_lines == [], where
    complete(output, run.status)
    return f"exit {run.status}"


def folder_command_ends_well(command: str, args: list[str], names: Sequence[str],
                             complete: Callable[[Path, int], None], **options: bool) -> str:
    """Run ``pipeweld COMMAND ARGS -o OUT --quiet`` in a fresh workspace; its outcome.

    For the commands that write one output folder (plan, design, cycle): the run must
    end well (:func:`check_ends_well`, with ``options`` passed on).
    """
    with workspace() as ws:
        run = run_cli([command, *args, "-o", str(ws.out), "--quiet"])
        return check_ends_well(run, command, ws, ws.out, complete, names, **options)
