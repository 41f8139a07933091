"""Property tests of ``pipeweld animate --from DIR`` (issue 23): a scene, or one line.

DIR is a `pipeweld weld` output folder, made once per module (coarse planner, no
verification), then copied for every draw and damaged: each of ``trajectory.csv``,
``robot.urdf`` and ``config.yaml`` kept, deleted, emptied, cut short, replaced by
garbage or by a folder, or damaged in its own way (a NaN or a word in a cell, a column
missing, rows out of order, a key given twice, ...); and the options (``--speed``,
``--frames``, ``--set``) in and out of range. The meshcat server is replaced by an
in-process recording window (no network, no browser; the server's own signal handling
is tested in tests/animation/test_live_server.py), and playback by
:func:`pipeweld.animation.live_server.play` with a clock that does not sleep.

Each draw must either build and play the scene (exit 0; every number sent to the
viewer finite), or exit 2 with one line naming the file, the option or the field at
fault. Either way nothing is written anywhere and DIR is left as it was.
"""

from __future__ import annotations

import math
import shutil
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from unittest import mock

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, event, example, given, settings
from hypothesis import strategies as st

from pipeweld.animation import live_server
from pipeweld.animation.scene import build_scene
from pipeweld.config.loading import load_config
from pipeweld.weld.weld_job import run_weld
from pipeweld.weld.weld_outputs import write_weld_outputs
from tests.properties.cli_support import check_ends_well, run_cli, workspace

pytestmark = pytest.mark.filterwarnings("ignore:zmq.eventloop.ioloop:DeprecationWarning")

FILES = ("trajectory.csv", "robot.urdf", "config.yaml")
#: A coarse planner, a fast weld, no verification: the folder in ~1 s.
CHEAP = {"planner.sample_spacing": 0.087, "planner.grid_step": 0.26,
         "weld.travel_speed": 0.05, "weld.dt": 0.2, "verify.enabled": False}


# --------------------------------------------------------------------------- the viewer
@dataclass
class _Window:
    """Stands in for meshcat's server: keeps every command, lowered as it would be sent."""

    commands: list[dict[str, Any]] = field(default_factory=list)

    def send(self, command: Any) -> None:
        self.commands.append(command.lower())


@dataclass
class _Viewer:
    vis: Any
    scene: Any
    window: _Window
    url: str = "http://127.0.0.1:7000/static/"

    def __enter__(self) -> _Viewer:
        return self

    def __exit__(self, *exc: object) -> None:
        pass


class _NoServer:
    """Stands in for the meshcat server process that ``pipeweld animate`` starts."""

    stopped = False

    def stop(self) -> None:
        self.stopped = True


def _live_viewer(cfg, t, q, urdf=None, speed=30.0, max_frames=600, animate_in_browser=True,
                 server=None):
    import meshcat

    window = _Window()
    vis = meshcat.Visualizer(window=window)
    return _Viewer(vis, build_scene(vis, cfg, t, q, urdf, speed, max_frames), window)


def _play(viewer, loop=False, on_frame=None):
    return live_server.play(viewer, loop=False, on_frame=on_frame, sleep=lambda s: None)


def _numbers(data: Any, path: str = "") -> Iterator[tuple[str, float]]:
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _numbers(v, f"{path}/{k}")
    elif isinstance(data, (list, tuple)):
        for v in data:
            yield from _numbers(v, path)
    elif isinstance(data, np.ndarray) and data.dtype.kind == "f":
        yield from ((path, float(v)) for v in data.ravel())
    elif isinstance(data, (float, np.floating)):
        yield path, float(data)


# --------------------------------------------------------------------------- the folder
@pytest.fixture(scope="module")
def weld_folder(tmp_path_factory) -> Path:
    """A `pipeweld weld` output folder, written by the weld job's own writer (no plots)."""
    out = tmp_path_factory.mktemp("weld") / "out"
    result = run_weld(load_config(None, CHEAP), plot_format=None, animation=False)
    write_weld_outputs(result, out)
    return out


