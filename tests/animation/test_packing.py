"""Tests of animation.packing: the bytes umsgpack gives (single-precision floats), quicker."""

from __future__ import annotations

import math

import numpy as np
import pytest
import umsgpack

from pipeweld.animation.packing import pack_animation, packb

pytestmark = pytest.mark.filterwarnings("ignore:zmq.eventloop.ioloop:DeprecationWarning")


def _umsgpack(obj) -> bytes:
    return umsgpack.packb(obj, force_float_precision="single")


def _every_kind(seed: int = 11) -> dict:
    """A nested command with every type and every size class msgpack distinguishes."""
    rng = np.random.default_rng(seed)
    ints = [0, 1, 127, 128, 255, 256, 65535, 65536, 2**32 - 1, 2**32, 2**64 - 1]
    ints += [-1, -32, -33, -128, -129, -32768, -32769, -(2**31), -(2**31) - 1, -(2**63)]
    floats = [0.0, -0.0, 1.5, -2.25e-8, 3.4e38, math.inf, -math.inf, math.nan]
    floats += [float(x) for x in rng.normal(size=20)] + list(np.float64(rng.normal(size=3)))
    return {
        "ints": ints,
        "floats": floats,
        "bools": [True, False, None],
        "strings": ["", "é" * 5, "a" * 31, "b" * 32, "c" * 255, "d" * 256, "e" * 65536],
        "bytes": [b"", b"x" * 255, b"y" * 256, b"z" * 65536],
        "arrays": [list(range(15)), list(range(16)), list(range(65536)), (1.0, "t")],
        "maps": [{f"k{i}": i for i in range(n)} for n in (0, 15, 16, 65536)],
        "ext": [umsgpack.Ext(0x16, b"\x01" * n) for n in (1, 2, 3, 4, 8, 16, 17, 300, 70000)],
        "nested": {"a": [{"b": [1.0, [2, {"c": "d"}]]}]},
    }


def test_packb_equals_umsgpack_on_every_kind():
    data = _every_kind()
    assert packb(data) == _umsgpack(data)
    for value in data.values():
        assert packb(value) == _umsgpack(value)


def test_packb_renames_string_values_only():
    data = {"uuid": "A", "geometry": "A", "A": ["A", "B", {"x": "B"}], "n": 1.0}
    ids = {"A": "a-new", "B": "b-new"}
    expected = {"uuid": "a-new", "geometry": "a-new", "A": ["a-new", "b-new", {"x": "b-new"}]}
    assert packb(data, ids) == _umsgpack(expected | {"n": 1.0})


def test_packb_refuses_what_umsgpack_refuses():
    with pytest.raises(TypeError, match="set"):
        packb({"a": {1, 2}})
    with pytest.raises(OverflowError):
        packb(2**64)
    with pytest.raises(OverflowError):  # beyond float32, as struct refuses it for umsgpack
        packb(1e39)


def _animation(seed: int = 13):
    """An animation with float-list tracks, bool tracks, int times and odd values."""
    from meshcat.animation import Animation
    from meshcat.commands import SetAnimation
    from meshcat.path import Path

    rng = np.random.default_rng(seed)
    anim = Animation(default_framerate=1)
    for k in range(20):
        frame = anim.at_frame(_Node(Path(("meshcat", "n", f"s{k:02d}"))), float(k) / 7.0)
        frame.set_property("position", "vector3", [float(x) for x in rng.normal(size=3)])
        frame.set_property("visible", "boolean", bool(k % 2))
    wide = anim.at_frame(_Node(Path(("w",))), 0.0)
    for i in range(17):  # 16 values: no fixarray, goes the slow way; so do int times
        anim.at_frame(_Node(Path(("w",))), float(i)).set_property("v16", "x", [0.5] * 16)
        anim.at_frame(_Node(Path(("w",))), float(i)).set_property("v2", "x", (0.25, -1.0))
        anim.at_frame(_Node(Path(("w",))), i).set_property("int_times", "x", [0.5, 1.5])
    wide.set_property("mixed", "x", [1.0, 2])
    for i in range(3):  # a bool or an int among the floats of a longer track
        anim.at_frame(_Node(Path(("w",))), float(i)).set_property("boolmix", "x", [1.0, i == 1])
        anim.at_frame(_Node(Path(("w",))), float(i)).set_property("intmix", "x", [1.0, i])
    wide.set_property("nan", "x", [math.nan, 1.0])
    anim.at_frame(_Node(Path(("e",))), 0.0).set_property("empty", "x", [])
    return SetAnimation(anim, play=True, repetitions=1)


class _Node:
    def __init__(self, path):
        self.path = path


def test_pack_animation_equals_umsgpack_of_the_lowered_command():
    command = _animation()
    assert pack_animation(command) == _umsgpack(command.lower())
    ids = {"/meshcat/n/s03": "renamed"}  # strings are renamed as in the other commands
    lowered = command.lower()
    lowered["animations"][3]["path"] = "renamed"
    assert pack_animation(command, ids) == _umsgpack(lowered)


def test_pack_animation_of_the_paper_weld_equals_umsgpack(paper_cfg, paper_weld, paper_urdf):
    import meshcat
    from meshcat.commands import SetAnimation

    from pipeweld.animation.html_page import _RecordingWindow
    from pipeweld.animation.scene import build_scene

    t, _, q = paper_weld
    vis = meshcat.Visualizer(window=_RecordingWindow())
    scene = build_scene(vis, paper_cfg, t, q, paper_urdf)
    command = SetAnimation(scene.animation, play=True, repetitions=1)
    packed = pack_animation(command)
    assert packed == _umsgpack(command.lower())
    decoded = umsgpack.unpackb(packed)
    link = next(a for a in decoded["animations"] if a["path"].endswith("link3_0"))
    keys = link["clip"]["tracks"][1]["keys"]
    quaternion = np.array([k["value"] for k in keys])
    np.testing.assert_allclose(np.linalg.norm(quaternion, axis=1), 1.0, atol=1e-6)  # float32
