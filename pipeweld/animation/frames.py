"""The weld resampled for display: animation frames in time and the bead's segments.

The weld is resampled in time to at most :data:`MAX_FRAMES` frames and played
``speed`` times faster than real time (default :data:`DEFAULT_SPEED`: a
10-minute weld plays in 20 s). The weld bead is split into segments of about
:data:`BEAD_SEGMENT` along the seam, each appearing once the electrode tip has
swept past it. Pure functions of the trajectory; nothing here draws.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipeweld.config.job_config import Config
from pipeweld.exceptions import ConfigError
from pipeweld.geometry.kinematics import forward_kinematics

Array = NDArray[np.float64]

#: Most frames in an animation; longer trajectories are resampled in time.
MAX_FRAMES = 600
#: Default playback speed: weld seconds per playback second (600 s weld in 20 s).
DEFAULT_SPEED = 30.0
BEAD_SEGMENT = math.radians(2.0)  # angular length of a bead segment [rad]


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
        q: (N, 6) joint positions [m, rad]; interpolated linearly (q must be unwrapped).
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
