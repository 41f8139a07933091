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
