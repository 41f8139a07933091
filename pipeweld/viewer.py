"""Meshcat animation of the weld: a self-contained HTML file and a live viewer.

The scene, in the world frame of the project (x from the plinth axis toward the
pipe, z up, the arm in the plane y = 0):

* the robot links, drawn from the visual boxes of the URDF (through Pinocchio's
  ``GeometryModel``) in the URDF's colours, with a dark sphere at every joint
  2..6 and a green sphere at the electrode tip;
* the pipe (a blue cylinder along y), the floor, the plinth column, the seam
  circle (radius R + standoff, cyan) and a red weld bead that grows on the pipe
  surface behind the tip as the weld advances (drawn wider than a real bead, so
  that it reads at the scale of the scene).

The weld is resampled in time to at most :data:`MAX_FRAMES` frames and played
``speed`` times faster than real time (default :data:`DEFAULT_SPEED`: a
10-minute weld plays in 20 s).

:func:`animation_html` needs no server: the meshcat commands are recorded by an
in-process stand-in for meshcat's server (the same commands its ``static_html()``
returns; a test checks this) and written into one HTML page with the viewer's
JavaScript inline and every command as base64 text, replayed in order when the
page loads; the page loads nothing from the network. A caption shows the weld
time; ``window.pipeweld.seek(t)`` jumps to weld time ``t`` [s] (paused),
``window.pipeweld.play()`` / ``.pause()`` / ``.weldTime()`` drive it from the
browser console or a test.

:func:`start_server` starts meshcat's server bound to 127.0.0.1 only (meshcat
0.3.2 listens on all interfaces by default); :func:`live_viewer` draws the
scene on it (for Jupyter); :func:`play` drives it frame by frame.
"""

from __future__ import annotations

import base64
import contextlib
import io
import json
import math
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config import Config
from pipeweld.exceptions import ConfigError, ModelError

Array = NDArray[np.float64]

#: Most frames in an animation; longer trajectories are resampled in time.
MAX_FRAMES = 600
#: Default playback speed: weld seconds per playback second (600 s weld in 20 s).
DEFAULT_SPEED = 30.0
#: Colours (0xRRGGBB) of the scene; the robot takes its colours from the URDF.
COLOURS = {
    "pipe": 0x2F6FDF,
    "floor": 0xF0F0E8,
    "plinth": 0x505058,
    "seam": 0x00C8E0,
    "bead": 0xE01010,
    "tip": 0x10C040,
    "joint": 0x303034,
}
BEAD_SEGMENT = math.radians(2.0)  # angular length of a bead segment [rad]
BEAD_WIDTH = 0.06  # along the pipe axis, drawn [m]
BEAD_HEIGHT = 0.01  # radial, on the pipe surface [m]
JOINT_RADIUS = 0.04  # joint spheres [m]
TIP_RADIUS = 0.035  # electrode tip sphere [m]
ROOT = "pipeweld"  # meshcat path of the scene


# --------------------------------------------------------------------------- frames
@dataclass(frozen=True)
class Frames:
    """The weld resampled for display.

    Attributes:
        weld_time: (F,) weld time of each frame [s].
        playback_time: (F,) playback time of each frame, from 0 [s].
        q: (F, 6) joint positions (q1 [m], q2..q6 [rad]).
        speed: weld seconds per playback second.
    """

    weld_time: Array
    playback_time: Array
    q: Array
    speed: float


def _check_trajectory(t: ArrayLike, q: ArrayLike) -> tuple[Array, Array]:
    t = np.asarray(t, dtype=float)
    q = np.asarray(q, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise ConfigError("t", t.shape, "a 1-D array of at least 2 times [s]")
    if q.shape != (t.size, 6):
        raise ConfigError("q", q.shape, f"an array of shape ({t.size}, 6)")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(q))):
        raise ConfigError("t, q", "non-finite values", "finite numbers")
    if not np.all(np.diff(t) > 0.0):
        raise ConfigError("t", "not increasing", "strictly increasing times [s]")
    return t, q


