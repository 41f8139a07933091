"""The construction's layout along the joint axes, and the surface clearances it implies."""

import numpy as np
import pytest

from pipeweld.config.job_config import Config
from pipeweld.geometry.clearance import (
    body_segments,
    chain_clearance,
    obstacle_model,
    segment_segment_distance,
)
from pipeweld.geometry.construction import arm_layout, link6_body_length, torch_span


def test_stacked_layers_and_pairs():
    cfg = Config()
    lay = arm_layout(cfg)
    pitch = cfg.robot.thickness + cfg.construction.gap
    ys = [lay.body(f"link{k}").y_centre for k in range(2, 7)]
    np.testing.assert_allclose(ys, pitch * np.arange(5), atol=1e-15)
    assert lay.body("column").y_centre == pytest.approx(-pitch)
    assert lay.seam_y == pytest.approx(4 * pitch)
    # Only the torch (radius 15 mm, coaxial with link 6) reaches into link 5's layer.
    assert lay.in_plane_pairs == (("link5", "torch"),)
    assert lay.joint_axial_offset(2) == 0.0 and lay.joint_axial_offset(4) == pytest.approx(pitch)
    minus = arm_layout(cfg.replace(**{"construction.side": "-y"}))
    assert minus.seam_y == pytest.approx(-4 * pitch)


def test_a_wide_torch_reaches_two_layers_and_a_big_gap_none():
    cfg = Config()
    wide = arm_layout(cfg.replace(**{"torch.radius": 0.025}))
    assert set(wide.in_plane_pairs) == {("link4", "torch"), ("link5", "torch")}
    apart = arm_layout(cfg.replace(**{"construction.gap": 0.02}))
    assert apart.in_plane_pairs == ()


def test_coplanar_checks_every_unjoined_pair():
    lay = arm_layout(Config().replace(**{"construction.kind": "coplanar"}))
    assert all(b.y_centre == 0.0 for b in lay.bodies if b.name != "column")
    names = ("column", "link2", "link3", "link4", "link5", "link6", "torch")
    # 7 bodies, 21 pairs, 6 of them joined.
    assert len(lay.in_plane_pairs) == 21 - 6
    assert ("link2", "link3") not in lay.in_plane_pairs
    assert all(a in names and b in names for a, b in lay.in_plane_pairs)
    assert lay.link_pairs() == ((2, 4), (2, 5), (2, 6), (3, 5), (3, 6), (4, 6))


def test_legacy_plinth_obstacle_maps_to_the_column_place():
    cfg = Config().replace(**{"planner.plinth_obstacle": True})
    assert cfg.construction.column == "in_plane"
    lay = arm_layout(cfg)
    assert ("column", "link3") in lay.in_plane_pairs
    assert ("column", "link2") not in lay.in_plane_pairs
    assert Config().replace(**{"planner.plinth_obstacle": False}).construction.column == "behind"


def test_torch_span_and_link6_length():
    cfg = Config()
    assert torch_span(cfg) == pytest.approx((0.015, 0.265))
    assert link6_body_length(cfg) == pytest.approx(2.30 - 0.265)


def test_surface_clearances_subtract_the_half_widths_by_hand():
    cfg = Config().replace(**{"construction.kind": "coplanar"})
    model = obstacle_model(cfg, lambda a, b: 0.0)  # the margins play no part here
    w = cfg.robot.width / 2
    # A straight chain along x at z = 1 (well above the floor), far from the pipe.
    pts = np.array([[0.0, 1.0], [3.22, 1.0], [6.21, 1.0], [8.97, 1.0], [11.5, 1.0], [13.8, 1.0]])
    cl = chain_clearance(pts, model, 3.45)
    np.testing.assert_allclose(cl.floor, 1.0 - w)
    # Links 2 and 4 lie on one line: their ends are 2.99 m apart along it, less two halves.
    i = model.pairs.index(("link2", "link4"))
    np.testing.assert_allclose(cl.pairs[i], 6.21 - 3.22 - 2 * w, rtol=1e-12)
    # The torch against link 2: the torch's back end is 0.265 m short of the tip.
    j = model.pairs.index(("link2", "torch"))
    back = 13.8 - 0.265
    np.testing.assert_allclose(cl.pairs[j], back - 3.22 - w - cfg.torch.radius, rtol=1e-12)
    segs = body_segments([p for p in pts], torch_span(cfg))
    d = segment_segment_distance(*segs["link3"], *segs["link5"])
    k = model.pairs.index(("link3", "link5"))
    np.testing.assert_allclose(cl.pairs[k], d - 2 * w, rtol=1e-12)
