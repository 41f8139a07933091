"""Keyframe tracks of a meshcat animation built from arrays, all frames at once.

meshcat's ``anim.at_frame(...).set_transform(m)`` converts one 4x4 pose at a time
(``meshcat.transformations.quaternion_from_matrix``: one ``numpy.linalg.eigh`` per
pose) and inserts it into its tracks one key at a time. :func:`quaternions_wxyz`
does the same arithmetic on a whole stack of poses (the same symmetric matrix K,
the same LAPACK eigensolver on every matrix of the stack, the same choice of the
largest eigenvalue and the same sign rule ``w >= 0``), so that the quaternions are
those meshcat computes, bit for bit (a test checks it), sign included where
``w == 0``. :func:`set_transform_track` writes the position and quaternion tracks
of one node into a meshcat ``Animation`` as ``set_transform`` would, frame by frame.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.exceptions import ConfigError

Array = NDArray[np.float64]


def quaternions_wxyz(matrices: ArrayLike) -> Array:
    """Unit quaternions (..., 4) as (w, x, y, z) of the rotations of (..., 4, 4) poses.

    The vectorised form of ``meshcat.transformations.quaternion_from_matrix``
    (``isprecise=False``): the eigenvector of Bar-Itzhack's matrix K of the largest
    eigenvalue, turned so that ``w >= 0``.

    Args:
        matrices: (..., 4, 4) homogeneous poses (or (..., 3, 3) rotations).

    Returns:
        (..., 4) quaternions, w first.
    """
    m = np.asarray(matrices, dtype=np.float64)
    m00, m01, m02 = m[..., 0, 0], m[..., 0, 1], m[..., 0, 2]
    m10, m11, m12 = m[..., 1, 0], m[..., 1, 1], m[..., 1, 2]
    m20, m21, m22 = m[..., 2, 0], m[..., 2, 1], m[..., 2, 2]
    k = np.zeros(m.shape[:-2] + (4, 4))  # lower triangle only, as meshcat's (eigh reads it)
    k[..., 0, 0] = m00 - m11 - m22
    k[..., 1, 0] = m01 + m10
    k[..., 1, 1] = m11 - m00 - m22
    k[..., 2, 0] = m02 + m20
    k[..., 2, 1] = m12 + m21
    k[..., 2, 2] = m22 - m00 - m11
    k[..., 3, 0] = m21 - m12
    k[..., 3, 1] = m02 - m20
    k[..., 3, 2] = m10 - m01
    k[..., 3, 3] = m00 + m11 + m22
    k /= 3.0
    w, v = np.linalg.eigh(k)
    best = np.argmax(w, axis=-1)[..., None, None]
    q = np.take_along_axis(v, best, axis=-1)[..., 0][..., [3, 0, 1, 2]]
    flip = q[..., 0] < 0.0
    q[flip] = np.negative(q[flip])
    return q


def set_transform_track(animation: Any, path: Any, times: ArrayLike, poses: ArrayLike) -> None:
    """Key the poses (F, 4, 4) of the node at ``path`` at ``times`` (F,) into ``animation``.

    The same tracks as ``animation.at_frame(node, t).set_transform(pose)`` for each
    frame in turn: a ``position`` (vector3) and a ``quaternion`` (x, y, z, w) track,
    keys in time order (``times`` must not decrease), in the node's clip.

    Args:
        animation: a ``meshcat.animation.Animation``.
        path: the node's ``meshcat.path.Path`` (``vis[...].path``).
        times: (F,) key times, in the animation's frames.
        poses: (F, 4, 4) homogeneous poses.
    """
    # Here, not at the top: meshcat ~0.15 s more on `pipeweld --help`.
    from meshcat.animation import AnimationClip, AnimationTrack

    times = np.asarray(times, dtype=np.float64)
    poses = np.asarray(poses, dtype=np.float64)
    if times.ndim != 1 or poses.shape != (times.size, 4, 4):
        raise ConfigError("poses", poses.shape, f"an array of shape ({times.size}, 4, 4)")
    if np.any(np.diff(times) < 0.0):
        raise ConfigError("times", "decreasing", "non-decreasing key times")
    if path not in animation.clips:
        animation.clips[path] = AnimationClip(fps=animation.default_framerate)
    clip = animation.clips[path]
    frames = times.tolist()
    quaternion = quaternions_wxyz(poses)[:, [1, 2, 3, 0]]
    for name, jstype, values in (
        ("position", "vector3", poses[:, :3, 3].tolist()),
        ("quaternion", "quaternion", quaternion.tolist()),
    ):
        if name in clip.tracks:  # keys already there: insert each in order, as meshcat does
            for frame, value in zip(frames, values, strict=True):
                clip.set_property(frame, name, jstype, value)
        else:
            clip.tracks[name] = AnimationTrack(name, jstype, frames=list(frames), values=values)