def resample_frames(
    t: ArrayLike, q: ArrayLike, max_frames: int = MAX_FRAMES, speed: float = DEFAULT_SPEED
) -> Frames:
    """Resample a trajectory to at most ``max_frames`` frames, evenly spaced in time.

    Args:
        t: (N,) strictly increasing times [s].
        q: (N, 6) joint positions; interpolated linearly (q must be unwrapped).
        max_frames: most frames (>= 2).
        speed: weld seconds per playback second (> 0).

    Returns:
        The frames; the first and last frames are the first and last samples.

    Raises:
        ConfigError: on a bad trajectory, frame count or speed.
    """
    t, q = _check_trajectory(t, q)
    if isinstance(max_frames, bool) or int(max_frames) != max_frames or max_frames < 2:
        raise ConfigError("frames", max_frames, "an integer >= 2")
    if not (math.isfinite(speed) and speed > 0.0):
        raise ConfigError("speed", speed, "a finite number > 0")
    n = min(int(max_frames), t.size)
    tf = np.linspace(t[0], t[-1], n)
    qf = np.column_stack([np.interp(tf, t, q[:, j]) for j in range(6)])
    return Frames(weld_time=tf, playback_time=(tf - t[0]) / speed, q=qf, speed=float(speed))


@dataclass(frozen=True)
class Bead:
    """The weld bead as segments on the pipe surface, each shown once the tip passed it.

    Attributes:
        angle: (K,) seam angle at the middle of each segment [rad].
        length: angular length of every segment [rad].
        appear_weld_time: (K,) weld time at which the segment appears [s].
    """

    angle: Array
    length: float
    appear_weld_time: Array


def bead_segments(cfg: Config, t: ArrayLike, q: ArrayLike) -> Bead:
    """Split the seam swept by the electrode tip into bead segments of about 2 deg.

    The tip's seam angle comes from the forward kinematics of ``q`` about the
    pipe centre, unwrapped; a segment appears at the first sample where the
    swept angle reaches its far end.
    """
    from pipeweld.kinematics import forward_kinematics

    t, q = _check_trajectory(t, q)
    tip = forward_kinematics(q, cfg.robot.lengths).tip_position_in_world
    rel = tip - np.array([cfg.pipe.distance, cfg.pipe.centre_height])
    angle = np.unwrap(np.arctan2(rel[:, 1], rel[:, 0]))
    swept = angle - angle[0]
    sign = 1.0 if swept[-1] >= 0.0 else -1.0
    progress = np.maximum.accumulate(sign * swept)
    total = float(progress[-1])
    if total < 1e-9:  # the tip did not move around the pipe: no bead
        return Bead(angle=np.empty(0), length=0.0, appear_weld_time=np.empty(0))
    k = max(1, math.ceil(total / BEAD_SEGMENT - 1e-9))
    step = total / k
    ends = step * np.arange(1, k + 1)
    index = np.minimum(np.searchsorted(progress, ends - 1e-9 * max(step, 1e-12)), t.size - 1)
    mids = angle[0] + sign * (ends - 0.5 * step)
    return Bead(angle=mids, length=step, appear_weld_time=t[index])


# --------------------------------------------------------------------------- robot geometry
@dataclass(frozen=True)
class RobotGeometry:
    """The URDF's visual boxes and where the marker spheres sit on them.

    Attributes:
        model: ``pinocchio.Model`` built from the URDF.
        visual: ``pinocchio.GeometryModel`` of the visual boxes.
        names: meshcat node name of every visual geometry.
        moving: index of the geometries on a moving joint.
        markers: (geometry index, 4x4 pose in the geometry's frame, kind) of the
            joint and tip spheres.
    """

    model: Any
    visual: Any
    names: tuple[str, ...]
    moving: tuple[int, ...]
    markers: tuple[tuple[int, Array, str], ...]


def robot_geometry(urdf: str) -> RobotGeometry:
    """Read the visual geometry of the robot URDF.

    Raises:
        ModelError: when the URDF is not the pipeweld arm or has no visual box.
    """
    import pinocchio as pin

    from pipeweld.description import TIP_FRAME
    from pipeweld.model import build_model

    model = build_model(urdf)
    visual = pin.buildGeomFromUrdfString(model, urdf, pin.GeometryType.VISUAL)
    if visual.ngeoms == 0:
        raise ModelError("the robot URDF has no visual geometry to draw")
    data = model.createData()
    gdata = pin.GeometryData(visual)
    q0 = pin.neutral(model)
    pin.forwardKinematics(model, data, q0)
    pin.updateFramePlacements(model, data)
    pin.updateGeometryPlacements(model, data, visual, gdata)
    names = tuple(g.name for g in visual.geometryObjects)
    parents = [g.parentJoint for g in visual.geometryObjects]
    markers = []
    for jid in range(2, model.njoints):
        if jid in parents:
            i = parents.index(jid)
            local = (gdata.oMg[i].inverse() * data.oMi[jid]).homogeneous
            markers.append((i, local, "joint"))
    tip = model.getFrameId(TIP_FRAME)
    parent = model.frames[tip].parentJoint
    if parent in parents:
        i = parents.index(parent)
        markers.append((i, (gdata.oMg[i].inverse() * data.oMf[tip]).homogeneous, "tip"))
    moving = tuple(i for i, p in enumerate(parents) if p > 0)
    return RobotGeometry(model, visual, names, moving, tuple(markers))


