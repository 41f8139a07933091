"""Meshcat scene of the weld: the robot, the workcell, the growing bead, and its animation.

The scene, in the world frame of the project (x from the plinth axis toward the
pipe, z up, y along the joint axes; the arm moves in x-z planes, each link in the
layer the construction gives it, :func:`pipeweld.geometry.construction.arm_layout`):

* the robot links, drawn from the visual elements of the URDF
  (:mod:`pipeweld.robot.visual_geometry`) in the URDF's colours and layers: the link
  boxes, the column (link 1) at its y, the torch cylinder on link 6; a dark axle at
  every joint 2..6 through the two links it joins (it spans their layers) and a
  green sphere at the tip;
* the pipe (a blue cylinder along y), the floor, the plinth mast at the column's y,
  the seam circle (radius R + standoff, cyan) and a red weld bead that grows on the
  pipe surface behind the tip as the weld advances (drawn wider than a real bead, so
  that it reads at the scale of the scene), both in the seam plane y = seam_y.

:func:`build_scene` draws it on any meshcat ``Visualizer`` and builds the meshcat
``Animation`` of the weld frames (:mod:`pipeweld.animation.frames`). Where it is
shown: :mod:`pipeweld.animation.html_page` (a self-contained static page, no server),
:mod:`pipeweld.animation.live_server` (a live viewer on 127.0.0.1) and
``tests/browser_support.py`` (headless Chromium screenshots, not shipped).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.animation.frames import (
    DEFAULT_SPEED,
    MAX_FRAMES,
    Bead,
    Frames,
    bead_segments,
    resample_frames,
)
from pipeweld.animation.keyframes import set_transform_track
from pipeweld.config.job_config import Config
from pipeweld.exceptions import ModelError
from pipeweld.geometry.construction import arm_layout
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.robot.description import render_robot_urdf
from pipeweld.robot.visual_geometry import RobotGeometry, geometry_poses, robot_geometry

if TYPE_CHECKING:
    from meshcat import Visualizer
    from meshcat.animation import Animation

Array = NDArray[np.float64]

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
BEAD_WIDTH = 0.06  # along the pipe axis, drawn [m]
BEAD_HEIGHT = 0.01  # radial, on the pipe surface [m]
PLINTH_WIDTH = 0.08  # the plinth mast along x, drawn [m]
#: The mast is drawn this much shallower than the column on each side, and the axles
#: this much longer than the layers they join: coincident faces would flicker.
FACE_INSET = 0.0005  # [m]
JOINT_RADIUS = 0.025  # joint axles [m]
TIP_RADIUS = 0.035  # electrode tip sphere [m]
ROOT = "pipeweld"  # meshcat path of the scene


# --------------------------------------------------------------------------- nodes
def bead_node(root: Visualizer, k: int) -> Visualizer:
    """The meshcat node of bead segment ``k`` under the scene node ``root``."""
    return root["bead"][f"s{k:03d}"]


def pose_robot(root: Visualizer, robot: RobotGeometry, poses: Array, which: Iterable[int]) -> None:
    """Set the world poses (G, 4, 4) of the visual geometries ``which`` under ``root``.

    ``root`` is the scene node, live or an animation frame of it.
    """
    for i in which:
        root["robot"][robot.names[i]].set_transform(poses[i])


def _translation(x: float, y: float, z: float) -> Array:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def _colour(rgba: ArrayLike) -> int:
    rgb = np.asarray(rgba, dtype=float)[:3]
    r, g, b = (int(round(255 * min(max(float(c), 0.0), 1.0))) for c in rgb)
    return (r << 16) | (g << 8) | b


# --------------------------------------------------------------------------- scene
def scene_bounds(cfg: Config, frames: Frames) -> tuple[Array, Array]:
    """Lower and upper corners (x, z) [m] of the joints, tip, pipe and plinth over all frames."""
    pts = forward_kinematics(frames.q, cfg.robot.lengths).joint_positions_in_world.reshape(-1, 2)
    centre = np.array([cfg.pipe.distance, cfg.pipe.centre_height])
    r = cfg.pipe.radius
    pts = np.vstack([pts, centre - r, centre + r, [[0.0, 0.0]]])
    return pts.min(axis=0), pts.max(axis=0)


def _draw_stage(vis: Visualizer, cfg: Config, lo: Array, hi: Array) -> None:
    """Centre the scene on meshcat's origin, hide grid and axes, set background and camera."""
    mid = 0.5 * (lo + hi)
    size = hi - lo
    vis[ROOT].set_transform(_translation(-mid[0], 0.0, -mid[1]))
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


