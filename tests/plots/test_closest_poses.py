"""plots/closest_poses.png draws each closest pose through its joints, with the obstacles."""

from __future__ import annotations

import numpy as np

from pipeweld.plots.closest_poses import closest_poses_figure
from pipeweld.plots.rendering import figure_bytes
from tests.diagnosis_support import made_diagnosis


def test_the_poses_are_drawn_through_their_joints(paper_cfg):
    d = made_diagnosis(paper_cfg)
    fig = closest_poses_figure(paper_cfg, d)
    (ax,) = fig.axes
    drawn = [line for line in ax.get_lines() if str(line.get_label()).startswith("1: ")]
    assert len(drawn) == 1 and "fails floor" in str(drawn[0].get_label())
    xz = np.column_stack(drawn[0].get_data())
    np.testing.assert_array_equal(xz, d.closest[0].joints_in_world)
    # The view holds the pose and the floor below the lowest joint.
    lo, hi = ax.get_ylim()
    assert lo <= min(d.closest[0].joints_in_world[:, 1].min(), 0.0) and hi > 0.0
    labels = {str(p.get_label()) for p in ax.patches}
    assert {"pipe", "seam circle", "column (behind)"} <= labels
    assert figure_bytes(fig, "png")[:8] == b"\x89PNG\r\n\x1a\n"