def geometry_poses(robot: RobotGeometry, q: ArrayLike) -> Array:
    """World poses (F, G, 4, 4) of every visual geometry at each configuration (F, 6)."""
    import pinocchio as pin

    q = np.atleast_2d(np.asarray(q, dtype=float))
    data = robot.model.createData()
    gdata = pin.GeometryData(robot.visual)
    out = np.empty((q.shape[0], robot.visual.ngeoms, 4, 4))
    for f, qf in enumerate(q):
        pin.forwardKinematics(robot.model, data, qf)
        pin.updateGeometryPlacements(robot.model, data, robot.visual, gdata)
        for i in range(robot.visual.ngeoms):
            out[f, i] = gdata.oMg[i].homogeneous
    return out


def _colour(rgba: ArrayLike) -> int:
    r, g, b = (int(round(255 * min(max(float(c), 0.0), 1.0))) for c in list(rgba)[:3])
    return (r << 16) | (g << 8) | b


# --------------------------------------------------------------------------- scene
def _translation(x: float, y: float, z: float) -> Array:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scene_bounds(cfg: Config, frames: Frames) -> tuple[Array, Array]:
    """Lower and upper corners (x, z) [m] of the joints, tip, pipe and plinth over all frames."""
    from pipeweld.kinematics import forward_kinematics

    pts = forward_kinematics(frames.q, cfg.robot.lengths).joint_positions_in_world.reshape(-1, 2)
    centre = np.array([cfg.pipe.distance, cfg.pipe.centre_height])
    r = cfg.pipe.radius
    pts = np.vstack([pts, centre - r, centre + r, [[0.0, 0.0]]])
    return pts.min(axis=0), pts.max(axis=0)


