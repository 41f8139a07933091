"""Tests of animation.live_server: a localhost-only server, the live viewer, `pipeweld animate`.

The live-viewer test watches the server's page in headless Chromium; it skips
only where no browser can be installed, and fails instead with CI=true.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from pipeweld import cli
from pipeweld.animation import live_server as meshcat_server
from pipeweld.cli import main
from pipeweld.files import csv_text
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


@pytest.fixture
def weld_dir(tmp_path, paper_cfg, paper_urdf) -> Path:
    """A folder like `pipeweld weld` writes: trajectory.csv, robot.urdf, config.yaml."""
    t = np.linspace(0.0, 600.0, 601)
    q = synthetic_q(t)
    header = ["t"] + [f"q{i}" for i in range(1, 7)]
    (tmp_path / "trajectory.csv").write_text(csv_text(header, [t, *q.T]))
    (tmp_path / "robot.urdf").write_text(paper_urdf)
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(paper_cfg.to_dict()))
    return tmp_path


def test_animate_from_dir_plays_once_and_stops_the_server(weld_dir, monkeypatch, capsys):
    started = []
    real = meshcat_server.start_server
    monkeypatch.setattr(cli, "start_server", lambda: started.append(real()) or started[-1])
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


def _children(pid: int) -> set[int]:
    kids: set[int] = set()
    for task in Path(f"/proc/{pid}/task").iterdir():
        text = (task / "children").read_text().split()
        kids.update(int(v) for v in text)
    return kids


def test_ctrl_c_stops_a_looping_animation_and_its_server(weld_dir):
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "pipeweld.cli",
            "animate",
            "--from",
            str(weld_dir),
            "--loop",
            "--wait",
            "0",
            "--speed",
            "300",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
    )
    try:
        lines = []
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            line = proc.stdout.readline()
            lines.append(line)
            if "plays in" in line or not line:
                break
        assert "Ctrl-C stops" in lines[-1], lines
        kids = _children(proc.pid)
        assert kids, "no meshcat server process"
        time.sleep(1.0)  # mid-playback
        proc.send_signal(signal.SIGINT)
        status = proc.wait(15.0)
        err = proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert status == 130, err
    assert "interrupted" in err
    for pid in kids:
        assert not Path(f"/proc/{pid}").exists(), f"server {pid} still running"


def _gone(pid: int) -> bool:
    """True when the process has exited (absent, or a zombie waiting for its reaper)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] == "Z"
    except (FileNotFoundError, ProcessLookupError):
        return True


def test_server_exits_when_the_animate_process_is_killed(weld_dir):
    proc = subprocess.Popen(
        [sys.executable, "-m", "pipeweld.cli", "animate", "--from", str(weld_dir), "--wait", "60"],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
        cwd=ROOT,
    )
    try:
        for line in proc.stdout:
            if "meshcat viewer:" in line:
                break
        kids = _children(proc.pid)
        assert kids
        proc.kill()  # SIGKILL: no cleanup can run in the animate process
        proc.wait(10.0)
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and not all(_gone(pid) for pid in kids):
            time.sleep(0.1)
        assert all(_gone(pid) for pid in kids), f"server {kids} outlived its parent"
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        for pid in kids if "kids" in locals() else ():
            if not _gone(pid):
                os.kill(pid, signal.SIGKILL)  # do not leave an orphan server behind
