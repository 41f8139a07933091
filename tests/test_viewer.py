"""Tests of pipeweld.viewer: frames, bead, geometry, the static HTML, the live server, the CLI.

The browser tests open animation.html in headless Chromium (Debian's chromium,
driven by Playwright). They skip only where no browser can be installed; with
CI=true they fail instead.
"""

from __future__ import annotations

import base64
import io
import json
import math
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import umsgpack
import yaml

from pipeweld import viewer
from pipeweld.cli import main
from pipeweld.config import Config
from pipeweld.description import render_robot_urdf
from pipeweld.exceptions import ConfigError
from pipeweld.kinematics import forward_kinematics
from pipeweld.writers import csv_text

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.filterwarnings("ignore:zmq.eventloop.ioloop:DeprecationWarning")


# --------------------------------------------------------------------------- fixtures
def synthetic_q(t: np.ndarray, height: float = 3.45) -> np.ndarray:
    """A smooth made-up joint trajectory (N, 6), one slow cycle over t."""
    s = (t - t[0]) / (t[-1] - t[0])
    q = np.empty((t.size, 6))
    q[:, 0] = height
    q[:, 1] = 1.2 + 0.3 * np.sin(2 * np.pi * s)
    q[:, 2] = -1.0 + 0.4 * np.sin(2 * np.pi * s)
    q[:, 3] = -1.2 + 0.5 * np.cos(2 * np.pi * s)
    q[:, 4] = -1.5 + 2 * np.pi * s
    q[:, 5] = -0.5 + 0.3 * np.sin(4 * np.pi * s)
    return q


@pytest.fixture(scope="module")
def paper_weld(paper_cfg: Config):
    """The paper's weld, planned and timed (no dynamics): t [s], phi [rad], q."""
    from pipeweld.planner import plan_weld_path
    from pipeweld.timing import time_law_from_config
    from pipeweld.weld import joint_trajectory

    law = time_law_from_config(paper_cfg)
    path = plan_weld_path(paper_cfg)
    joints = joint_trajectory(path.joint_path, law, law.sample_times(paper_cfg.weld.dt))
    return joints.t, joints.phi, joints.q


@pytest.fixture(scope="module")
def paper_urdf(paper_cfg: Config) -> str:
    return render_robot_urdf(paper_cfg)


@pytest.fixture(scope="module")
def paper_html(paper_cfg: Config, paper_weld, paper_urdf) -> str:
    t, _, q = paper_weld
    return viewer.animation_html(paper_cfg, t, q, paper_urdf)


def decoded_commands(html: str) -> list[dict]:
    """The meshcat commands packed in an animation HTML, decoded with msgpack."""
    match = re.search(r"var commands = (\[.*?\]);", html, re.S)
    assert match is not None
    return [umsgpack.unpackb(base64.b64decode(c)) for c in json.loads(match.group(1))]


# --------------------------------------------------------------------------- frames
def test_resample_caps_frames_and_interpolates_exactly():
    t = np.linspace(5.0, 650.0, 6451)
    rng = np.random.default_rng(7)
    a, b = rng.normal(size=6), rng.normal(size=6)
    q = a + np.outer(t, b)  # linear in t: linear interpolation is exact
    frames = viewer.resample_frames(t, q, max_frames=600, speed=30.0)
    assert frames.q.shape == (600, 6)
    assert frames.weld_time[0] == t[0] and frames.weld_time[-1] == t[-1]
    np.testing.assert_allclose(frames.q, a + np.outer(frames.weld_time, b), rtol=0, atol=1e-9)
    np.testing.assert_allclose(frames.playback_time, (frames.weld_time - 5.0) / 30.0, atol=1e-12)
    assert frames.playback_time[-1] == pytest.approx(645.0 / 30.0, rel=1e-12)
    short = viewer.resample_frames(t[:50], q[:50], max_frames=600)
    np.testing.assert_allclose(short.q, q[:50], atol=1e-12)  # fewer samples than the cap


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"speed": 0.0}, "speed"),
        ({"speed": float("nan")}, "speed"),
        ({"max_frames": 1}, "frames"),
        ({"max_frames": 2.5}, "frames"),
    ],
)
def test_resample_rejects_bad_settings(kwargs, field):
    t = np.linspace(0.0, 1.0, 10)
    with pytest.raises(ConfigError) as err:
        viewer.resample_frames(t, synthetic_q(t), **kwargs)
    assert err.value.field == field