def draw_scene(vis: Any, cfg: Config, robot: RobotGeometry, frames: Frames, bead: Bead) -> None:
    """Draw the scene at the first frame on a meshcat ``Visualizer``, bead hidden.

    Everything lies under the node :data:`ROOT`, translated so that the middle of
    the scene is at meshcat's origin (the orbit camera's target).
    """
    import meshcat.geometry as g

    lo, hi = scene_bounds(cfg, frames)
    mid = 0.5 * (lo + hi)
    size = hi - lo
    root = vis[ROOT]
    root.set_transform(_translation(-mid[0], 0.0, -mid[1]))
    vis["/Grid"].set_property("visible", False)
    vis["/Axes"].set_property("visible", False)
    vis["/Background"].set_property("top_color", [0.98, 0.98, 0.98])
    vis["/Background"].set_property("bottom_color", [0.78, 0.80, 0.84])
    # Camera in front of the arm plane (-y), turned 30 deg toward +x, 10 deg up.
    az, el = math.radians(30.0), math.radians(10.0)
    half_fov = math.radians(37.5)  # meshcat's default camera has a 75 deg vertical fov
    dist = 0.45 * max(size[1], size[0] / 1.5, 1.0) / math.tan(half_fov) + 0.5 * cfg.pipe.length
    ce = math.cos(el)
    offset = dist * np.array([ce * math.sin(az), -ce * math.cos(az), math.sin(el)])
    # /Cameras/default/rotated is turned +90 deg about x: world (x, y, z) is (x, -z, y) there.
    vis["/Cameras/default/rotated/<object>"].set_property(
        "position", [float(offset[0]), float(offset[2]), float(-offset[1])]
    )

    p = cfg.pipe
    x0, x1 = float(lo[0]) - 0.5, float(hi[0]) + 0.5
    root["floor"].set_object(
        g.Box([x1 - x0, p.length + 1.0, 0.02]), g.MeshLambertMaterial(color=COLOURS["floor"])
    )
    root["floor"].set_transform(_translation(0.5 * (x0 + x1), 0.0, -0.01))
    height = float(np.max(frames.q[:, 0]))
    root["plinth"].set_object(
        g.Box([0.08, 0.08, height]), g.MeshLambertMaterial(color=COLOURS["plinth"])
    )
    root["plinth"].set_transform(_translation(0.0, 0.0, 0.5 * height))
    root["pipe"].set_object(
        g.Cylinder(p.length, p.radius), g.MeshLambertMaterial(color=COLOURS["pipe"])
    )
    root["pipe"].set_transform(_translation(p.distance, 0.0, p.centre_height))
    a = np.linspace(0.0, 2.0 * np.pi, 181)
    rs = cfg.seam_radius
    circle = np.stack(
        [p.distance + rs * np.cos(a), np.zeros_like(a), p.centre_height + rs * np.sin(a)]
    ).astype(np.float32)
    root["seam"].set_object(
        g.LineLoop(g.PointsGeometry(circle), g.LineBasicMaterial(color=COLOURS["seam"]))
    )

    arc = (p.radius + BEAD_HEIGHT) * bead.length * 1.05
    bead_box = g.Box([arc, BEAD_WIDTH, BEAD_HEIGHT])
    bead_material = g.MeshLambertMaterial(color=COLOURS["bead"])
    for k, ang in enumerate(bead.angle):
        c, s = math.cos(ang), math.sin(ang)
        m = np.eye(4)
        m[:3, 0] = (-s, 0.0, c)  # along the seam
        m[:3, 1] = (0.0, 1.0, 0.0)  # along the pipe axis
        m[:3, 2] = (-c, 0.0, -s)
        rb = p.radius + 0.5 * BEAD_HEIGHT
        m[:3, 3] = (p.distance + rb * c, 0.0, p.centre_height + rb * s)
        node = root["bead"][f"s{k:03d}"]
        node.set_object(bead_box, bead_material)
        node.set_transform(m)
        node.set_property("visible", False)

    poses = geometry_poses(robot, frames.q[:1])[0]
    for i, geom in enumerate(robot.visual.geometryObjects):
        shape = geom.geometry
        if not hasattr(shape, "halfSide"):
            raise ModelError(f"visual geometry {geom.name!r} is not a box")
        node = root["robot"][robot.names[i]]
        node.set_object(
            g.Box(list(2.0 * np.asarray(shape.halfSide))),
            g.MeshLambertMaterial(color=_colour(geom.meshColor)),
        )
        node.set_transform(poses[i])
    for k, (i, local, kind) in enumerate(robot.markers):
        radius = TIP_RADIUS if kind == "tip" else JOINT_RADIUS
        marker = root["robot"][robot.names[i]][f"{kind}{k}"]
        marker.set_object(g.Sphere(radius), g.MeshLambertMaterial(color=COLOURS[kind]))
        marker.set_transform(local)


# --------------------------------------------------------------------------- animation
def weld_animation(vis: Any, robot: RobotGeometry, frames: Frames, bead: Bead) -> Any:
    """Return the meshcat ``Animation`` of the robot and the bead, times in playback seconds.

    Args:
        vis: the ``Visualizer`` the scene was drawn on (for its paths).
        robot: the robot geometry.
        frames: the resampled weld.
        bead: the bead segments.
    """
    from meshcat.animation import Animation

    anim = Animation(default_framerate=1)  # key times are seconds
    poses = geometry_poses(robot, frames.q)
    for f, tau in enumerate(frames.playback_time):
        with anim.at_frame(vis[ROOT], float(tau)) as frame:
            for i in robot.moving:
                frame["robot"][robot.names[i]].set_transform(poses[f, i])
    t0 = frames.weld_time[0]
    for k, t_appear in enumerate(bead.appear_weld_time):
        tau = float((t_appear - t0) / frames.speed)
        node = anim.at_frame(vis[ROOT], 0.0)["bead"][f"s{k:03d}"]
        if tau > 0.0:
            node.set_property("visible", "boolean", False)
        anim.at_frame(vis[ROOT], tau)["bead"][f"s{k:03d}"].set_property("visible", "boolean", True)
    return anim


