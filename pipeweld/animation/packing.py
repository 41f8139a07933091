"""msgpack bytes of meshcat commands, floats in single precision, keyframes packed at once.

The page (:mod:`pipeweld.animation.html_page`) stores every meshcat command as
``umsgpack.packb(command.lower(), force_float_precision="single")``. Lowering and
packing the animation that way walks ~100 000 Python objects (a dict per key, a
list per value). :func:`pack_animation` writes the same bytes straight from the
``meshcat.animation.Animation``: a track whose keys are float times with lists of
floats as values is packed as one numpy byte table (each key a fixed-size row:
the map header, ``"time"``, a big-endian float32, ``"value"``, the array header,
the float32 values); anything else goes through :func:`pack`, the same msgpack
encoding as umsgpack's for the types a meshcat command holds. Tests check both
against umsgpack itself.
"""

from __future__ import annotations

import itertools
import struct
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

_FLOAT32_MAX = float(np.finfo(np.float32).max)


def _header(n: int, fix: int, small: bytes, large: bytes) -> bytes:
    if n < 16:
        return bytes([fix | n])
    if n < 2**16:
        return small + struct.pack(">H", n)
    return large + struct.pack(">I", n)


def _length(n: int, codes: bytes) -> bytes:
    """The msgpack prefix of a length ``n``: ``codes`` of its 8-, 16- and 32-bit forms."""
    for code, fmt, limit in zip(codes, ("B", ">H", ">I"), (2**8, 2**16, 2**32), strict=True):
        if n < limit:
            return bytes([code]) + struct.pack(fmt, n)
    raise OverflowError(f"length {n} does not fit msgpack")


def _string(s: str) -> bytes:
    raw = s.encode("utf-8")
    n = len(raw)
    return (bytes([0xA0 | n]) if n < 32 else _length(n, b"\xd9\xda\xdb")) + raw


def _integer(i: int) -> bytes:
    if 0 <= i < 128 or -32 <= i < 0:
        return struct.pack("b" if i < 0 else "B", i)
    for lo, hi, code, fmt in (
        (0, 2**8, b"\xcc", ">B"), (0, 2**16, b"\xcd", ">H"), (0, 2**32, b"\xce", ">I"),
        (0, 2**64, b"\xcf", ">Q"), (-(2**7), 0, b"\xd0", ">b"), (-(2**15), 0, b"\xd1", ">h"),
        (-(2**31), 0, b"\xd2", ">i"), (-(2**63), 0, b"\xd3", ">q"),
    ):  # fmt: skip
        if lo <= i < hi:
            return code + struct.pack(fmt, i)
    raise OverflowError(f"integer {i} does not fit msgpack")


def pack(obj: Any, out: list[bytes], rename: Mapping[str, str] | None = None) -> None:
    """Append the msgpack bytes of ``obj`` to ``out``, floats as float32, as umsgpack does.

    Args:
        obj: None, bool, int, float, str, bytes, list/tuple, dict, ``umsgpack.Ext``, nested.
        out: the chunks so far.
        rename: strings to replace on the way (the page's object ids).

    Raises:
        TypeError: on any other type (umsgpack's ext handlers are not supported).
    """
    if obj is None:
        out.append(b"\xc0")
    elif isinstance(obj, bool):
        out.append(b"\xc3" if obj else b"\xc2")
    elif isinstance(obj, int):
        out.append(_integer(obj))
    elif isinstance(obj, float):
        out.append(b"\xca" + struct.pack(">f", obj))
    elif isinstance(obj, str):
        out.append(_string(rename.get(obj, obj) if rename else obj))
    elif isinstance(obj, bytes):
        out.append(_length(len(obj), b"\xc4\xc5\xc6") + obj)
    elif isinstance(obj, list | tuple):
        out.append(_header(len(obj), 0x90, b"\xdc", b"\xdd"))
        for item in obj:
            pack(item, out, rename)
    elif isinstance(obj, dict):
        out.append(_header(len(obj), 0x80, b"\xde", b"\xdf"))
        for key, value in obj.items():
            pack(key, out)  # keys are names, never ids
            pack(value, out, rename)
    else:
        _pack_ext(obj, out)


