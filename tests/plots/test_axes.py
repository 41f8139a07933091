"""Tests of plots.axes through the joint and tip-path figures: ramps shaded exactly,
axes scaled to the steady part with the clipped peaks marked, SI units, no offset text,
round-off errors stated instead of plotted."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from pipeweld.plots.axes import (
    RAMP_GID,
    bare_x_ticks,
    fix_equal_aspect_ticks,
    fix_ticks_in_view,
    round_off_level,
    si_unit,
    steady_mask,
)
from pipeweld.plots.diagrams import JointSeries, joint_figure, tip_path_figure

RAMP = 2.0  # [s]
T = 100.0  # [s]


def _series(joint=3):
    """Steady sinusoids with a spike inside each ramp; forces of very different sizes."""
    t = np.linspace(0.0, T, 1001)  # dt 0.1 s: the ramps end exactly on samples
    w = 2 * np.pi / T
    s = np.sin(w * t)
    spike = np.zeros_like(t)
    spike[5] = 1.0  # t = 0.5 s, in the start ramp
    spike[-6] = -1.0  # t = 99.5 s, in the stop ramp
    return JointSeries(
        joint=joint, t=t, position=0.3 + 0.1 * s, rate=0.01 * s + 0.5 * spike,
        acceleration=1e-3 * s, force_x=5e-5 * s,  # about 50 µN
        force_z=3.222 + 1e-5 * s,  # 3.222 N with a 10 µN ripple: an offset would be drawn
        effort=2.0e4 * s + 9.0e4 * spike,  # kN·m, with ramp peaks of 90 kN·m
        ramp_time=RAMP,
    )  # fmt: skip


@pytest.fixture(scope="module")
def drawn():
    series = _series()
    fig = joint_figure(series)
    fig.canvas.draw()  # tick labels and offset texts are set at draw time
    axes = np.array(fig.axes).reshape(3, 2)
    return series, fig, axes


def test_ramp_shading_spans_exactly_the_ramps(drawn):
    _, fig, _ = drawn
    for ax in fig.axes:
        (shading,) = [c for c in ax.collections if c.get_gid() == RAMP_GID]
        spans = sorted(_x_span(path) for path in shading.get_paths())
        assert spans == [(0.0, RAMP), (T - RAMP, T)]
        # full height: the spans are in the blended (data x, axes y) coordinates
        assert shading.get_transform() == ax.get_xaxis_transform()
        for path in shading.get_paths():
            assert sorted({float(y) for y in path.vertices[:, 1]}) == [0.0, 1.0]


def _x_span(path) -> tuple[float, float]:
    """(x_min, x_max) of a shading polygon in data units."""
    return float(path.vertices[:, 0].min()), float(path.vertices[:, 0].max())


def test_no_offset_text_and_tick_labels_are_the_tick_values(drawn):
    _, _, axes = drawn
    for ax in axes.ravel():
        assert ax.yaxis.get_offset_text().get_text() == "", ax.get_ylabel()
        for tick, label in zip(ax.get_yticks(), ax.get_yticklabels(), strict=True):
            text = label.get_text().replace("−", "-")
            if text:
                assert float(text) == pytest.approx(tick, rel=1e-9, abs=1e-12 * max(
                    1.0, abs(tick))), ax.get_ylabel()


def test_force_and_torque_units_read_one_to_a_thousand(drawn):
    _, _, axes = drawn
    assert axes[0, 1].get_ylabel() == "horizontal force Fx3 [µN]"
    assert axes[1, 1].get_ylabel() == "vertical force Fz3 [N]"
    assert axes[2, 1].get_ylabel() == "actuator torque T3 [kN·m]"
    lo, hi = axes[0, 1].get_ylim()  # 50 µN sine, drawn in µN
    assert -60.0 < lo < -50.0 and 50.0 < hi < 60.0


def test_axes_are_scaled_to_the_steady_part_and_clipped_peaks_are_marked(drawn):
    series, _, axes = drawn
    steady = steady_mask(series.t, RAMP)
    ax = axes[2, 1]  # effort in kN·m: steady +-20, ramp spikes up to 90 (and -90 + ...)
    lo, hi = ax.get_ylim()
    values = series.effort[steady] / 1e3
    span = values.max() - values.min()
    np.testing.assert_allclose([lo, hi], [values.min() - 0.06 * span, values.max() + 0.06 * span],
                               rtol=1e-12)
    notes = [c.get_text() for c in ax.texts]
    peak_up = series.effort.max() / 1e3
    peak_down = series.effort.min() / 1e3
    assert f"ramp peak {peak_up:.4g} kN·m at t = 0.5 s" in notes
    assert f"ramp peak {peak_down:.4g} kN·m at t = 99.5 s" in notes
    # the velocity panel (deg/s) clips too; the position panel has nothing to mark
    assert len(axes[1, 0].texts) == 2 and len(axes[0, 0].texts) == 0


def test_steady_mask_and_si_unit():
    t = np.linspace(0.0, 10.0, 101)
    m = steady_mask(t, 2.0)
    assert t[m][0] == pytest.approx(2.0) and t[m][-1] == pytest.approx(8.0)
    assert steady_mask(t, 6.0).all()  # no steady part: every sample
    for peak, expected in [(5e-5, (1e-6, "µN")), (0.5, (1e-3, "mN")), (3.2, (1.0, "N")),
                           (999.0, (1.0, "N")), (2e4, (1e3, "kN")), (0.0, (1.0, "N"))]:
        assert si_unit(np.full_like(t, peak), "N", t, 2.0) == expected


def _tip_data(cfg, radial_error):
    phi = np.linspace(0.0, 2 * np.pi, 721)
    r = cfg.seam_radius + radial_error(phi)
    tip = np.column_stack([cfg.pipe.distance + r * np.cos(phi),
                           cfg.pipe.centre_height + r * np.sin(phi)])
    return SimpleNamespace(phi=phi, tip_position_in_world=tip,
                           tool_angle_error=np.zeros_like(phi))


def test_tip_path_states_round_off_and_plots_real_errors_in_micrometres(paper_cfg):
    exact = _tip_data(paper_cfg, lambda p: 0.0 * p)
    fig = tip_path_figure(exact, paper_cfg)
    radial, tool = fig.axes[1], fig.axes[2]
    rel = exact.tip_position_in_world - [paper_cfg.pipe.distance, paper_cfg.pipe.centre_height]
    peak = np.max(np.abs(np.hypot(rel[:, 0], rel[:, 1]) - paper_cfg.seam_radius))
    assert peak <= round_off_level(4.0)
    assert not radial.lines and "round-off level" in radial.texts[0].get_text()
    assert f"{peak / 1e-6:.4g} µm" in radial.texts[0].get_text()
    assert not tool.lines and "0 millideg" in tool.texts[0].get_text()

    wavy = _tip_data(paper_cfg, lambda p: 2e-6 * np.sin(3 * p))  # 2 µm
    fig = tip_path_figure(wavy, paper_cfg)
    radial = fig.axes[1]
    assert radial.get_ylabel() == "radial error [µm]" and not radial.texts
    np.testing.assert_allclose(np.max(radial.lines[0].get_ydata()), 2.0, rtol=1e-3)
    labels = [line.get_label() for line in fig.axes[0].lines]
    assert "radial error × 1e+04" in labels  # 0.1 R / 2 µm, to a power of ten


def test_round_off_level_is_a_thousand_ulps():
    assert round_off_level(4.0) == pytest.approx(1000 * 4.0 * 2.0**-52)
    assert round_off_level(-2.0 * math.pi) > 0.0


def _default_ticks_drawn(axis) -> list[float]:
    """The major tick locations matplotlib's default locator draws: its locations inside
    the view (with matplotlib's 1e-10 tolerance), on an axis that still has it."""
    lo, hi = sorted(axis.get_view_interval())
    tol = 1e-10 * (hi - lo)
    return [float(x) for x in axis.get_majorticklocs() if lo - tol <= x <= hi + tol]


@pytest.mark.parametrize("limits", [(0.0, 1.0), (-0.0157, 0.0213), (19.33158, 19.33243),
                                    (-1053.0, 437.0), (-3.0, 643.0)])
def test_fixed_ticks_are_the_default_ones_in_view_and_only_they_are_built(limits):
    from matplotlib.ticker import AutoLocator, FixedLocator

    from pipeweld.plots.rendering import new_figure

    fig = new_figure((12.0, 9.0))
    ref, ax = fig.subplots(1, 2)
    for a in (ref, ax):
        a.set_ylim(*limits)
        a.set_xlim(*limits)
    for ref_axis, axis in ((ref.yaxis, ax.yaxis), (ref.xaxis, ax.xaxis)):
        assert isinstance(ref_axis.get_major_locator(), AutoLocator)
        expected = _default_ticks_drawn(ref_axis)
        locs = fix_ticks_in_view(axis)
        assert isinstance(axis.get_major_locator(), FixedLocator)
        np.testing.assert_allclose(locs, expected, rtol=0, atol=1e-12 * max(map(abs, limits)))
        beyond = len(ref_axis.get_majorticklocs()) - len(expected)
        assert beyond == (0 if limits == (0.0, 1.0) else 2)  # none when the ends are ticks
    fig.canvas.draw()
    for ref_axis, axis in ((ref.yaxis, ax.yaxis), (ref.xaxis, ax.xaxis)):
        drawn = [t.get_text() for t in axis.get_ticklabels()]
        assert drawn == [t.get_text() for t in ref_axis.get_ticklabels()
                         if t.get_text() in drawn]  # the same labels, in order
        assert len(axis.majorTicks) == len(axis.get_majorticklocs())  # no tick built in vain
        assert len(ref_axis.majorTicks) == len(ref_axis.get_majorticklocs())


def test_equal_aspect_ticks_are_those_of_the_shrunk_box():
    """The automatic tick count depends on the box, which the aspect shrinks at draw time."""
    from pipeweld.plots.rendering import new_figure

    fig = new_figure((10.0, 4.0))
    ref, ax = fig.subplots(1, 2)
    for a in (ref, ax):
        a.plot([0.0, 7.3], [-0.4, 1.1])
        a.set_aspect("equal")
    fix_equal_aspect_ticks(ax)
    fig.canvas.draw()  # the reference's box and view are final only now
    np.testing.assert_allclose(ax.get_xticks(), _default_ticks_drawn(ref.xaxis), atol=1e-12)
    np.testing.assert_allclose(ax.get_yticks(), _default_ticks_drawn(ref.yaxis), atol=1e-12)
    np.testing.assert_allclose(ax.get_position().size, ref.get_position().size, rtol=1e-12)


def test_bare_x_ticks_draw_the_pixels_of_matplotlibs_ticks_without_building_them():
    """Two identical sharex columns, one with matplotlib's ticks (labels hidden by sharex),
    one with bare_x_ticks: the rendered images are the same, pixel for pixel."""
    from matplotlib.image import imread

    from pipeweld.plots.rendering import figure_bytes, new_figure

    def column(bare):
        fig = new_figure((4.0, 5.0))
        top, bottom = fig.subplots(2, 1, sharex=True)
        for ax in (top, bottom):
            ax.plot([-3.0, 643.0], [0.2, 0.9], color="C3")
            ax.grid(True, alpha=0.3)
        locs = fix_ticks_in_view(bottom.xaxis)
        if bare:
            bare_x_ticks(top, locs, 0.3)
        fig.canvas.draw()
        return fig, top, locs

    import io

    import matplotlib

    (ref, ref_top, locs), (new, new_top, _) = column(False), column(True)
    images = [imread(io.BytesIO(figure_bytes(fig, "png"))) for fig in (ref, new)]
    np.testing.assert_array_equal(images[0], images[1])
    assert len(ref_top.xaxis.majorTicks) == len(locs) == 4
    # matplotlib 3.11 builds no tick object for an axis whose ticks are all off (the
    # saving); 3.8.4, 3.9.4 and 3.10.0 still build them (tried), so there bare_x_ticks
    # only adds its two lines.
    if tuple(int(p) for p in matplotlib.__version__.split(".")[:2]) >= (3, 11):
        assert len(new_top.xaxis.majorTicks) == 1