def _csv_damage(text: str, how: str, at: int) -> str:
    lines = text.splitlines()
    header, rows = lines[0].split(","), lines[1:]
    row = 1 + at % len(rows)
    used = [header.index(c) for c in ("t", "q1", "q2", "q3", "q4", "q5", "q6")]
    col = used[at % len(used)] if at % 2 else at % len(header)  # one animate reads, or any
    if how in ("nan", "inf", "-inf", "word", "1e300", "empty cell"):
        cells = lines[row].split(",")
        cells[col] = {"word": "abc", "empty cell": ""}.get(how, how)
        lines[row] = ",".join(cells)
    elif how == "drop column":
        drop = header.index(("t", "q1", "q3", "q6")[at % 4])
        lines = [",".join(c for i, c in enumerate(line.split(",")) if i != drop)
                 for line in lines]
    elif how == "reverse rows":
        lines = [lines[0], *reversed(rows)]
    elif how == "repeat a row":
        lines.insert(row, lines[row])
    elif how == "header only":
        lines = lines[:1]
    elif how == "one row":
        lines = lines[:2]
    elif how == "short row":
        lines[row] = ",".join(lines[row].split(",")[:-1])
    elif how == "renamed header":
        lines[0] = lines[0].replace("q2", "joint2")
    return "\n".join(lines) + "\n"


def _urdf_damage(text: str, how: str, at: int) -> str:
    return {
        "not xml": "this is not a URDF",
        "empty robot": '<?xml version="1.0"?>\n<robot name="r"/>\n',
        "not a robot": '<?xml version="1.0"?>\n<sdf version="1.6"/>\n',
        "renamed joint": text.replace('name="joint3"', 'name="joint33"', 1),
        "nan mass": text.replace('<mass value="', '<mass value="nan" x="', 1),
    }[how]


def _yaml_damage(text: str, how: str, at: int) -> str:
    return {
        "duplicate key": text + "robot:\n  density: 1000.0\n",
        "nan": text.replace("density: 1190.0", "density: .nan", 1),
        "broken": text + "robot: [\n",
        "unknown key": text + "extra:\n  key: 1\n",
        "a list": "- robot\n- pipe\n",
    }[how]


SPECIFIC = {
    "trajectory.csv": (_csv_damage, ["nan", "inf", "-inf", "word", "1e300", "empty cell",
                                     "drop column", "reverse rows", "repeat a row",
                                     "header only", "one row", "short row",
                                     "renamed header"]),
    "robot.urdf": (_urdf_damage, ["not xml", "empty robot", "not a robot", "renamed joint",
                                  "nan mass"]),
    "config.yaml": (_yaml_damage, ["duplicate key", "nan", "broken", "unknown key",
                                   "a list"]),
}
GENERIC = ["delete", "empty", "truncate", "garbage", "folder", "latin-1"]


@st.composite
def damages(draw: st.DrawFn) -> dict[str, tuple[str, int]]:
    """Per file, how it is damaged (``keep`` mostly) and where (a seed for the place)."""
    out = {}
    for name in FILES:
        if draw(st.integers(0, 99)) < 55:
            continue
        how = draw(st.sampled_from(GENERIC + SPECIFIC[name][1]))
        out[name] = (how, draw(st.integers(0, 10**6)))
    return out


def _damage(folder: Path, name: str, how: str, at: int) -> None:
    path = folder / name
    data = path.read_bytes()
    if how == "delete":
        path.unlink()
    elif how == "empty":
        path.write_bytes(b"")
    elif how == "truncate":
        path.write_bytes(data[: at % max(1, len(data))])
    elif how == "garbage":
        path.write_bytes(bytes((at * 7919 + i * 104729) % 256 for i in range(512)))
    elif how == "folder":
        path.unlink()
        path.mkdir()
    elif how == "latin-1":
        path.write_bytes(data[:40] + "é ± ³".encode("latin-1") + data[40:])
    else:
        damage, _ = SPECIFIC[name]
        path.write_text(damage(data.decode("utf-8"), how, at), encoding="utf-8")