def _pack_ext(obj: Any, out: list[bytes]) -> None:
    """An ``umsgpack.Ext`` (meshcat's typed arrays), as umsgpack packs it."""
    import umsgpack

    if not isinstance(obj, umsgpack.Ext):
        raise TypeError(f"cannot pack {type(obj).__name__}")
    n, kind = len(obj.data), struct.pack("B", obj.type & 0xFF)
    fixed = {1: b"\xd4", 2: b"\xd5", 4: b"\xd6", 8: b"\xd7", 16: b"\xd8"}
    out.append((fixed[n] if n in fixed else _length(n, b"\xc7\xc8\xc9")) + kind + obj.data)


def packb(obj: Any, rename: Mapping[str, str] | None = None) -> bytes:
    """``umsgpack.packb(obj, force_float_precision="single")``, strings renamed (:func:`pack`)."""
    out: list[bytes] = []
    pack(obj, out, rename)
    return b"".join(out)


def _all_floats(items: Iterable[Any]) -> bool:
    """Whether every item is a float (or a subclass: numpy's float64; never a bool or int)."""
    return all(issubclass(t, float) for t in set(map(type, items)))


def _float_table(frames: Sequence[Any], values: Sequence[Any]) -> bytes | None:
    """The packed keys ``{"time": t, "value": [v...]}`` as one byte table, or None.

    None unless every time is a float, every value a list or tuple of the same number
    (1 to 15) of floats, and every number finite and within float32's range.
    """
    if not values or len(values) != len(frames) or not isinstance(values[0], list | tuple):
        return None
    width = len(values[0])
    if not 0 < width < 16 or not _all_floats(frames):
        return None
    if not set(map(type, values)) <= {list, tuple} or set(map(len, values)) != {width}:
        return None
    if not _all_floats(itertools.chain.from_iterable(values)):
        return None
    table = np.column_stack(
        [
            np.asarray(frames, dtype=np.float64).reshape(-1, 1),
            np.asarray(values, dtype=np.float64).reshape(-1, width),
        ]
    )
    if not np.all(np.abs(table) <= _FLOAT32_MAX):  # also False on NaN
        return None
    row = bytearray(b"\x82" + _string("time") + b"\xca")
    at = [len(row)]
    row += bytes(4) + _string("value") + bytes([0x90 | width])
    for _ in range(width):
        row += b"\xca"
        at.append(len(row))
        row += bytes(4)
    rows = np.tile(np.frombuffer(bytes(row), dtype=np.uint8), (len(frames), 1))
    floats = table.astype(">f4").view(np.uint8).reshape(len(frames), width + 1, 4)
    for j, offset in enumerate(at):
        rows[:, offset : offset + 4] = floats[:, j]
    return rows.tobytes()


def _pack_track(track: Any, out: list[bytes], rename: Mapping[str, str]) -> None:
    """A ``meshcat.animation.AnimationTrack`` as its ``lower()`` packs."""
    keys = _float_table(track.frames, track.values)
    if keys is None:
        pack(track.lower(), out, rename)
        return
    out.append(b"\x83")
    for key, value in (("name", "." + str(track.name)), ("type", str(track.jstype))):
        pack(key, out)
        pack(value, out, rename)
    pack("keys", out)
    out.append(_header(len(track.frames), 0x90, b"\xdc", b"\xdd"))
    out.append(keys)


def pack_animation(command: Any, rename: Mapping[str, str] | None = None) -> bytes:
    """``umsgpack.packb(command.lower(), force_float_precision="single")``, quicker.

    Args:
        command: a ``meshcat.commands.SetAnimation``.
        rename: strings to replace (the page's object ids) in the lowered command.

    Returns:
        The msgpack bytes of the lowered command.
    """
    rename = rename or {}
    out: list[bytes] = [b"\x84"]
    pack("type", out)
    pack("set_animation", out, rename)
    pack("animations", out)
    clips = command.animation.clips
    out.append(_header(len(clips), 0x90, b"\xdc", b"\xdd"))
    for path, clip in clips.items():
        out.append(b"\x82")
        pack("path", out)
        pack(path.lower(), out, rename)
        pack("clip", out)
        out.append(b"\x83")
        for key, value in (("fps", clip.fps), ("name", str(clip.name))):
            pack(key, out)
            pack(value, out, rename)
        pack("tracks", out)
        out.append(_header(len(clip.tracks), 0x90, b"\xdc", b"\xdd"))
        for track in clip.tracks.values():
            _pack_track(track, out, rename)
    pack("options", out)
    pack({"play": command.play, "repetitions": command.repetitions}, out, rename)
    pack("path", out)
    pack("", out, rename)
    return b"".join(out)