def test_resample_rejects_bad_trajectories():
    t = np.linspace(0.0, 1.0, 10)
    with pytest.raises(ConfigError, match="q"):
        viewer.resample_frames(t, synthetic_q(t)[:, :5])
    with pytest.raises(ConfigError, match="increasing"):
        viewer.resample_frames(t[::-1], synthetic_q(t))
    bad = synthetic_q(t)
    bad[3, 2] = np.inf
    with pytest.raises(ConfigError, match="finite"):
        viewer.resample_frames(t, bad)


# --------------------------------------------------------------------------- bead
def test_bead_follows_the_seam_angle_of_the_time_law(paper_cfg, paper_weld):
    t, phi, q = paper_weld
    bead = viewer.bead_segments(paper_cfg, t, q)
    sweep = 2 * np.pi + paper_cfg.weld.overlap
    assert bead.angle.size == math.ceil(sweep / viewer.BEAD_SEGMENT - 1e-9)
    assert bead.length * bead.angle.size == pytest.approx(sweep, rel=1e-6)
    # Independent: a segment appears at the first sample where the law's phi passed its end.
    ends = bead.length * np.arange(1, bead.angle.size + 1)
    expected = t[np.searchsorted(np.abs(phi - phi[0]), ends - 1e-7)]
    np.testing.assert_allclose(bead.appear_weld_time, expected, atol=1.01 * paper_cfg.weld.dt)
    np.testing.assert_allclose(bead.angle, phi[0] + ends - 0.5 * bead.length, atol=1e-6)
    assert np.all(np.diff(bead.appear_weld_time) >= 0.0)
    assert bead.appear_weld_time[-1] == pytest.approx(t[-1], abs=paper_cfg.weld.dt)


def test_bead_of_a_clockwise_sweep_runs_backward(paper_cfg):
    t = np.linspace(0.0, 10.0, 201)
    q = synthetic_q(t)
    fwd = viewer.bead_segments(paper_cfg, t, q)
    # Reverse the motion in time: the same sweep in the other direction.
    back = viewer.bead_segments(paper_cfg, t, q[::-1])
    assert back.angle.size == fwd.angle.size
    assert back.length == pytest.approx(fwd.length, rel=1e-12)


def test_a_still_robot_lays_no_bead(paper_cfg, paper_urdf):
    t = np.linspace(0.0, 10.0, 11)
    q = np.tile(synthetic_q(t)[:1], (11, 1))
    bead = viewer.bead_segments(paper_cfg, t, q)
    assert bead.angle.size == 0 and bead.appear_weld_time.size == 0
    html = viewer.animation_html(paper_cfg, t, q, paper_urdf)
    assert not any("/bead/" in c["path"] for c in decoded_commands(html))


# --------------------------------------------------------------------------- robot geometry
def test_markers_sit_on_the_closed_form_joints_and_tip(paper_cfg, paper_urdf):
    robot = viewer.robot_geometry(paper_urdf)
    rng = np.random.default_rng(11)
    q = rng.uniform(-np.pi, np.pi, size=(5, 6))
    q[:, 0] = 3.45 + rng.uniform(-0.5, 0.5, size=5)
    poses = viewer.geometry_poses(robot, q)
    joints = forward_kinematics(q, paper_cfg.robot.lengths).joint_positions_in_world
    kinds = [kind for _, _, kind in robot.markers]
    assert kinds == ["joint"] * 5 + ["tip"]
    for k, (i, local, _) in enumerate(robot.markers):
        world = poses[:, i] @ local
        np.testing.assert_allclose(world[:, 0, 3], joints[:, k, 0], atol=1e-9)
        np.testing.assert_allclose(world[:, 1, 3], 0.0, atol=1e-9)
        np.testing.assert_allclose(world[:, 2, 3], joints[:, k, 1], atol=1e-9)
    # Every link box is centred between its two joints.
    for k in range(5):
        i = robot.names.index(f"link{k + 2}_0")
        mid = 0.5 * (joints[:, k] + joints[:, k + 1])
        np.testing.assert_allclose(poses[:, i, [0, 2], 3], mid, atol=1e-9)


