"""Tests of animation.html_page: a self-contained page, its file, its playback, meshcat parity.

The browser test opens the page in headless Chromium; it skips only where no
browser can be installed, and fails instead with CI=true.
"""

from __future__ import annotations

import base64
import io
import re
from pathlib import Path

import numpy as np
import pytest
import umsgpack

from pipeweld.animation.html_page import animation_html, pack_command, write_animation
from pipeweld.animation.live_server import start_server
from pipeweld.animation.scene import build_scene
from tests.browser_support import chromium_page
from tests.viewer_support import (
    browser_or_skip,
    colour_masks,
    decoded_commands,
    png_pixels,
    synthetic_q,
)

pytestmark = pytest.mark.filterwarnings("ignore:zmq.eventloop.ioloop:DeprecationWarning")


# --------------------------------------------------------------------------- static HTML


def test_pack_command_renames_id_values_and_rounds_floats_to_single_precision():
    command = {
        "uuid": "a",  # a value: renamed
        "a": ["a", ("b", 1.1), {"a": "c"}],  # the key "a" is a name, never an id
        "n": [None, True, 3, -40, 2**40, b"raw"],
        "m": np.float64(0.1),
    }
    back = umsgpack.unpackb(pack_command(command, {"a": "A", "b": "B"}))
    single = [float(np.float32(x)) for x in (1.1, 0.1)]
    assert back == {
        "uuid": "A",
        "a": ["A", ["B", single[0]], {"a": "c"}],
        "n": [None, True, 3, -40, 2**40, b"raw"],
        "m": single[1],
    }
    assert single[0] != 1.1  # the floats went through float32


def test_pack_command_gives_the_bytes_of_umsgpack_in_single_precision():
    # Every msgpack width the two packers choose themselves: fixint/int8..int64 either
    # sign, fixstr/str8/str16, bin8/bin16, fixarray/array16, fixmap/map16, fixext/ext8
    # (meshcat's typed arrays), floats, numpy floats, None and booleans.
    rng = np.random.default_rng(28)
    ints = [0, 1, 127, 128, 255, 256, 65535, 65536, 2**32 - 1, 2**32, 2**63 - 1,
            -1, -32, -33, -128, -129, -32768, -32769, -(2**31), -(2**31) - 1, -(2**63)]
    command = {
        "ints": ints,
        "floats": [float(x) for x in rng.normal(size=40)] + [np.float64(1e-30), 0.0, -0.0],
        "strs": ["", "a" * 31, "b" * 32, "c" * 255, "d" * 256, "weld \u00e9"],
        "bytes": [b"", b"x" * 255, b"y" * 256],
        "exts": [umsgpack.Ext(0x17, rng.normal(size=n).astype(np.float32).tobytes())
                 for n in (1, 2, 4, 5, 100)],
        "map": {f"k{i}": i for i in range(20)},
        "flags": [None, True, False],
        "nested": [[[1.5]], {"a": []}, {}],
    }
    expected = umsgpack.packb(command, force_float_precision="single")
    assert pack_command(command, {}) == expected
    with pytest.raises(TypeError, match="cannot pack"):
        pack_command({"x": object()}, {})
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


def test_write_animation_writes_the_html(tmp_path, paper_cfg, paper_urdf):
    t = np.linspace(0.0, 60.0, 121)
    path = tmp_path / "animation.html"
    out = write_animation(path, paper_cfg, t, synthetic_q(t), paper_urdf)
    text = Path(out).read_text(encoding="utf-8")
    assert text.startswith("<!DOCTYPE html>")
    assert len(decoded_commands(text)) > 180
    assert list(tmp_path.iterdir()) == [tmp_path / "animation.html"]  # no temporary left


@pytest.mark.browser
def test_html_plays_in_headless_chromium(tmp_path, paper_html):
    browser_or_skip()
    html = tmp_path / "animation.html"
    html.write_text(paper_html, encoding="utf-8")
    requests: list[str] = []
    errors: list[str] = []
    shots = {}
    with chromium_page(html.as_uri(), 960, 640) as page:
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
    images = {k: png_pixels(v) for k, v in shots.items()}
    masks = {k: colour_masks(v) for k, v in images.items()}
    for name, img in images.items():
        assert img.std() > 10.0, f"{name} screenshot is blank"
        assert masks[name]["pipe"].sum() > 2000, f"no pipe blue in {name}"
        assert masks[name]["robot"].sum() > 500, f"no robot orange in {name}"
    moved = (masks["start"]["robot"] ^ masks["middle"]["robot"]).sum()
    assert moved > 500, f"robot pixels changed by {moved} only between start and middle"
    assert masks["start"]["bead"].sum() < 5  # no bead before the weld
    assert masks["end"]["bead"].sum() > masks["middle"]["bead"].sum() > 5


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
    ours = decoded_commands(animation_html(paper_cfg, t, q, paper_urdf, max_frames=20))
    server = start_server()
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            vis = meshcat.Visualizer(zmq_url=server.zmq_url)
        scene = build_scene(vis, paper_cfg, t, q, paper_urdf, max_frames=20)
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


# --------------------------------------------------------------------------- determinism
_BUILD = """
import sys
import numpy as np
from pipeweld.animation.html_page import animation_html
from pipeweld.config.loading import load_config
from tests.viewer_support import synthetic_q

t = np.linspace(0.0, 30.0, 61)
sys.stdout.write(animation_html(load_config(), t, synthetic_q(t), max_frames=20))
"""


def test_animation_html_is_the_same_bytes_run_to_run_and_process_to_process(paper_cfg):
    """Two builds in this process and one in each of two fresh processes give the same
    bytes (meshcat's ids were uuid1s of the clock, different every run)."""
    import subprocess
    import sys

    t = np.linspace(0.0, 30.0, 61)
    first = animation_html(paper_cfg, t, synthetic_q(t), max_frames=20)
    second = animation_html(paper_cfg, t, synthetic_q(t), max_frames=20)
    assert first == second
    root = Path(__file__).resolve().parents[2]
    for _ in range(2):
        run = subprocess.run([sys.executable, "-c", _BUILD], cwd=root, capture_output=True,
                             check=True, timeout=120)
        assert run.stdout == first.encode("utf-8")


def test_object_ids_are_derived_unique_and_their_references_resolve(paper_cfg):
    """Every geometry, material and object id is a uuid5 of the page's namespace, no two
    alike, and each object's geometry and material name one defined beside it."""
    import uuid

    t = np.linspace(0.0, 30.0, 61)
    commands = decoded_commands(animation_html(paper_cfg, t, synthetic_q(t), max_frames=20))
    objects = [c["object"] for c in commands if c["type"] == "set_object"]
    assert len(objects) > 20
    seen: set[str] = set()
    for obj in objects:
        ids = [g["uuid"] for g in obj["geometries"]] + [m["uuid"] for m in obj["materials"]]
        for i in ids + [obj["object"]["uuid"]]:
            assert uuid.UUID(i).version == 5
        assert obj["object"]["geometry"] in ids and obj["object"]["material"] in ids
        assert obj["object"]["uuid"] not in seen
        seen.add(obj["object"]["uuid"])
