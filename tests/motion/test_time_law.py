"""Tests of the seam time law: constant speed, C² ramps, analytic derivatives, sampling."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pipeweld.config.loading import load_config
from pipeweld.exceptions import ConfigError
from pipeweld.geometry.seam import seam_angles, seam_from_config
from pipeweld.motion.time_law import TimeLaw, smoothstep, time_law_from_config


def _law(**kw) -> TimeLaw:
    args = dict(phi_start=0.3, phi_end=0.3 + 2 * math.pi, seam_radius=0.505,
                travel_speed=0.005, ramp_time=2.0)
    args.update(kw)
    return TimeLaw(**args)


def test_smoothstep_derivatives_match_finite_differences():
    u = np.linspace(0.01, 0.99, 97)
    eps = 1e-6
    big_h, h, dh, d2h = smoothstep(u)
    hp = smoothstep(u + eps)
    hm = smoothstep(u - eps)
    np.testing.assert_allclose((hp[0] - hm[0]) / (2 * eps), h, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose((hp[1] - hm[1]) / (2 * eps), dh, rtol=1e-8, atol=1e-9)
    np.testing.assert_allclose((hp[2] - hm[2]) / (2 * eps), d2h, rtol=1e-7, atol=1e-8)
    ends = smoothstep(np.array([0.0, 1.0]))
    np.testing.assert_allclose(ends[0], [0.0, 0.5], atol=1e-15)
    np.testing.assert_allclose(ends[1], [0.0, 1.0], atol=1e-15)
    np.testing.assert_allclose(ends[2], [0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(ends[3], [0.0, 0.0], atol=1e-12)


def test_duration_and_arc_length_closed_form():
    law = _law()
    s = 0.505 * 2 * math.pi
    assert law.arc_length == pytest.approx(s, rel=1e-15)
    assert law.duration == pytest.approx(s / 0.005 + 2.0, rel=1e-15)
    end = law.evaluate([law.duration])
    assert end.arc[0] == pytest.approx(s, rel=1e-14)
    assert end.phi[0] == pytest.approx(law.phi_end, abs=1e-12)
    start = law.evaluate([0.0])
    assert start.phi[0] == law.phi_start


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_derivatives_match_central_differences(seed):
    rng = np.random.default_rng(seed)
    law = _law(travel_speed=rng.uniform(0.002, 0.05), ramp_time=rng.uniform(0.5, 5.0),
               seam_radius=rng.uniform(0.1, 1.0))
    t = rng.uniform(0.0, law.duration, 400)
    t = np.concatenate([t, rng.uniform(0.0, law.ramp_time, 50),
                        law.duration - rng.uniform(0.0, law.ramp_time, 50)])
    h = 1e-4  # [s]
    a, p, m = law.evaluate(t), law.evaluate(t + h), law.evaluate(t - h)
    scale_v = law.travel_speed / law.seam_radius
    scale_a = law.peak_tangential_acceleration / law.seam_radius
    np.testing.assert_allclose((p.phi - m.phi) / (2 * h), a.dphi, rtol=0, atol=1e-6 * scale_v)
    np.testing.assert_allclose((p.dphi - m.dphi) / (2 * h), a.ddphi, rtol=0, atol=1e-6 * scale_a)
    np.testing.assert_allclose((p.arc - m.arc) / (2 * h), a.speed, rtol=0,
                               atol=1e-6 * law.travel_speed)


def test_speed_constant_between_ramps_and_rest_at_ends():
    law = _law()
    t = np.linspace(law.ramp_time, law.duration - law.ramp_time, 5001)
    s = law.evaluate(t)
    np.testing.assert_allclose(s.speed, law.travel_speed, rtol=0, atol=1e-9)
    np.testing.assert_allclose(np.abs(s.dphi) * law.seam_radius, law.travel_speed, atol=1e-9)
    np.testing.assert_allclose(s.ddphi, 0.0, atol=1e-12)
    ends = law.evaluate([0.0, law.duration])
    np.testing.assert_allclose(ends.speed, 0.0, atol=1e-15)
    np.testing.assert_allclose(ends.dphi, 0.0, atol=1e-15)
    np.testing.assert_allclose(ends.accel, 0.0, atol=1e-15)
    np.testing.assert_allclose(ends.ddphi, 0.0, atol=1e-15)


def test_ramps_are_c2_at_their_joints():
    law = _law(ramp_time=1.5)
    eps = 1e-7  # [s]
    for joint in (0.0, law.ramp_time, law.duration - law.ramp_time, law.duration):
        s = law.evaluate([joint - eps, joint + eps])
        # Outside [0, T] the tool is at rest: continuity holds at the ends too.
        assert abs(s.speed[1] - s.speed[0]) < 1e-6 * law.travel_speed
        assert abs(s.ddphi[1] - s.ddphi[0]) < 1e-5 * law.peak_tangential_acceleration
        assert abs(s.dphi[1] - s.dphi[0]) < 1e-6 * law.travel_speed / law.seam_radius
    # The acceleration peaks at 15 V / (8 T_r) in the middle of the ramp and is bounded.
    t = np.linspace(0.0, law.duration, 200001)
    s = law.evaluate(t)
    assert np.max(np.abs(s.accel)) == pytest.approx(law.peak_tangential_acceleration, rel=1e-5)
    mid = law.evaluate([0.5 * law.ramp_time])
    assert mid.accel[0] == pytest.approx(15 * law.travel_speed / (8 * law.ramp_time), rel=1e-12)
    assert np.all(np.diff(s.arc) >= -1e-15)


def test_cw_direction_decreases_phi():
    cfg = load_config(None, {"weld.direction": "cw", "weld.start_angle": 1.0,
                             "weld.overlap": 0.2})
    law = time_law_from_config(cfg)
    lo, hi = law.phi_start, law.phi_end
    assert (lo, hi) == (1.0, pytest.approx(1.0 - 2 * math.pi - 0.2))
    s = law.evaluate(np.linspace(0, law.duration, 101))
    assert np.all(np.diff(s.phi) < 0)
    assert s.phi[-1] == pytest.approx(hi, abs=1e-12)
    assert law.arc_length == pytest.approx(cfg.seam_radius * (2 * math.pi + 0.2), rel=1e-14)


@pytest.mark.parametrize(
    "direction, start, overlap",
    [("ccw", 0.0, 0.0), ("cw", 1.0, 0.2), ("ccw", -2.5, 0.35), ("cw", 7.0, 0.01)],
)
def test_time_law_and_seam_cover_the_same_seam(direction, start, overlap):
    # One source: the law's angles and radius are the seam's, bit for bit, so the law
    # runs the tip over exactly the angles the planner samples (first and last included).
    cfg = load_config(None, {"weld.direction": direction, "weld.start_angle": start,
                             "weld.overlap": overlap})
    law, seam = time_law_from_config(cfg), seam_from_config(cfg)
    assert (law.phi_start, law.phi_end, law.seam_radius) == (
        seam.phi_start, seam.phi_end, seam.radius)
    assert law.sign == seam.sign
    assert law.arc_length == pytest.approx(seam.radius * seam.span, rel=1e-15)
    planned = seam_angles(seam, cfg.planner.sample_spacing)
    ends = law.evaluate([0.0, law.duration]).phi
    assert (ends[0], ends[1]) == (planned[0], pytest.approx(planned[-1], abs=1e-12))
    # The independent statement of the seam: start_angle, then +-(2 pi + overlap).
    sign = 1.0 if direction == "ccw" else -1.0
    assert law.phi_end - law.phi_start == pytest.approx(sign * (2 * math.pi + overlap), abs=1e-12)


def test_sample_times_include_exact_end():
    law = _law()
    t = law.sample_times(0.1)
    assert t[0] == 0.0
    assert t[-1] == law.duration
    np.testing.assert_allclose(np.diff(t[:-1]), 0.1, rtol=1e-9)
    assert 0.0 < t[-1] - t[-2] <= 0.1 + 1e-12
    assert len(t) == math.floor(law.duration / 0.1) + 1 + (law.duration % 0.1 > 1e-9)
    # A duration that is a multiple of dt ends on a grid point, without a sliver.
    exact = TimeLaw(0.0, 1.0, 1.0, 0.1, 1.0)  # S = 1 m, T = 11 s
    te = exact.sample_times(0.5)
    assert len(te) == 23 and te[-1] == 11.0
    assert np.min(np.diff(te)) == pytest.approx(0.5)


def test_paper_config_law():
    cfg = load_config()
    law = time_law_from_config(cfg)
    assert law.travel_speed == 0.005 and law.ramp_time == 2.0
    assert law.duration == pytest.approx(2 * math.pi * 0.505 / 0.005 + 2.0)
    assert len(law.sample_times(cfg.weld.dt)) == 6368


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"ramp_time": 700.0}, "weld.ramp_time"),
        ({"travel_speed": 0.0}, "weld.travel_speed"),
        ({"travel_speed": -1.0}, "weld.travel_speed"),
        ({"ramp_time": -1.0}, "weld.ramp_time"),
        ({"seam_radius": 0.0}, "seam_radius"),
    ],
)
def test_bad_law_raises_config_error_naming_field(kwargs, field):
    with pytest.raises(ConfigError) as err:
        _law(**kwargs)
    assert err.value.field == field


def test_ramp_as_long_as_half_the_weld_is_rejected():
    law = _law(travel_speed=0.1)  # arc takes 31.7 s
    half = law.arc_length / law.travel_speed  # 2 T_r >= S/V + T_r  <=>  T_r >= S/V
    _law(travel_speed=0.1, ramp_time=half * 0.999)
    with pytest.raises(ConfigError, match="weld.ramp_time") as err:
        _law(travel_speed=0.1, ramp_time=half)
    assert f"less than {half:.6g} s" in str(err.value)  # the limit it names is S / V


@pytest.mark.parametrize("dt", [0.0, -0.1, math.inf, math.nan])
def test_bad_dt(dt):
    with pytest.raises(ConfigError, match="weld.dt"):
        _law().sample_times(dt)


def test_no_ramp_is_constant_speed():
    law = _law(ramp_time=0.0)
    s = law.evaluate(np.linspace(0, law.duration, 11))
    np.testing.assert_allclose(s.speed, law.travel_speed, atol=1e-15)
    np.testing.assert_allclose(s.accel, 0.0, atol=1e-15)
    np.testing.assert_allclose(s.arc[-1], law.arc_length, rtol=1e-14)


@settings(max_examples=60, deadline=None)
@given(
    speed=st.floats(1e-4, 1.0),
    radius=st.floats(0.01, 5.0),
    sweep=st.floats(0.1, 2 * math.pi + math.pi),
    ramp_fraction=st.floats(0.0, 0.99),
    ccw=st.booleans(),
    start=st.floats(-10.0, 10.0),
)
def test_time_law_properties(speed, radius, sweep, ramp_fraction, ccw, start):
    arc_time = radius * sweep / speed
    law = TimeLaw(start, start + (sweep if ccw else -sweep), radius, speed,
                  ramp_fraction * arc_time)
    t = law.sample_times(law.duration / 997.3)
    s = law.evaluate(t)
    assert t[0] == 0.0 and t[-1] == law.duration
    assert np.all(np.diff(s.arc) >= -1e-12 * law.arc_length)
    assert s.arc[0] == 0.0 and s.arc[-1] == pytest.approx(law.arc_length, rel=1e-12)
    assert s.phi[-1] == pytest.approx(law.phi_end, abs=1e-12 * (1 + abs(law.phi_end)))
    assert np.all(s.speed <= speed * (1 + 1e-12)) and np.all(s.speed >= 0.0)
    assert np.all(np.abs(s.accel) <= law.peak_tangential_acceleration * (1 + 1e-12))
    assert np.all(np.sign(s.dphi[s.speed > 0]) == (1.0 if ccw else -1.0))


def test_peak_tangential_acceleration_is_zero_without_ramps_and_the_sampled_peak_with():
    assert _law(ramp_time=0.0).peak_tangential_acceleration == 0.0
    law = _law(ramp_time=2.0)
    ramps = np.linspace(0.0, 2.0, 20_001)
    s = law.evaluate(np.concatenate([ramps, law.duration - ramps]))
    # 15 V / (8 T_r) is the peak of V h'(u) / T_r, reached at u = 1/2 of each ramp.
    np.testing.assert_allclose(law.peak_tangential_acceleration, 15 * 0.005 / (8 * 2.0),
                               rtol=1e-15)
    # Both ramps sampled every 0.1 ms: the sampled peak is the true one within 1e-5.
    np.testing.assert_allclose(np.abs(s.accel).max(), law.peak_tangential_acceleration,
                               rtol=1e-5)
    mid = law.evaluate([1.0, law.duration - 1.0])
    np.testing.assert_allclose(mid.accel, [1, -1] * np.array(law.peak_tangential_acceleration),
                               rtol=1e-14)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("which", ["phi_start", "phi_end"])
def test_time_law_rejects_non_finite_seam_angles(which, bad):
    kwargs = {which: bad}
    if which == "phi_start":
        kwargs["phi_end"] = 1.0
    with pytest.raises(ConfigError) as err:
        _law(**kwargs)
    assert err.value.field == ("weld.start_angle" if which == "phi_start" else "weld.overlap")
    assert err.value.value is bad or (math.isnan(bad) and math.isnan(err.value.value))