def _draw_workcell(
    root: Visualizer, cfg: Config, lo: Array, hi: Array, plinth_height: float
) -> None:
    """Draw the floor, the plinth mast (``plinth_height`` [m]), the pipe and the seam.

    The mast stands at the column's y with the column's depth; the pipe and the seam
    circle are centred on the seam plane (the plane of link 6).
    """
    # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
    import meshcat.geometry as g

    p = cfg.pipe
    layout = arm_layout(cfg)
    column, seam_y = layout.body("column"), layout.seam_y
    x0, x1 = float(lo[0]) - 0.5, float(hi[0]) + 0.5
    root["floor"].set_object(
        g.Box([x1 - x0, p.length + 1.0, 0.02]), g.MeshLambertMaterial(color=COLOURS["floor"])
    )
    root["floor"].set_transform(_translation(0.5 * (x0 + x1), seam_y, -0.01))
    root["plinth"].set_object(
        g.Box([PLINTH_WIDTH, 2.0 * (column.half_depth - FACE_INSET), plinth_height]),
        g.MeshLambertMaterial(color=COLOURS["plinth"]),
    )
    root["plinth"].set_transform(_translation(0.0, column.y_centre, 0.5 * plinth_height))
    root["pipe"].set_object(
        g.Cylinder(p.length, p.radius), g.MeshLambertMaterial(color=COLOURS["pipe"])
    )
    root["pipe"].set_transform(_translation(p.distance, seam_y, p.centre_height))
    a = np.linspace(0.0, 2.0 * np.pi, 181)
    rs = cfg.seam_radius
    circle = np.stack(
        [p.distance + rs * np.cos(a), np.full_like(a, seam_y), p.centre_height + rs * np.sin(a)]
    ).astype(np.float32)
    root["seam"].set_object(
        g.LineLoop(g.PointsGeometry(circle), g.LineBasicMaterial(color=COLOURS["seam"]))
    )


def _draw_bead(root: Visualizer, cfg: Config, bead: Bead) -> None:
    """Draw every bead segment on the pipe surface, hidden."""
    # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
    import meshcat.geometry as g

    p = cfg.pipe
    seam_y = arm_layout(cfg).seam_y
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
        m[:3, 3] = (p.distance + rb * c, seam_y, p.centre_height + rb * s)
        node = bead_node(root, k)
        node.set_object(bead_box, bead_material)
        node.set_transform(m)
        node.set_property("visible", False)


