"""The weld animation as one self-contained HTML page: no server, no network.

The meshcat commands of the scene (:func:`pipeweld.animation.scene.build_scene`) are
recorded by an in-process stand-in for meshcat's server (the same commands its
``static_html()`` returns; a test checks this) and written into one HTML page
with the viewer's JavaScript inline and every command as base64 text, replayed
in order when the page loads; the page loads nothing from the network. A caption
shows the weld time; ``window.pipeweld.seek(t)`` jumps to weld time ``t`` [s]
(paused), ``window.pipeweld.play()`` / ``.pause()`` / ``.weldTime()`` drive it
from the browser console or a test.
"""

from __future__ import annotations

import base64
import json
import os
import uuid
from pathlib import Path
from typing import Any

import msgpack
import umsgpack
from numpy.typing import ArrayLike

from pipeweld.animation.frames import DEFAULT_SPEED, MAX_FRAMES
from pipeweld.animation.scene import build_scene
from pipeweld.config.job_config import Config
from pipeweld.outputs.atomic import atomic_write_text

#: Namespace of the page's object ids (uuid5 of the object's path and its rank).
_ID_NAMESPACE = uuid.UUID("8a6f2a7e-2d0c-5b8e-9f4e-70697065776c")


class _StableIds:
    """Replaces meshcat's time-based object ids by ids derived from the scene alone.

    meshcat names every geometry, material and object with a fresh ``uuid1`` (clock and
    host), so two identical runs gave different pages. Each id met is renamed, in the
    order met, to ``uuid5(namespace, "<meshcat path>#<rank>")``; references to an id
    (an object's ``geometry``, ``material``) follow it: :func:`pack_command` replaces every
    string value found in :attr:`ids`. Nothing of meshcat is patched: the renaming is on
    the commands this page records, one map per page.
    """

    def __init__(self) -> None:
        self.ids: dict[str, str] = {}

    def collect(self, data: Any, path: str) -> None:
        """Name every object id new in ``data`` (a lowered meshcat command at ``path``)."""
        if isinstance(data, dict):
            found = data.get("uuid")
            if isinstance(found, str) and found not in self.ids:
                stable = uuid.uuid5(_ID_NAMESPACE, f"{path}#{len(self.ids)}")
                self.ids[found] = str(stable)
            for value in data.values():
                self.collect(value, path)
        elif isinstance(data, list):
            for value in data:
                self.collect(value, path)


def _ext_type(obj: object) -> object:
    """The typed arrays of meshcat (``umsgpack.Ext``) as msgpack's extension type."""
    if isinstance(obj, umsgpack.Ext):
        return msgpack.ExtType(obj.type, obj.data)
    raise TypeError(f"cannot pack {type(obj).__name__} into a meshcat command")


def pack_command(data: Any, ids: dict[str, str]) -> bytes:
    """The msgpack bytes of a lowered meshcat command, its object ids renamed by ``ids``.

    Floats are packed in single precision: that halves the animation's size, and 1e-7
    relative is ample for a picture. Dictionary keys are names, never ids: only values
    are renamed. Packed by msgpack's C packer: the bytes of
    ``umsgpack.packb(..., force_float_precision="single")`` (a test compares them), in
    about 1/30 of its time (the paper weld's 583 commands: 0.24 s -> 0.007 s).
    """
    packer = msgpack.Packer(use_single_float=True, use_bin_type=True, default=_ext_type)
    return packer.pack(_renamed(data, ids))


def _renamed(data: Any, ids: dict[str, str]) -> Any:
    """``data`` with every string value found in ``ids`` replaced (lists and tuples as lists)."""
    if isinstance(data, str):
        return ids.get(data, data)
    if isinstance(data, dict):
        return {key: _renamed(value, ids) for key, value in data.items()}
    if isinstance(data, list | tuple):
        return [_renamed(value, ids) for value in data]
    return data


class _RecordingWindow:
    """In-process stand-in for meshcat's server: keeps the scene as the server would.

    ``meshcat.Visualizer(window=_RecordingWindow())`` sends every command here
    instead of to a server; :meth:`commands` returns them packed with msgpack,
    in the order the server's ``static_html()`` would replay them, animations last.
    Object ids are renamed by :class:`_StableIds`, so the same scene gives the same bytes.
    """

    def __init__(self) -> None:
        # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
        from meshcat.servers.tree import SceneTree

        self.tree = SceneTree()
        self.web_url = None
        self.ids = _StableIds()

    def send(self, command: Any) -> None:
        # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
        from meshcat.commands import SetAnimation
        from meshcat.servers.tree import SceneTree, find_node

        data = command.lower()
        if isinstance(command, SetAnimation):
            # An animation holds paths, names and key values: no object id to collect.
            kind, path = "set_animation", []
        else:
            self.ids.collect(data, str(data.get("path", "")))
            path = [p for p in data["path"].split("/") if p]
            kind = data["type"]
        packed = pack_command(data, self.ids.ids)
        node = find_node(self.tree, path)
        if kind == "set_transform":
            node.transform = packed
        elif kind == "set_object":
            node.object = packed
            node.properties = []
        elif kind == "set_property":
            node.properties.append(packed)
        elif kind == "set_animation":
            node.animation = packed
        elif kind == "delete":
            if path:
                find_node(self.tree, path[:-1]).pop(path[-1], None)
            else:
                self.tree = SceneTree()

    def commands(self) -> list[bytes]:
        """The packed commands that rebuild the scene, animations last."""
        # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
        from meshcat.servers.tree import walk

        out: list[bytes] = []
        animations: list[bytes] = []
        for node in walk(self.tree):
            if node.object is not None:
                out.append(node.object)
            out.extend(node.properties)
            if node.transform is not None:
                out.append(node.transform)
            if node.animation is not None:
                animations.append(node.animation)
        return out + animations


