"""Tests of animation.keyframes: the quaternions meshcat computes, and the tracks it keys."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.animation.keyframes import quaternions_wxyz, set_transform_track
from pipeweld.exceptions import ConfigError

pytestmark = pytest.mark.filterwarnings("ignore:zmq.eventloop.ioloop:DeprecationWarning")


def _rotation(axis, angle: float) -> np.ndarray:
    """Rodrigues' formula: the 4x4 pose turning ``angle`` [rad] about ``axis``."""
    k = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    m = np.eye(4)
    m[:3, :3] = np.eye(3) + np.sin(angle) * cross + (1.0 - np.cos(angle)) * cross @ cross
    return m


def _poses(seed: int = 3, n: int = 400) -> np.ndarray:
    """Random poses, rotations about -y (the joint axes) and the awkward ones (w = 0)."""
    rng = np.random.default_rng(seed)
    random_axes = [_rotation(rng.normal(size=3), a) for a in rng.uniform(-np.pi, np.pi, n)]
    about_y = [_rotation([0.0, -1.0, 0.0], a) for a in np.linspace(-np.pi, np.pi, 73)]
    half_turns = [_rotation(ax, np.pi) for ax in np.eye(3)] + [np.diag([1.0, -1.0, -1.0, 1.0])]
    poses = np.array(random_axes + about_y + half_turns + [np.eye(4)])
    poses[:, :3, 3] = rng.normal(size=(len(poses), 3))
    return poses


def test_quaternions_are_meshcats_bit_for_bit_sign_included():
    import meshcat.transformations as tf

    poses = _poses()
    ours = quaternions_wxyz(poses)
    theirs = np.array([tf.quaternion_from_matrix(m) for m in poses])
    np.testing.assert_array_equal(ours.view(np.uint64), theirs.view(np.uint64))
    assert np.all(ours[:, 0] >= 0.0)
    stacked = quaternions_wxyz(poses[:476].reshape(4, 119, 4, 4))  # any leading shape
    np.testing.assert_array_equal(stacked.reshape(-1, 4), ours[:476])


def test_quaternions_rotate_as_pinocchios_do():
    """Against Pinocchio's own conversion (x, y, z, w), up to the sign of the quaternion."""
    import pinocchio as pin

    poses = _poses(seed=5)
    ours = quaternions_wxyz(poses)
    for q, m in zip(ours, poses, strict=True):
        coeffs = np.asarray(pin.Quaternion(m[:3, :3]).coeffs())  # x, y, z, w
        pin_wxyz = np.r_[coeffs[3], coeffs[:3]]
        sign = 1.0 if np.dot(pin_wxyz, q) >= 0.0 else -1.0
        np.testing.assert_allclose(q, sign * pin_wxyz, atol=1e-12)
        back = np.asarray(pin.Quaternion(q[0], q[1], q[2], q[3]).toRotationMatrix())
        np.testing.assert_allclose(back, m[:3, :3], atol=1e-12)


def _meshcat_keyed(times, poses, path):
    """The animation meshcat's own at_frame(...).set_transform keys, frame by frame."""
    import meshcat
    from meshcat.animation import Animation

    from pipeweld.animation.html_page import _RecordingWindow

    anim = Animation(default_framerate=1)
    vis = meshcat.Visualizer(window=_RecordingWindow())
    for tau, m in zip(times, poses, strict=True):
        with anim.at_frame(vis, float(tau)) as frame:
            frame[path].set_transform(m)
    return anim, vis[path].path


def test_tracks_equal_meshcats_at_frame_keys():
    from meshcat.animation import Animation

    poses = _poses(seed=7, n=50)
    times = np.sort(np.random.default_rng(7).uniform(0.0, 20.0, len(poses)))
    times[3] = times[2]  # equal times keep their order
    theirs, path = _meshcat_keyed(times, poses, "pipeweld/robot/link2_0")
    ours = Animation(default_framerate=1)
    set_transform_track(ours, path, times, poses)
    assert ours.lower() == theirs.lower()
    assert list(ours.clips) == [path]
    keys = ours.lower()[0]["clip"]["tracks"][0]["keys"]
    assert [type(k["time"]) for k in keys] == [float] * len(poses)


def test_tracks_into_a_clip_with_keys_insert_in_time_order():
    from meshcat.animation import Animation

    poses = _poses(seed=9, n=20)
    times = np.linspace(0.0, 10.0, len(poses))
    theirs, path = _meshcat_keyed(times, poses, "a/b")
    ours = Animation(default_framerate=1)
    set_transform_track(ours, path, times[1::2], poses[1::2])
    set_transform_track(ours, path, times[::2], poses[::2])
    assert ours.lower() == theirs.lower()


def test_bad_keys_are_refused():
    from meshcat.animation import Animation
    from meshcat.path import Path

    poses = _poses(n=3)[:3]
    with pytest.raises(ConfigError, match="poses"):
        set_transform_track(Animation(), Path(("a",)), [0.0, 1.0], poses)
    with pytest.raises(ConfigError, match="times"):
        set_transform_track(Animation(), Path(("a",)), [0.0, 2.0, 1.0], poses)