# --------------------------------------------------------------------------- static HTML
def test_html_is_self_contained_and_small(paper_html):
    size = len(paper_html.encode("utf-8"))
    assert size <= 5_000_000, f"{size} bytes"
    assert not re.search(r"<script[^>]*\bsrc\s*=", paper_html, re.I)
    assert not re.search(r"<link\b", paper_html, re.I)
    assert not re.search(r"<(img|iframe|audio|video|source)\b[^>]*\bsrc\s*=", paper_html, re.I)
    urls = set(re.findall(r"https?://[^\s\"'<>)\\]+", paper_html))
    # Only XML namespace names (identifiers, never loaded) may appear.
    assert urls <= {"http://www.w3.org/1999/xhtml", "http://www.w3.org/2000/svg"}, urls
    assert not re.search(r"\b(fetch|importScripts)\(\s*[\"']https?:", paper_html)


def test_html_animation_holds_the_resampled_robot_motion(paper_cfg, paper_weld, paper_html):
    t, _, q = paper_weld
    commands = decoded_commands(paper_html)
    assert commands[-1]["type"] == "set_animation"  # after every object it animates
    clips = {a["path"]: a["clip"] for a in commands[-1]["animations"]}
    link3 = clips["/meshcat/pipeweld/robot/link3_0"]
    track = next(tr for tr in link3["tracks"] if tr["name"] == ".position")
    assert len(track["keys"]) == viewer.MAX_FRAMES
    times = np.array([k["time"] for k in track["keys"]]) / link3["fps"]
    np.testing.assert_allclose(times[-1], (t[-1] - t[0]) / viewer.DEFAULT_SPEED, rtol=1e-6)
    frames = viewer.resample_frames(t, q)
    joints = forward_kinematics(frames.q, paper_cfg.robot.lengths).joint_positions_in_world
    mid = 0.5 * (joints[:, 1] + joints[:, 2])  # link 3 runs from joint 3 to joint 4
    pos = np.array([k["value"] for k in track["keys"]])
    np.testing.assert_allclose(pos[:, [0, 2]], mid, atol=2e-5)  # packed as float32
    bead = [p for p in clips if "/bead/" in p]
    assert len(bead) == 180
    first = clips[bead[0]]["tracks"][0]
    assert first["name"] == ".visible"
    assert [k["value"] for k in first["keys"]] == [False, True]


def test_write_animation_writes_the_html(tmp_path, paper_cfg, paper_urdf):
    t = np.linspace(0.0, 60.0, 121)
    path = tmp_path / "animation.html"
    out = viewer.write_animation(path, paper_cfg, t, synthetic_q(t), paper_urdf)
    text = Path(out).read_text(encoding="utf-8")
    assert text.startswith("<!DOCTYPE html>")
    assert len(decoded_commands(text)) > 180
    assert list(tmp_path.iterdir()) == [tmp_path / "animation.html"]  # no temporary left


# --------------------------------------------------------------------------- browser
def _browser_or_skip() -> None:
    reason = None
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        reason = "the playwright package is not installed (pip install -e '.[dev]')"
    if reason is None and not os.path.exists(viewer.CHROMIUM):
        reason = f"no {viewer.CHROMIUM} (apt-get install chromium)"
    if reason is not None:
        if os.environ.get("CI", "").lower() == "true":
            pytest.fail(f"browser test cannot run in CI: {reason}")
        pytest.skip(reason)