def _snapshot(folder: Path) -> dict[str, bytes | None]:
    return {p.relative_to(folder).as_posix(): p.read_bytes() if p.is_file() else None
            for p in sorted(folder.rglob("*"))}


OPTIONS = {
    "--speed": [("30", False), ("1000", False), ("0", True), ("-1", True), ("nan", True),
                ("inf", True)],
    "--frames": [("2", False), ("50", False), ("1", True), ("0", True), ("-5", True)],
    "--set": [("robot.density=1500", False), ("robot.density=.nan", True),
              ("robot.link_lengths=[1, 2]", True), ("density=1", True)],
}
OPTION_NAMES = {"--speed": ["--speed"], "--frames": ["--frames"],
                "--set": ["robot.density", "robot.link_lengths", "--set"]}


@st.composite
def animate_cases(draw: st.DrawFn) -> tuple[dict[str, tuple[str, int]], list[str], list[str]]:
    """Damages of the folder, options, and what a refusal of an option must name."""
    args, names = [], []
    for option, values in OPTIONS.items():
        if draw(st.integers(0, 4)) == 0:
            value, bad = draw(st.sampled_from(values))
            args += [option, value]
            if bad:
                names += OPTION_NAMES[option]
    return draw(damages()), args, names


def _animate_ends_well(weld: Path, damage: dict[str, tuple[str, int]], args: list[str],
                       names: list[str], where: str = "folder") -> str:
    with workspace() as ws:
        src = ws.parent.parent / "weld"  # beside the workspace: an input, not an output
        shutil.copytree(weld, src, ignore=shutil.ignore_patterns("plots", "*.html"))
        for name, (how, at) in damage.items():
            _damage(src, name, how, at)
        before = _snapshot(src)
        target = {"folder": src, "missing": src / "nope", "a file": src / "report.md"}[where]
        viewers: list[_Viewer] = []

        def live_viewer(*a, **k):
            viewers.append(_live_viewer(*a, **k))
            return viewers[-1]

        server = _NoServer()
        job = "pipeweld.weld.animate_job"
        with (mock.patch(f"{job}.live_viewer", live_viewer),
              mock.patch(f"{job}.start_server", lambda: server),
              mock.patch(f"{job}.wait_for_browser", lambda viewer, timeout: True),
              mock.patch(f"{job}.play", _play)):
            run = run_cli(["animate", "--from", str(target), "--wait", "0", *args])
        assert server.stopped or not viewers, "animate left its server running"
        assert _snapshot(src) == before, "animate changed its input folder"
        if run.status == 2:
            names = names + [f"--from {where}" if where != "folder" else "--from",
                             *damage, "--from"]
        outcome = check_ends_well(run, "animate", ws, ws.out, lambda out, status: None, names,
                                  writes=False)
        if run.status != 0:
            assert not viewers or run.status == 2
            return outcome
        assert len(viewers) == 1
        bad = [(p, v) for c in viewers[0].window.commands for p, v in _numbers(c)
               if not math.isfinite(v)]
        assert not bad, bad[:5]
        assert "weld time" in run.stdout
        return outcome + (", damaged" if damage else "")


@pytest.mark.slow
@settings(max_examples=50, deadline=None, phases=[Phase.explicit, Phase.generate],
          suppress_health_check=[HealthCheck.too_slow])
@example(case=({}, [], []))  # the folder as written: it plays
@example(case=({"robot.urdf": ("delete", 0), "config.yaml": ("delete", 0)}, [], []))
@example(case=({"trajectory.csv": ("nan", 3)}, [], []))
@example(case=({"config.yaml": ("duplicate key", 0)}, [], []))
@given(case=animate_cases())
def test_every_weld_folder_plays_or_is_refused_in_one_line(weld_folder, case):
    event(_animate_ends_well(weld_folder, *case))


@pytest.mark.parametrize("where", ["missing", "a file"])
def test_from_a_missing_folder_or_a_file_is_refused_in_one_line(weld_folder, where):
    assert _animate_ends_well(weld_folder, {}, [], ["--from"], where) == "exit 2"