class _RecordingWindow:
    """In-process stand-in for meshcat's server: keeps the scene as the server would.

    ``meshcat.Visualizer(window=_RecordingWindow())`` sends every command here
    instead of to a server; :meth:`commands` returns them packed with msgpack,
    in the order the server's ``static_html()`` would replay them, animations last.
    """

    def __init__(self) -> None:
        from meshcat.servers.tree import SceneTree

        self.tree = SceneTree()
        self.web_url = None

    def send(self, command: Any) -> None:
        import umsgpack
        from meshcat.servers.tree import SceneTree, find_node

        data = command.lower()
        path = [p for p in data["path"].split("/") if p]
        # Single-precision floats halve the animation's size; 1e-7 relative is ample.
        packed = umsgpack.packb(data, force_float_precision="single")
        node = find_node(self.tree, path)
        kind = data["type"]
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
    import os

    import meshcat

    path = os.path.join(os.path.dirname(meshcat.__file__), "viewer", "dist", "main.min.js")
    with open(path, encoding="utf-8") as fh:
        return fh.read()


@dataclass(frozen=True)
class WeldScene:
    """A weld scene drawn on a visualizer.

    Attributes:
        frames: the resampled weld.
        robot: the robot's visual geometry.
        bead: the bead segments.
        animation: the meshcat ``Animation`` of the weld (playback seconds).
    """

    frames: Frames
    robot: RobotGeometry
    bead: Bead
    animation: Any


def build_scene(
    vis: Any,
    cfg: Config,
    t: ArrayLike,
    q: ArrayLike,
    urdf: str | None = None,
    speed: float = DEFAULT_SPEED,
    max_frames: int = MAX_FRAMES,
) -> WeldScene:
    """Draw the weld scene on ``vis`` at its first frame and build its animation.

    Args:
        vis: a meshcat ``Visualizer`` (live or recording).
        cfg: the configuration (pipe, seam, link lengths).
        t: (N,) weld times [s].
        q: (N, 6) joint positions.
        urdf: robot URDF text; ``None`` renders it from ``cfg``.
        speed: weld seconds per playback second.
        max_frames: most animation frames.
    """
    from pipeweld.description import render_robot_urdf

    frames = resample_frames(t, q, max_frames, speed)
    robot = robot_geometry(urdf if urdf is not None else render_robot_urdf(cfg))
    bead = bead_segments(cfg, t, q)
    draw_scene(vis, cfg, robot, frames, bead)
    return WeldScene(frames, robot, bead, weld_animation(vis, robot, frames, bead))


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
        q: (N, 6) joint positions.
        urdf: robot URDF text; ``None`` renders it from ``cfg``.
        speed: weld seconds per playback second (default: 10 min in 20 s).
        max_frames: most frames (the weld is resampled in time).

    Returns:
        The HTML text: meshcat's viewer inline, the scene and its animation
        (autoplaying once, with meshcat's scrubber under Open Controls >
        Animations), and a caption with the weld time.
    """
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
    path: Any,
    cfg: Config,
    t: ArrayLike,
    q: ArrayLike,
    urdf: str | None = None,
    speed: float = DEFAULT_SPEED,
    max_frames: int = MAX_FRAMES,
) -> Any:
    """Write :func:`animation_html` to ``path`` atomically; return the path."""
    from pipeweld.writers import atomic_write_text

    return atomic_write_text(path, animation_html(cfg, t, q, urdf, speed, max_frames))


# --------------------------------------------------------------------------- live viewer
#: Runs meshcat's server with its web server bound to 127.0.0.1 (meshcat 0.3.2
#: binds its ZeroMQ socket to 127.0.0.1 but calls ``app.listen(port)``, which
#: listens on every interface). The server exits when its parent process dies,
#: however it dies (Ctrl-C, SIGTERM, SIGKILL, a Jupyter kernel restart).
_SERVER_CODE = """
import os
import sys
import threading
import time
import tornado.web
_parent = os.getppid()
def _exit_with_parent():
    while os.getppid() == _parent:
        time.sleep(0.5)
    os._exit(0)
threading.Thread(target=_exit_with_parent, daemon=True).start()
_listen = tornado.web.Application.listen
def _listen_localhost(self, port, address="127.0.0.1", **kwargs):
    return _listen(self, port, address="127.0.0.1", **kwargs)
