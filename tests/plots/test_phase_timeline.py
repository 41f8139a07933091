"""plots/phase_timeline (pipeweld.plots.phase_timeline): the bars span the phases, by
phase for one weld and by kind of phase for a multi-pass cycle."""

from __future__ import annotations

import math

import numpy as np

from pipeweld.plots.phase_timeline import arc_tag, phase_timeline_figure
from pipeweld.plots.rendering import figure_bytes


def test_each_bar_spans_its_phase_and_the_speeds_are_drawn():
    names = ["park", "approach", "weld", "unwind"]
    starts, ends = [0.0, 1.0, 4.0, 104.0], [1.0, 4.0, 104.0, 110.0]
    t = np.linspace(0.0, 110.0, 1101)
    dq = np.column_stack([np.sin(t / (k + 1)) for k in range(6)])
    fig = phase_timeline_figure(names, starts, ends, t, dq)
    bars = fig.axes[0]
    spans = sorted((round(p.get_x(), 9), round(p.get_x() + p.get_width(), 9))
                   for p in bars.patches)
    assert spans == sorted(zip(starts, ends, strict=True))
    assert bars.get_xlim() == (0.0, 6.0)  # up to 2 s into the weld
    assert fig.axes[1].get_xlim() == (102.0, 110.0)  # from 2 s before its end
    speeds = fig.axes[2]
    assert len(speeds.lines) == 6
    np.testing.assert_allclose(speeds.lines[0].get_ydata(), np.abs(dq[t <= 6.0, 0]))
    assert figure_bytes(fig, "png")[:4] == b"\x89PNG"


def test_arc_tag_names_the_pass_and_half():
    assert arc_tag("pass 1 root half A") == "1A"
    assert arc_tag("pass 12 fill 3 half B") == "12B"
    assert arc_tag("pass 3 cap") == "3"
    assert arc_tag("") == ""


def test_a_multi_pass_cycle_has_a_row_per_kind_and_its_welds_tagged():
    names = ["park", "approach", "rewind", "weld", "transfer", "rewind", "weld", "transfer",
             "interpass", "rewind", "weld", "transfer", "to_park"]
    rng = np.random.default_rng(5)
    ends = list(np.cumsum(rng.uniform(1.0, 50.0, len(names))))
    starts = [0.0, *ends[:-1]]
    labels = ["", "", "pass 1 root half A", "pass 1 root half A", "pass 1 root half A",
              "pass 1 root half B", "pass 1 root half B", "pass 1 root half B",
              "pass 2 cap", "pass 2 cap", "pass 2 cap", "pass 2 cap", ""]
    t = np.linspace(0.0, ends[-1], 501)
    dq = np.column_stack([np.cos(t / (k + 2)) for k in range(6)])
    fig = phase_timeline_figure(names, starts, ends, t, dq, labels)
    bars, speeds = fig.axes[0], fig.axes[1]
    kinds = list(dict.fromkeys(names))
    assert [tick.get_text() for tick in bars.get_yticklabels()] == kinds
    for patch, name, a, b in zip(bars.patches, names, starts, ends, strict=True):
        assert math.isclose(patch.get_x(), a, abs_tol=1e-9)
        assert math.isclose(patch.get_x() + patch.get_width(), b, abs_tol=1e-9)
        assert math.isclose(patch.get_y() + patch.get_height() / 2, kinds.index(name),
                            abs_tol=1e-9)
    assert [x.get_text() for x in bars.texts] == ["1A", "1B", "2"]
    assert bars.get_xlim() == (0.0, ends[-1])
    np.testing.assert_allclose(speeds.lines[3].get_ydata(), np.abs(dq[:, 3]))
    assert figure_bytes(fig, "png")[:4] == b"\x89PNG"