def _pixels(png: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def _masks(img: np.ndarray) -> dict[str, np.ndarray]:
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return {
        "pipe": (b > 150) & (b - r > 80) & (b - g > 40),
        "robot": (r > 180) & (g > 90) & (g < 210) & (b < 90) & (r - g > 30),
        "bead": (r > 150) & (g < 70) & (b < 70),
    }


@pytest.mark.browser
def test_html_plays_in_headless_chromium(tmp_path, paper_html):
    _browser_or_skip()
    html = tmp_path / "animation.html"
    html.write_text(paper_html, encoding="utf-8")
    requests: list[str] = []
    errors: list[str] = []
    shots = {}
    with viewer.chromium_page(html.as_uri(), 960, 640) as page:
        page.on("request", lambda r: requests.append(r.url))
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.wait_for_function("window.pipeweld && viewer.animator.actions.length > 0")
        end = page.evaluate("window.pipeweld.weld_end")
        for name, weld_time in (("start", 0.0), ("middle", 0.5 * end), ("end", end)):
            page.evaluate(f"window.pipeweld.seek({weld_time!r})")
            page.wait_for_timeout(250)
            assert page.evaluate("window.pipeweld.weldTime()") == pytest.approx(weld_time, abs=0.5)
            caption = page.inner_text("#pipeweld-caption")
            assert f"weld time {weld_time:.1f} s" in caption
            shots[name] = page.screenshot(path=str(tmp_path / f"{name}.png"))
    assert errors == []
    assert requests == [], requests  # listened after the load: nothing else is fetched
    images = {k: _pixels(v) for k, v in shots.items()}
    masks = {k: _masks(v) for k, v in images.items()}
    for name, img in images.items():
        assert img.std() > 10.0, f"{name} screenshot is blank"
        assert masks[name]["pipe"].sum() > 2000, f"no pipe blue in {name}"
        assert masks[name]["robot"].sum() > 500, f"no robot orange in {name}"
    moved = (masks["start"]["robot"] ^ masks["middle"]["robot"]).sum()
    assert moved > 500, f"robot pixels changed by {moved} only between start and middle"
    assert masks["start"]["bead"].sum() < 5  # no bead before the weld
    assert masks["end"]["bead"].sum() > masks["middle"]["bead"].sum() > 5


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
    server = viewer.start_server()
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
    _browser_or_skip()
    t = np.linspace(0.0, 60.0, 121)
    shots = []
    with (
        viewer.live_viewer(paper_cfg, t, synthetic_q(t), paper_urdf, 60.0, 50, False) as lv,
        viewer.chromium_page(lv.url, 640, 480) as page,
    ):
        assert viewer.wait_for_browser(lv, 20.0)
        page.wait_for_function("viewer.scene_tree.find(['meshcat', 'pipeweld']) !== undefined")
        page.wait_for_timeout(500)
        shots.append(_masks(_pixels(page.screenshot()))["robot"])

        def halfway(weld_time: float) -> None:
            if len(shots) == 1 and weld_time >= 30.0:  # the synthetic motion is periodic
                page.wait_for_timeout(300)
                shots.append(_masks(_pixels(page.screenshot()))["robot"])

        assert viewer.play(lv, on_frame=halfway) == 50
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
    real = viewer.start_server
    monkeypatch.setattr(viewer, "start_server", lambda: started.append(real()) or started[-1])
    start = time.monotonic()
    status = main(["animate", "--from", str(weld_dir), "--wait", "0", "--speed", "600"])
    elapsed = time.monotonic() - start
    out = capsys.readouterr().out
    assert status == 0, out
    assert "http://127.0.0.1:" in out
    assert "weld time 600.0 s plays in 1.0 s (600x, 600 frames)" in out
    assert "weld time   600.0 s of 600.0 s" in out
    assert elapsed < 20.0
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
        [sys.executable, "-m", "pipeweld.cli", "animate", "--from", str(weld_dir), "--loop",
         "--wait", "0", "--speed", "300"],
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


# --------------------------------------------------------------------------- parity with meshcat
_UUID = re.compile(r"^[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}$", re.I)


def _same(a, b, where="") -> None:
    """Assert two decoded meshcat commands are equal (floats to float32, uuids ignored)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), where
        for k in a:
            _same(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _same(x, y, f"{where}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert b == pytest.approx(a, rel=1e-6, abs=1e-6), where
    elif isinstance(a, str) and _UUID.match(a):
        assert isinstance(b, str) and _UUID.match(b), where
    elif isinstance(a, bytes):  # packed arrays (float32 already)
        assert a == b, where
    else:
        assert a == b, where


def test_recorded_scene_equals_meshcat_servers_static_html(paper_cfg, paper_urdf):
    """The HTML's commands are those meshcat's own server returns for static_html()."""
    import contextlib

    import meshcat

    t = np.linspace(0.0, 30.0, 61)
    q = synthetic_q(t)
    ours = decoded_commands(viewer.animation_html(paper_cfg, t, q, paper_urdf, max_frames=20))
    server = viewer.start_server()
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            vis = meshcat.Visualizer(zmq_url=server.zmq_url)
        scene = viewer.build_scene(vis, paper_cfg, t, q, paper_urdf, max_frames=20)
        vis.set_animation(scene.animation, play=True, repetitions=1)
        html = vis.static_html()
    finally:
        server.stop()
    blobs = re.findall(r'fetch\("data:application/octet-binary;base64,([^"]*)"\)', html)
    theirs = [umsgpack.unpackb(base64.b64decode(b)) for b in blobs]
    assert len(theirs) == len(ours) > 200

    def key(c):
        return (c["type"] == "set_animation", c["path"], c["type"], str(c.get("property")))

    for a, b in zip(sorted(theirs, key=key), sorted(ours, key=key), strict=True):
        _same(a, b, f"{a['type']} {a['path']}")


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