_HTML = """<!DOCTYPE html>
<html>
<head><meta charset="utf-8"><title>{title}</title>
<style>
body {{ margin: 0; }}
#meshcat-pane {{ width: 100vw; height: 100vh; overflow: hidden; }}
#pipeweld-caption {{ position: fixed; left: 12px; bottom: 12px; padding: 6px 10px;
  font: 15px sans-serif; color: #111; background: rgba(255, 255, 255, 0.8);
  border-radius: 4px; pointer-events: none; }}
</style></head>
<body>
<div id="meshcat-pane"></div>
<div id="pipeweld-caption">{title}</div>
<script>
{viewer_js}
</script>
<script>
var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
(function () {{
  var commands = {commands};
  for (var i = 0; i < commands.length; i++) {{
    var s = atob(commands[i]), bytes = new Uint8Array(s.length);
    for (var j = 0; j < s.length; j++) bytes[j] = s.charCodeAt(j);
    viewer.handle_command_bytearray(bytes);
  }}
}})();
window.pipeweld = (function (info) {{
  var a = viewer.animator;
  function playbackTime() {{
    return a.actions.reduce(function (m, x) {{ return Math.max(m, x.time); }}, 0);
  }}
  info.weldTime = function () {{ return info.weld_start + playbackTime() * info.speed; }};
  info.seek = function (t) {{ a.pause(); a.seek((t - info.weld_start) / info.speed); }};
  info.play = function () {{ a.play(); }};
  info.pause = function () {{ a.pause(); }};
  var caption = document.getElementById("pipeweld-caption");
  function show() {{
    caption.textContent = info.title + ": weld time " + info.weldTime().toFixed(1) + " s of "
      + info.weld_end.toFixed(1) + " s, played " + info.speed + "x faster than real time";
  }}
  setInterval(show, 100);
  show();
  return info;
}})({info});
</script>
</body>
</html>
"""


def _viewer_js() -> str:
    # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
    import meshcat

    path = os.path.join(os.path.dirname(meshcat.__file__), "viewer", "dist", "main.min.js")
    with open(path, encoding="utf-8") as fh:
        return fh.read()


def animation_html(
    cfg: Config,
    t: ArrayLike,
    q: ArrayLike,
    urdf: str | None = None,
    speed: float = DEFAULT_SPEED,
    max_frames: int = MAX_FRAMES,
) -> str:
    """Return a self-contained HTML page that plays the weld (no server, no network).

    Args:
        cfg: the configuration.
        t: (N,) weld times [s].
        q: (N, 6) joint positions [m, rad].
        urdf: robot URDF text; ``None`` renders it from ``cfg``.
        speed: weld seconds per playback second (default: 10 min in 20 s).
        max_frames: most frames (the weld is resampled in time).

    Returns:
        The HTML text: meshcat's viewer inline, the scene and its animation
        (autoplaying once, with meshcat's scrubber under Open Controls >
        Animations), and a caption with the weld time.
    """
    # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
    import meshcat

    window = _RecordingWindow()
    vis = meshcat.Visualizer(window=window)
    scene = build_scene(vis, cfg, t, q, urdf, speed, max_frames)
    frames = scene.frames
    vis.set_animation(scene.animation, play=True, repetitions=1)
    commands = [base64.b64encode(c).decode("ascii") for c in window.commands()]
    info = {
        "title": f"pipeweld: {cfg.name} weld",
        "weld_start": float(frames.weld_time[0]),
        "weld_end": float(frames.weld_time[-1]),
        "speed": float(speed),
        "frames": int(frames.weld_time.size),
        "duration": float(frames.playback_time[-1]),
    }
    return _HTML.format(
        title=info["title"],
        viewer_js=_viewer_js(),
        commands=json.dumps(commands).replace(",", ",\n"),
        info=json.dumps(info),
    )


def write_animation(
    path: str | Path,
    cfg: Config,
    t: ArrayLike,
    q: ArrayLike,
    urdf: str | None = None,
    speed: float = DEFAULT_SPEED,
    max_frames: int = MAX_FRAMES,
) -> Path:
    """Write :func:`animation_html` to ``path`` atomically; return the path."""
    return atomic_write_text(path, animation_html(cfg, t, q, urdf, speed, max_frames))