#: meshcat's cylinder lies along its local y, a URDF (coal) cylinder along z: this turn
#: (+90 deg about x) takes the one onto the other.
CYLINDER_TO_URDF = np.array(
    [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
)


def _draw_robot(root: Visualizer, robot: RobotGeometry, q: Array) -> None:
    """Draw the URDF's boxes and cylinders at ``q`` (6,), the joint axles and the tip.

    A cylinder (the torch) is drawn on a child node ``shape`` turned by
    :data:`CYLINDER_TO_URDF`, so that its geometry node keeps the URDF pose (and the
    animation moves every node the same way).
    """
    # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
    import meshcat.geometry as g

    for i, geom in enumerate(robot.visual.geometryObjects):
        shape, node = geom.geometry, root["robot"][robot.names[i]]
        material = g.MeshLambertMaterial(color=_colour(geom.meshColor))
        if hasattr(shape, "halfSide"):
            node.set_object(g.Box(list(2.0 * np.asarray(shape.halfSide))), material)
        elif hasattr(shape, "halfLength") and hasattr(shape, "radius"):
            node["shape"].set_object(
                g.Cylinder(2.0 * float(shape.halfLength), float(shape.radius)), material
            )
            node["shape"].set_transform(CYLINDER_TO_URDF)
        else:
            raise ModelError(f"visual geometry {geom.name!r} is neither a box nor a cylinder")
    pose_robot(root, robot, geometry_poses(robot, q)[0], range(robot.visual.ngeoms))
    for k, (i, local, kind) in enumerate(robot.markers):
        marker = root["robot"][robot.names[i]][f"{kind}{k}"]
        material = g.MeshLambertMaterial(color=COLOURS[kind])
        if kind == "tip":
            marker.set_object(g.Sphere(TIP_RADIUS), material)
            marker.set_transform(local)
        else:  # an axle along the joint axis (the pose's z), as long as the layers it joins
            length = robot.marker_lengths[k] + 2.0 * FACE_INSET
            marker.set_object(g.Cylinder(length, JOINT_RADIUS), material)
            marker.set_transform(local @ CYLINDER_TO_URDF)


def draw_scene(
    vis: Visualizer, cfg: Config, robot: RobotGeometry, frames: Frames, bead: Bead
) -> None:
    """Draw the scene at the first frame on a meshcat ``Visualizer``, bead hidden.

    Everything lies under the node :data:`ROOT`, translated so that the middle of
    the scene is at meshcat's origin (the orbit camera's target).
    """
    lo, hi = scene_bounds(cfg, frames)
    _draw_stage(vis, cfg, lo, hi)
    root = vis[ROOT]
    _draw_workcell(root, cfg, lo, hi, float(np.max(frames.q[:, 0])))
    _draw_bead(root, cfg, bead)
    _draw_robot(root, robot, frames.q[:1])


# --------------------------------------------------------------------------- animation
def weld_animation(vis: Visualizer, robot: RobotGeometry, frames: Frames, bead: Bead) -> Animation:
    """Return the meshcat ``Animation`` of the robot and the bead, times in playback seconds.

    Args:
        vis: the ``Visualizer`` the scene was drawn on (for its paths).
        robot: the robot geometry.
        frames: the resampled weld.
        bead: the bead segments.
    """
    # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
    from meshcat.animation import Animation

    anim = Animation(default_framerate=1)  # key times are seconds
    poses = geometry_poses(robot, frames.q)
    for i in robot.moving:  # all frames of a node at once, the keys meshcat's at_frame makes
        path = vis[ROOT]["robot"][robot.names[i]].path
        set_transform_track(anim, path, frames.playback_time, poses[:, i])
    t0 = frames.weld_time[0]
    for k, t_appear in enumerate(bead.appear_weld_time):
        tau = float((t_appear - t0) / frames.speed)
        if tau > 0.0:
            bead_node(anim.at_frame(vis[ROOT], 0.0), k).set_property("visible", "boolean", False)
        bead_node(anim.at_frame(vis[ROOT], tau), k).set_property("visible", "boolean", True)
    return anim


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
    animation: Animation


def build_scene(
    vis: Visualizer,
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
        q: (N, 6) joint positions [m, rad].
        urdf: robot URDF text; ``None`` renders it from ``cfg``.
        speed: weld seconds per playback second.
        max_frames: most animation frames.
    """
    frames = resample_frames(t, q, max_frames, speed)
    robot = robot_geometry(urdf if urdf is not None else render_robot_urdf(cfg))
    bead = bead_segments(cfg, t, q)
    draw_scene(vis, cfg, robot, frames, bead)
    return WeldScene(frames, robot, bead, weld_animation(vis, robot, frames, bead))
