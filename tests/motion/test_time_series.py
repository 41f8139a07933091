"""Tests of motion.time_series: the time-weighted RMS against closed forms, degenerate input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.motion.time_series import rms_in_time


def test_rms_of_a_sinusoid_constant_and_ramp_equal_their_closed_forms():
    # Uneven samples (a short last step): the trapezoid weights each by its time.
    period = 7.05  # [s]
    t = np.concatenate([np.linspace(0.0, 7.0, 2001), [period]])
    values = np.column_stack([np.sin(2 * np.pi * t / period), np.full_like(t, -3.0), t])
    rms = rms_in_time(t, values)
    assert rms.shape == (3,)
    np.testing.assert_allclose(rms[0], 1 / math.sqrt(2), rtol=1e-5)  # A / sqrt(2)
    np.testing.assert_allclose(rms[1], 3.0, rtol=1e-12)
    np.testing.assert_allclose(rms[2], period / math.sqrt(3), rtol=1e-5)  # sqrt(int t^2 / T)


def test_sample_weights_are_the_time_they_stand_for():
    # 1 for 9 s then 10 for 1 s, sampled densely before and sparsely after the step:
    # the plain RMS of the samples would be near 1, the time-weighted one is sqrt(10.9).
    t = np.concatenate([np.linspace(0.0, 9.0, 901), np.linspace(9.0 + 1e-9, 10.0, 3)])
    v = np.where(t < 9.0 + 1e-10, 1.0, 10.0)
    expected = math.sqrt((9.0 * 1.0 + 1.0 * 100.0) / 10.0)
    np.testing.assert_allclose(rms_in_time(t, v), expected, rtol=1e-7)
    assert abs(np.sqrt(np.mean(v**2)) - expected) > 1.0  # the weighting matters here


def test_rms_of_a_1d_series_is_the_column_rms():
    rng = np.random.default_rng(4)
    t = np.sort(rng.uniform(0.0, 5.0, 50))
    v = rng.normal(size=50)
    assert rms_in_time(t, v).shape == ()
    np.testing.assert_array_equal(rms_in_time(t, v), rms_in_time(t, v[:, None])[0])


@pytest.mark.parametrize(
    "t, v, expected",
    [
        ([2.0], [[3.0, -4.0]], [3.0, 4.0]),  # one sample: no time to weight by
        ([1.0, 1.0, 1.0], [1.0, 2.0, 2.0], math.sqrt(3.0)),  # t does not advance
        ([3.0, 1.0], [1.0, 7.0], 5.0),  # t runs backwards
    ],
)
def test_degenerate_times_give_the_plain_rms(t, v, expected):
    np.testing.assert_allclose(rms_in_time(t, v), expected, rtol=1e-15)


@pytest.mark.parametrize("t, v", [([], []), ([0.0, 1.0], [1.0, 2.0, 3.0]), ([0.0, 1.0], 2.0)])
def test_no_sample_or_mismatched_rows_raise(t, v):
    with pytest.raises(ValueError, match="rms_in_time"):
        rms_in_time(t, v)
