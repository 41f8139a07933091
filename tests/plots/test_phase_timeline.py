"""plots/phase_timeline (pipeweld.plots.phase_timeline): the bars span the phases."""

from __future__ import annotations

import numpy as np

from pipeweld.plots.phase_timeline import phase_timeline_figure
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
