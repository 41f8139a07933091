"""Tests of animation.live_server: a localhost-only server, the live viewer, `pipeweld animate`.

The live-viewer test watches the server's page in headless Chromium; it skips
only where no browser can be installed, and fails instead with CI=true.

The signal tests run `pipeweld animate` as a child process whose SIGINT is set
explicitly (to its default, or to ignored where the test is about that), so they
do not depend on how pytest itself was started: a background job of a
non-interactive shell inherits SIGINT ignored, and so would its children. They
send the signal when the child's output marks a moment, wait at most 5 s for the
exit (a deadline that fails only on a hang; no test here asserts how long
anything took) and then look for any process left of the run.
"""

from __future__ import annotations

import contextlib
import functools
import os
import select
import signal
import subprocess
import sys
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import yaml

from pipeweld.animation import live_server as meshcat_server
from pipeweld.cli import main
from pipeweld.outputs.text_formats import csv_text
from pipeweld.weld import animate_job
from tests.browser_support import chromium_page
from tests.viewer_support import browser_or_skip, colour_masks, png_pixels, synthetic_q

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.filterwarnings("ignore:zmq.eventloop.ioloop:DeprecationWarning")


# --------------------------------------------------------------------------- live server
def _listening_addresses(port: int) -> set[str]:
    """Local addresses (hex, as in /proc/net/tcp) listening on a TCP port."""
    found = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        if not os.path.exists(table):
            continue
        for line in Path(table).read_text().splitlines()[1:]:
            local, state = line.split()[1], line.split()[3]
            address, hex_port = local.rsplit(":", 1)
            if state == "0A" and int(hex_port, 16) == port:
                found.add(address)
    return found


def test_server_listens_on_localhost_only_and_stops():
    server = meshcat_server.start_server()
    try:
        assert server.web_url.startswith("http://127.0.0.1:")
        assert server.zmq_url.startswith("tcp://127.0.0.1:")
        for url in (server.web_url, server.zmq_url):
            port = int(url.rsplit(":", 1)[1].split("/")[0])
            assert _listening_addresses(port) == {"0100007F"}, url  # 127.0.0.1, nothing else
    finally:
        server.stop()
    assert server.process.poll() is not None


@pytest.mark.browser
def test_live_viewer_plays_in_headless_chromium(paper_cfg, paper_urdf):
    """The Jupyter/CLI path: a browser on the live server sees the robot move frame by frame."""
    browser_or_skip()
    t = np.linspace(0.0, 60.0, 121)
    shots = []
    with (
        meshcat_server.live_viewer(paper_cfg, t, synthetic_q(t), paper_urdf, 60.0, 50, False) as lv,
        chromium_page(lv.url, 640, 480) as page,
    ):
        assert meshcat_server.wait_for_browser(lv, 20.0)
        page.wait_for_function("viewer.scene_tree.find(['meshcat', 'pipeweld']) !== undefined")
        page.wait_for_timeout(500)
        shots.append(colour_masks(png_pixels(page.screenshot()))["robot"])

        def halfway(weld_time: float) -> None:
            if len(shots) == 1 and weld_time >= 30.0:  # the synthetic motion is periodic
                page.wait_for_timeout(300)
                shots.append(colour_masks(png_pixels(page.screenshot()))["robot"])

        assert meshcat_server.play(lv, on_frame=halfway) == 50
    assert lv.server.process.poll() is not None
    assert shots[0].sum() > 200 and shots[1].sum() > 200
    assert (shots[0] ^ shots[1]).sum() > 200


@pytest.fixture(scope="module")
def weld_dir(tmp_path_factory, paper_cfg, paper_urdf) -> Path:
    """A folder like `pipeweld weld` writes: trajectory.csv, robot.urdf, config.yaml.

    A 600 s weld; shared by the module's tests, which only read it.
    """
    folder = tmp_path_factory.mktemp("weld")
    t = np.linspace(0.0, 600.0, 601)
    q = synthetic_q(t)
    header = ["t"] + [f"q{i}" for i in range(1, 7)]
    (folder / "trajectory.csv").write_text(csv_text(header, [t, *q.T]))
    (folder / "robot.urdf").write_text(paper_urdf)
    (folder / "config.yaml").write_text(yaml.safe_dump(paper_cfg.to_dict()))
    return folder


