"""Tests of animation.scene: the scene and its animation, read back from the recorded commands."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.animation.frames import DEFAULT_SPEED, MAX_FRAMES, bead_segments, resample_frames
from pipeweld.animation.html_page import animation_html
from pipeweld.geometry.kinematics import forward_kinematics
from tests.viewer_support import decoded_commands, synthetic_q

pytestmark = pytest.mark.filterwarnings("ignore:zmq.eventloop.ioloop:DeprecationWarning")


# --------------------------------------------------------------------------- bead
def test_a_still_robot_lays_no_bead(paper_cfg, paper_urdf):
    t = np.linspace(0.0, 10.0, 11)
    q = np.tile(synthetic_q(t)[:1], (11, 1))
    bead = bead_segments(paper_cfg, t, q)
    assert bead.angle.size == 0 and bead.appear_weld_time.size == 0
    html = animation_html(paper_cfg, t, q, paper_urdf)
    assert not any("/bead/" in c["path"] for c in decoded_commands(html))


# --------------------------------------------------------------------------- animation
def test_html_animation_holds_the_resampled_robot_motion(paper_cfg, paper_weld, paper_html):
    t, _, q = paper_weld
    commands = decoded_commands(paper_html)
    assert commands[-1]["type"] == "set_animation"  # after every object it animates
    clips = {a["path"]: a["clip"] for a in commands[-1]["animations"]}
    link3 = clips["/meshcat/pipeweld/robot/link3_0"]
    track = next(tr for tr in link3["tracks"] if tr["name"] == ".position")
    assert len(track["keys"]) == MAX_FRAMES
    times = np.array([k["time"] for k in track["keys"]]) / link3["fps"]
    np.testing.assert_allclose(times[-1], (t[-1] - t[0]) / DEFAULT_SPEED, rtol=1e-6)
    frames = resample_frames(t, q)
    joints = forward_kinematics(frames.q, paper_cfg.robot.lengths).joint_positions_in_world
    mid = 0.5 * (joints[:, 1] + joints[:, 2])  # link 3 runs from joint 3 to joint 4
    pos = np.array([k["value"] for k in track["keys"]])
    np.testing.assert_allclose(pos[:, [0, 2]], mid, atol=2e-5)  # packed as float32
    bead = [p for p in clips if "/bead/" in p]
    assert len(bead) == 180
    first = clips[bead[0]]["tracks"][0]
    assert first["name"] == ".visible"
    assert [k["value"] for k in first["keys"]] == [False, True]


# --------------------------------------------------------------------------- the layers
def transforms_of(commands: list[dict]) -> dict[str, np.ndarray]:
    """The last 4x4 transform set on every path (meshcat packs them column-major)."""
    return {c["path"]: np.array(c["matrix"]).reshape(4, 4).T for c in commands
            if c["type"] == "set_transform"}


def objects_of(commands: list[dict]) -> dict[str, dict]:
    """The geometry of the object set on every path."""
    return {c["path"]: c["object"]["geometries"][0] for c in commands
            if c["type"] == "set_object"}


@pytest.mark.parametrize("override", [{}, {"construction.side": "-y",
                                           "construction.column": "in_plane"}])
def test_the_scene_draws_every_body_in_its_layer(override, paper_cfg):
    """Links, column, torch, pipe, seam and bead at the y arm_layout gives them.

    The torch is checked against the closed-form FK: a cylinder of the torch's size,
    along link 6, between the back of the torch and the nozzle.
    """
    from pipeweld.geometry.construction import arm_layout

    cfg = paper_cfg.replace(**override)
    layout = arm_layout(cfg)
    t = np.linspace(0.0, 60.0, 61)
    q = synthetic_q(t)
    commands = decoded_commands(animation_html(cfg, t, q))
    tf, obj = transforms_of(commands), objects_of(commands)
    root = "/meshcat/pipeweld"
    atol = 1e-6 * (1.0 + np.abs(tf[f"{root}/pipe"][:3, 3]).max())  # float32
    assert layout.seam_y != 0.0
    for name in ("pipe", "floor"):
        assert tf[f"{root}/{name}"][1, 3] == pytest.approx(layout.seam_y, abs=atol)
    column = layout.body("column")
    assert tf[f"{root}/plinth"][1, 3] == pytest.approx(column.y_centre, abs=atol)
    depth = obj[f"{root}/plinth"]["height"]  # just inside the column's faces, so none flickers
    assert 2 * column.half_depth - 0.002 < depth < 2 * column.half_depth
    assert tf[f"{root}/robot/link1_0"][1, 3] == pytest.approx(column.y_centre, abs=atol)
    for k in range(2, 7):  # the first frame's pose
        y = tf[f"{root}/robot/link{k}_0"][1, 3]
        assert y == pytest.approx(layout.body(f"link{k}").y_centre, abs=atol)
    seam = obj[f"{root}/seam"]["data"]["attributes"]["position"]["array"]
    circle = np.frombuffer(seam.data, dtype=np.float32).reshape(-1, 3)
    np.testing.assert_allclose(circle[:, 1], layout.seam_y, atol=atol)
    bead = [m for path, m in tf.items() if "/bead/" in path]
    assert bead and all(m[1, 3] == pytest.approx(layout.seam_y, abs=atol) for m in bead)
    # the torch: a cylinder turned onto link 6's axis, centred between its back and nozzle
    torch = tf[f"{root}/robot/torch_0"] @ tf[f"{root}/robot/torch_0/shape"]
    cyl = obj[f"{root}/robot/torch_0/shape"]
    assert cyl["type"] == "CylinderGeometry"
    assert cyl["height"] == pytest.approx(cfg.torch.length, rel=1e-6)
    assert cyl["radiusTop"] == pytest.approx(cfg.torch.radius, rel=1e-6)
    fk = forward_kinematics(q[:1], cfg.robot.lengths)
    j6, tip = fk.joint_positions_in_world[0, 4], fk.tip_position_in_world[0]
    along = (tip - j6) / np.linalg.norm(tip - j6)
    middle = tip - (cfg.torch.stickout + 0.5 * cfg.torch.length) * along
    np.testing.assert_allclose(torch[[0, 2], 3], middle, atol=atol)
    assert torch[1, 3] == pytest.approx(layout.seam_y, abs=atol)
    np.testing.assert_allclose(np.abs(torch[[0, 2], 1] @ along), 1.0, rtol=1e-6)  # meshcat y