tornado.web.Application.listen = _listen_localhost
from meshcat.servers import zmqserver
sys.argv = ["meshcat-server"]
zmqserver.main()
"""


@dataclass(frozen=True)
class Server:
    """A meshcat server process listening on 127.0.0.1 only.

    Attributes:
        process: the server's ``subprocess.Popen``.
        zmq_url: where the visualizer sends commands (``tcp://127.0.0.1:PORT``).
        web_url: the page to open in a browser (``http://127.0.0.1:PORT/static/``).
    """

    process: Any
    zmq_url: str
    web_url: str

    def stop(self, timeout: float = 5.0) -> None:
        """Terminate the server process (kill it after ``timeout`` [s]) and reap it."""
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        for stream in (self.process.stdout, self.process.stderr):
            if stream is not None:
                stream.close()


def start_server(timeout: float = 30.0) -> Server:
    """Start meshcat's server on 127.0.0.1 in a subprocess and return its URLs.

    Raises:
        ModelError: when the server does not start within ``timeout`` [s].
    """
    import selectors

    proc = subprocess.Popen(
        [sys.executable, "-u", "-c", _SERVER_CODE],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,  # read by wait_for_browser; a few lines per connection
        stdin=subprocess.DEVNULL,
        bufsize=0,  # unbuffered: select() then sees every line that is not read yet
        start_new_session=True,  # Ctrl-C in a terminal reaches us, we stop the server
    )
    urls: dict[str, str] = {}
    deadline = time.monotonic() + timeout
    with selectors.DefaultSelector() as sel:
        sel.register(proc.stdout, selectors.EVENT_READ)
        while len(urls) < 2 and time.monotonic() < deadline and proc.poll() is None:
            if sel.select(timeout=0.2):
                key, _, value = proc.stdout.readline().decode("utf-8").strip().partition("=")
                if key in ("zmq_url", "web_url"):
                    urls[key] = value
    server = Server(proc, urls.get("zmq_url", ""), urls.get("web_url", ""))
    if len(urls) < 2:
        server.stop()
        raise ModelError(f"the meshcat server did not start within {timeout} s")
    return server


@dataclass(frozen=True)
class LiveViewer:
    """A meshcat viewer on a local server with the weld scene drawn.

    Attributes:
        server: the server (stop it with :meth:`close`).
        vis: the ``meshcat.Visualizer``; in Jupyter, ``vis.jupyter_cell()`` shows it.
        scene: the weld scene drawn on it.
    """

    server: Server
    vis: Any
    scene: WeldScene

    @property
    def url(self) -> str:
        """The page to open in a browser."""
        return self.server.web_url

    def jupyter_cell(self, height: int = 500) -> Any:
        """An IPython HTML object showing the viewer in a notebook cell."""
        return self.vis.jupyter_cell(height=height)

    def close(self) -> None:
        """Stop the server."""
        self.server.stop()

    def __enter__(self) -> LiveViewer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def live_viewer(
    cfg: Config,
    t: ArrayLike,
    q: ArrayLike,
    urdf: str | None = None,
    speed: float = DEFAULT_SPEED,
    max_frames: int = MAX_FRAMES,
    animate_in_browser: bool = True,
) -> LiveViewer:
    """Start a local meshcat server, draw the weld on it and return the viewer (for Jupyter).

    With ``animate_in_browser`` the browser gets the animation with meshcat's
    scrubber (Open Controls > Animations); otherwise drive it with :func:`play`.
    Call ``.close()`` (or use it as a context manager) to stop the server.

    Example:
        >>> lv = live_viewer(cfg, traj.t, traj.q)  # doctest: +SKIP
        >>> lv.jupyter_cell()  # doctest: +SKIP
    """
    import meshcat

    server = start_server()
    try:
        with contextlib.redirect_stdout(io.StringIO()):  # meshcat prints the URL itself
            vis = meshcat.Visualizer(zmq_url=server.zmq_url)
        scene = build_scene(vis, cfg, t, q, urdf, speed, max_frames)
        if animate_in_browser:
            vis.set_animation(scene.animation, play=True, repetitions=1)
    except BaseException:
        server.stop()
        raise
    return LiveViewer(server, vis, scene)


def wait_for_browser(viewer: LiveViewer, timeout: float) -> bool:
    """Wait up to ``timeout`` [s] for a browser to open the viewer; True if one did.

    meshcat's server logs ``opened: ...`` on stderr for every new browser
    connection (its own ``wait`` command would block the server until one comes).
    """
    import selectors

    stream = viewer.server.process.stderr
    deadline = time.monotonic() + max(timeout, 0.0)
    with selectors.DefaultSelector() as sel:
        sel.register(stream, selectors.EVENT_READ)
        while True:
            left = deadline - time.monotonic()
            if left <= 0.0 or viewer.server.process.poll() is not None:
                return False
            if sel.select(timeout=min(left, 0.2)):
                line = stream.readline()
                if not line:
                    return False
                if line.startswith(b"opened:"):
                    return True


def play(
    viewer: LiveViewer,
    loop: bool = False,
    on_frame: Callable[[float], None] | None = None,
    clock: Callable[[], float] = time.monotonic,
    sleep: Callable[[float], None] = time.sleep,
) -> int:
    """Play the weld on a live viewer, frame by frame in playback time.

    Args:
        viewer: from :func:`live_viewer` (with ``animate_in_browser=False``).
        loop: start again at the end until interrupted (Ctrl-C); else play once.
        on_frame: called with the weld time [s] of every frame shown.
        clock: monotonic clock [s].
        sleep: sleeps [s].

    Returns:
        The number of frames shown.
    """
    robot, bead, frames = viewer.scene.robot, viewer.scene.bead, viewer.scene.frames
    poses = geometry_poses(robot, frames.q)
    root = viewer.vis[ROOT]
    shown = 0
    while True:
        for k in range(bead.angle.size):
            root["bead"][f"s{k:03d}"].set_property("visible", False)
        visible = np.zeros(bead.angle.size, dtype=bool)
        start = clock()
        for f, tau in enumerate(frames.playback_time):
            delay = start + tau - clock()
            if delay > 0.0:
                sleep(delay)
            for i in robot.moving:
                root["robot"][robot.names[i]].set_transform(poses[f, i])
            now = bead.appear_weld_time <= frames.weld_time[f]
            for k in np.flatnonzero(now & ~visible):
                root["bead"][f"s{k:03d}"].set_property("visible", True)
            visible |= now
            shown += 1
            if on_frame is not None:
                on_frame(float(frames.weld_time[f]))
        if not loop:
            return shown


# --------------------------------------------------------------------------- headless browser
#: Flags that headless Chromium needs here (no GPU, no sandbox as root, no network).
CHROMIUM_ARGS = (
    "--no-sandbox",
    "--disable-gpu",
    "--use-angle=swiftshader",
    "--disable-background-networking",
    "--no-first-run",
    "--disable-component-update",
    "--disable-sync",
)
CHROMIUM = "/usr/bin/chromium"


@contextlib.contextmanager
def chromium_page(url: str, width: int = 1280, height: int = 800, executable: str = CHROMIUM):
    """Open ``url`` in headless Chromium (Playwright, a fresh profile) and yield the page.

    Needs the ``playwright`` Python package (a dev extra) and Debian's chromium;
    ``playwright install`` is not needed.
    """
    import tempfile

    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw, tempfile.TemporaryDirectory(prefix="pipeweld-chromium-") as prof:
        context = pw.chromium.launch_persistent_context(
            prof,
            executable_path=executable,
            headless=True,
            args=list(CHROMIUM_ARGS),
            viewport={"width": width, "height": height},
        )
        try:
            page = context.new_page()
            page.goto(url)
            yield page
        finally:
            context.close()


def screenshot_html(html_path: Any, png_path: Any, weld_time: float | None = None) -> bytes:
    """Screenshot an animation HTML file at a weld time [s] (default: three quarters).

    Returns:
        The PNG bytes (also written to ``png_path`` atomically when it is not None).
    """
    from pathlib import Path

    from pipeweld.writers import atomic_write_bytes

    with chromium_page(Path(html_path).resolve().as_uri()) as page:
        page.wait_for_function("window.pipeweld !== undefined")
        if weld_time is None:
            weld_time = page.evaluate(
                "window.pipeweld.weld_start + 0.75 * (window.pipeweld.weld_end"
                " - window.pipeweld.weld_start)"
            )
        page.evaluate(f"window.pipeweld.seek({float(weld_time)!r})")
        page.wait_for_timeout(500)
        png = page.screenshot()
    if png_path is not None:
        atomic_write_bytes(png_path, png)
    return png


def _main(argv: list[str] | None = None) -> int:
    """``python -m pipeweld.viewer HTML PNG [WELD_TIME]``: screenshot an animation.html."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) not in (2, 3):
        print("usage: python -m pipeweld.viewer HTML PNG [WELD_TIME_S]", file=sys.stderr)
        return 2
    screenshot_html(args[0], args[1], float(args[2]) if len(args) == 3 else None)
    print(f"wrote {args[1]}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(_main())