def test_animate_from_dir_plays_once_and_stops_the_server(weld_dir, monkeypatch, capsys):
    started = []
    real = meshcat_server.start_server
    monkeypatch.setattr(animate_job, "start_server", lambda: started.append(real()) or started[-1])
    status = main(["animate", "--from", str(weld_dir), "--wait", "0", "--speed", "600"])
    out = capsys.readouterr().out
    assert status == 0, out
    assert "http://127.0.0.1:" in out
    assert "weld time 600.0 s plays in 1.0 s (600x, 600 frames)" in out
    assert "weld time   600.0 s of 600.0 s" in out
    assert len(started) == 1 and started[0].process.poll() is not None


@pytest.mark.parametrize(
    ("argv", "field"),
    [
        (["--speed", "0"], "--speed"),
        (["--frames", "1"], "--frames"),
        (["--wait", "-1"], "--wait"),
    ],
)
def test_animate_rejects_bad_options(weld_dir, capsys, argv, field):
    assert main(["animate", "--from", str(weld_dir), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("pipeweld animate: error:") and field in err
    assert len(err.splitlines()) == 1


def test_animate_from_missing_dir_is_one_line(tmp_path, capsys):
    assert main(["animate", "--from", str(tmp_path / "nope")]) == 2
    assert "--from" in capsys.readouterr().err


# --------------------------------------------------------------------------- signals
#: The environment variable that marks every process of one signal test's run (the
#: child and whatever it starts), so that a survivor is found however it was reparented.
_RUN_MARK = "PIPEWELD_SIGNAL_TEST_RUN"

#: Written on stdout when the scene's first command goes to the server: the program
#: prints nothing between "meshcat scene ..." and the stage's end, and the sending
#: follows the meshcat import and the scene's computation (about 0.3 s together).
_SCENE_SENDING = "<the scene's first command>"

#: `python -m pipeweld.cli` with meshcat's sender wrapped to write _SCENE_SENDING once.
_MARKED_CLI = f"""
import runpy
from meshcat.visualizer import ViewerWindow
_send = ViewerWindow.send
def _send_marked(self, command):
    if not getattr(ViewerWindow, "_marked", False):
        ViewerWindow._marked = True
        print({_SCENE_SENDING!r}, end="", flush=True)
    return _send(self, command)
ViewerWindow.send = _send_marked
runpy.run_module("pipeweld.cli", run_name="__main__", alter_sys=True)
"""


@dataclass
class _Animate:
    """A `pipeweld animate` child process started with a given SIGINT disposition.

    Attributes:
        proc: the child.
        mark: the value of ``_RUN_MARK`` in its environment (and its children's).
        out: what it wrote on stdout so far.
    """

    proc: subprocess.Popen[bytes]
    mark: str
    out: bytearray

    @classmethod
    def start(
        cls, weld_dir: Path, argv: list[str], sigint: signal.Handlers, marked: bool = False
    ) -> _Animate:
        """Start ``pipeweld animate --from weld_dir *argv`` with SIGINT at ``sigint``.

        ``marked`` runs it with meshcat's sender wrapped to write _SCENE_SENDING.
        """
        mark = uuid.uuid4().hex
        cli_ = ["-c", _MARKED_CLI] if marked else ["-m", "pipeweld.cli"]
        proc = subprocess.Popen(
            [sys.executable, *cli_, "animate", "--from", str(weld_dir), *argv],
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            cwd=ROOT,
            env={**os.environ, _RUN_MARK: mark},
            # SIGINT as the test says, not as pytest inherited it (exec keeps SIG_DFL/SIG_IGN)
            preexec_fn=functools.partial(signal.signal, signal.SIGINT, sigint),
        )
        return cls(proc, mark, bytearray())

    def read_until(self, text: str, start: int = 0, timeout: float = 120.0) -> int:
        """Read stdout until ``text`` appears at or after ``start``; return the index after it.

        Args:
            text: what to wait for (a line need not be complete: a stage prints
                ``name ...`` before it runs and its time after).
            start: where in :attr:`out` to look from [bytes].
            timeout: the deadline [s]; generous, it fails only when the child hangs.
        """
        marker = text.encode()
        fd = self.proc.stdout.fileno()  # type: ignore[union-attr]
        deadline = time.monotonic() + timeout
        while (found := self.out.find(marker, start)) < 0:
            left = deadline - time.monotonic()
            ready, _, _ = select.select([fd], [], [], max(left, 0.0))
            if not ready:
                pytest.fail(f"no {text!r} within {timeout} s: {bytes(self.out)!r}")
            chunk = os.read(fd, 65536)
            if not chunk:
                pytest.fail(f"exit {self.proc.wait()} before {text!r}: {bytes(self.out)!r}")
            self.out += chunk
        return found + len(marker)

    def server_tree(self, timeout: float = 120.0) -> set[int]:
        """Wait for the child's first child process (the server); return all below the child."""
        deadline = time.monotonic() + timeout
        while not (tree := _descendants(self.proc.pid)):
            if time.monotonic() > deadline or self.proc.poll() is not None:
                pytest.fail(f"no meshcat server process: {bytes(self.out)!r}")
            time.sleep(0.002)
        return tree

    def stop(self, signum: int) -> tuple[int, str, str]:
        """Send ``signum`` and wait at most 5 s for the exit; return status, stdout, stderr."""
        self.proc.send_signal(signum)
        try:
            out, err = self.proc.communicate(timeout=5.0)
        except subprocess.TimeoutExpired:
            pytest.fail(f"still running 5 s after signal {signum}: {bytes(self.out)!r}")
        return self.proc.returncode, (self.out + out).decode(), err.decode()

    def survivors(self) -> set[int]:
        """The live processes (zombies excepted) that carry this run's mark."""
        found = set()
        needle = f"{_RUN_MARK}={self.mark}".encode()
        for entry in Path("/proc").iterdir():
            if entry.name.isdigit() and not _gone(int(entry.name)):
                try:
                    if needle in (entry / "environ").read_bytes().split(b"\0"):
                        found.add(int(entry.name))
                except OSError:  # exited meanwhile, or not ours to read
                    continue
        return found

    def clean_up(self) -> None:
        """Kill what is left of the run (after a failure), so that no test leaves an orphan."""
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.communicate()
        for pid in self.survivors():
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)


def _descendants(pid: int) -> set[int]:
    """The processes below ``pid`` in the process tree (children, their children, ...)."""
    found: set[int] = set()
    todo = [pid]
    while todo:
        parent = todo.pop()
        for task in Path(f"/proc/{parent}/task").glob("*"):
            try:
                kids = {int(v) for v in (task / "children").read_text().split()}
            except OSError:  # the task ended meanwhile
                continue
            todo.extend(kids - found)
            found |= kids
    return found


def _gone(pid: int) -> bool:
    """True when the process has exited (absent, or a zombie waiting for its reaper)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] == "Z"
    except (FileNotFoundError, ProcessLookupError):
        return True


@dataclass(frozen=True)
class _Moment:
    """A moment of `pipeweld animate` to signal at.

    Attributes:
        argv: the options after ``--from DIR``.
        marker: the stdout text that marks the moment.
        marked: run the child with _SCENE_SENDING written (see _MARKED_CLI).
        server_starting: the moment is the server's start: after the marker, wait
            for its process to appear (the signal then finds it starting).
        interrupts_stage: the stage line must end in " failed" right after the marker.
        then_absent: text that must not follow the marker (the run was still in that phase).
    """

    argv: tuple[str, ...]
    marker: str
    marked: bool = False
    server_starting: bool = False
    interrupts_stage: bool = False
    then_absent: str = ""


_WAIT = ("--wait", "60")
_PLAY = ("--wait", "0", "--speed", "600")  # 600 frames, a second at least
_LOOP = ("--wait", "0", "--speed", "6000", "--frames", "60", "--loop")  # short passes
_PROGRESS = " s of 600.0 s"  # the progress lines of the playback, every 10 % of the weld
_END_OF_PASS = "weld time   600.0 s of 600.0 s"  # the last frame's line; the rewind follows

#: The moments, each by what `pipeweld animate` prints right before it.
_MOMENTS = {
    # start_server: the server process forked, its URLs not read yet (about 0.5 s)
    "server-start": _Moment(_WAIT, "[pipeweld] meshcat server ...", False, True, True),
    # build_scene: the URDF's meshes, the pipe and the bead's nodes going to the server
    "scene-sent": _Moment(_WAIT, _SCENE_SENDING, True, False, True),
    # wait_for_browser: nobody opens the URL in the 60 s of --wait
    "browser-wait": _Moment(_WAIT, "[pipeweld] meshcat viewer: ", then_absent="plays in"),
    # play: the first progress line, at 10 % of the weld time; 90 % of the frames to go
    "mid-playback": _Moment(_PLAY, _PROGRESS, then_absent=_END_OF_PASS),
    # play(loop=True): the first pass's last frame; the bead is hidden again next
    "loop-rewind": _Moment(_LOOP, _END_OF_PASS),
}

_SIGNALS = {
    "SIGINT": (signal.SIGINT, 130, "pipeweld animate: interrupted"),
    "SIGTERM": (signal.SIGTERM, 143, "pipeweld animate: terminated"),
}


@pytest.mark.parametrize("moment", list(_MOMENTS))
@pytest.mark.parametrize("name", list(_SIGNALS))
def test_a_signal_stops_animate_and_its_server_at_any_moment(weld_dir, name, moment):
    """SIGINT (Ctrl-C) exits 130, SIGTERM 143, within 5 s, with no meshcat server left."""
    signum, status, message = _SIGNALS[name]
    when = _MOMENTS[moment]
    run = _Animate.start(weld_dir, list(when.argv), signal.SIG_DFL, when.marked)
    try:
        run.read_until(when.marker)
        tree = run.server_tree(timeout=120.0 if when.server_starting else 0.0)
        code, out, err = run.stop(signum)
        left = run.survivors() | {pid for pid in tree if not _gone(pid)}
    finally:
        run.clean_up()
    assert (code, err.strip().splitlines()[-1:]) == (status, [message]), (out, err)
    assert "Traceback" not in err, err
    assert not left, f"left running: {left}"
    after = out[out.index(when.marker) + len(when.marker) :]
    assert not when.interrupts_stage or after.startswith(" failed\n"), out
    assert not when.then_absent or when.then_absent not in after, out


def test_an_inherited_ignored_sigint_stays_ignored_and_sigterm_stops_it(weld_dir):
    """The Unix convention: started with SIGINT ignored (`nohup`, `cmd &` in a script),
    `pipeweld animate` ignores Ctrl-C; SIGTERM stops such a run (exit 143)."""
    run = _Animate.start(weld_dir, list(_LOOP), signal.SIG_IGN)
    try:
        end = run.read_until(_PROGRESS)  # playing
        tree = _descendants(run.proc.pid)
        run.proc.send_signal(signal.SIGINT)
        end = run.read_until(_END_OF_PASS, end)  # still playing: pass 1 ends,
        run.read_until(_END_OF_PASS, end)  # and all of pass 2 plays
        assert run.proc.poll() is None
        code, out, err = run.stop(signal.SIGTERM)
        left = run.survivors() | {pid for pid in tree if not _gone(pid)}
    finally:
        run.clean_up()
    assert code == 143, (out, err)
    assert "interrupted" not in err and "terminated" in err, err
    assert tree and not left, (tree, left)


def test_server_exits_when_the_animate_process_is_killed(weld_dir):
    """SIGKILL leaves no cleanup to the animate process: the server notices and exits."""
    run = _Animate.start(weld_dir, list(_WAIT), signal.SIG_DFL)
    try:
        run.read_until("meshcat viewer:")
        kids = _descendants(run.proc.pid)
        assert kids
        run.proc.kill()
        run.proc.communicate(timeout=10.0)
        deadline = time.monotonic() + 10.0  # the server looks at its parent every 0.5 s
        while time.monotonic() < deadline and not all(_gone(pid) for pid in kids):
            time.sleep(0.1)
        assert all(_gone(pid) for pid in kids), f"server {kids} outlived its parent"
    finally:
        run.clean_up()
