"""Tests of animation.frames: resampling the weld in time, the bead's segments."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.animation.frames import BEAD_SEGMENT, bead_segments, resample_frames
from pipeweld.exceptions import ConfigError
from tests.viewer_support import synthetic_q


# --------------------------------------------------------------------------- frames
def test_resample_caps_frames_and_interpolates_exactly():
    t = np.linspace(5.0, 650.0, 6451)
    rng = np.random.default_rng(7)
    a, b = rng.normal(size=6), rng.normal(size=6)
    q = a + np.outer(t, b)  # linear in t: linear interpolation is exact
    frames = resample_frames(t, q, max_frames=600, speed=30.0)
    assert frames.q.shape == (600, 6)
    assert frames.weld_time[0] == t[0] and frames.weld_time[-1] == t[-1]
    np.testing.assert_allclose(frames.q, a + np.outer(frames.weld_time, b), rtol=0, atol=1e-9)
    np.testing.assert_allclose(frames.playback_time, (frames.weld_time - 5.0) / 30.0, atol=1e-12)
    assert frames.playback_time[-1] == pytest.approx(645.0 / 30.0, rel=1e-12)
    short = resample_frames(t[:50], q[:50], max_frames=600)
    np.testing.assert_allclose(short.q, q[:50], atol=1e-12)  # fewer samples than the cap


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"speed": 0.0}, "speed"),
        ({"speed": float("nan")}, "speed"),
        ({"max_frames": 1}, "frames"),
        ({"max_frames": 2.5}, "frames"),
    ],
)
def test_resample_rejects_bad_settings(kwargs, field):
    t = np.linspace(0.0, 1.0, 10)
    with pytest.raises(ConfigError) as err:
        resample_frames(t, synthetic_q(t), **kwargs)
    assert err.value.field == field


def test_resample_rejects_bad_trajectories():
    t = np.linspace(0.0, 1.0, 10)
    with pytest.raises(ConfigError, match="q"):
        resample_frames(t, synthetic_q(t)[:, :5])
    with pytest.raises(ConfigError, match="increasing"):
        resample_frames(t[::-1], synthetic_q(t))
    bad = synthetic_q(t)
    bad[3, 2] = np.inf
    with pytest.raises(ConfigError, match="finite"):
        resample_frames(t, bad)


# --------------------------------------------------------------------------- bead
def test_bead_follows_the_seam_angle_of_the_time_law(paper_cfg, paper_weld):
    t, phi, q = paper_weld
    bead = bead_segments(paper_cfg, t, q)
    sweep = 2 * np.pi + paper_cfg.weld.overlap
    assert bead.angle.size == math.ceil(sweep / BEAD_SEGMENT - 1e-9)
    assert bead.length * bead.angle.size == pytest.approx(sweep, rel=1e-6)
    # Independent: a segment appears at the first sample where the law's phi passed its end.
    ends = bead.length * np.arange(1, bead.angle.size + 1)
    expected = t[np.searchsorted(np.abs(phi - phi[0]), ends - 1e-7)]
    np.testing.assert_allclose(bead.appear_weld_time, expected, atol=1.01 * paper_cfg.weld.dt)
    np.testing.assert_allclose(bead.angle, phi[0] + ends - 0.5 * bead.length, atol=1e-6)
    assert np.all(np.diff(bead.appear_weld_time) >= 0.0)
    assert bead.appear_weld_time[-1] == pytest.approx(t[-1], abs=paper_cfg.weld.dt)


def test_bead_of_a_clockwise_sweep_runs_backward(paper_cfg):
    t = np.linspace(0.0, 10.0, 201)
    q = synthetic_q(t)
    fwd = bead_segments(paper_cfg, t, q)
    # Reverse the motion in time: the same sweep in the other direction.
    back = bead_segments(paper_cfg, t, q[::-1])
    assert back.angle.size == fwd.angle.size
    assert back.length == pytest.approx(fwd.length, rel=1e-12)
