import numpy as np

from pipeweld.planning.requirements.requirement_set import requirement_set
from pipeweld.planning.requirements.torch_clearance import KEY, TorchClearance, torch_pipe_clearance
from tests.planning.requirements.small_arm import clearance, cycle_sample, small_cfg


def test_the_seam_clearance_is_the_standoff_or_the_nozzle_behind_it():
    # standoff 5 mm, stickout 15 mm: the electrode; a torch of radius 18 mm: its nozzle.
    t = requirement_set(small_cfg()).of(TorchClearance)
    assert t.seam_clearance == 0.005
    wide = requirement_set(small_cfg(**{"torch.radius": 0.018})).of(TorchClearance)
    assert abs(wide.seam_clearance - (0.005 + 0.015 - 0.018)) < 1e-15


def test_on_the_seam_the_torch_keeps_it_exactly():
    cfg = small_cfg()
    reqs = requirement_set(cfg)
    # Link 6 along the pipe's radius, the tip at the standoff: the electrode is closest.
    c, r = np.array([1.5, 1.2]), 0.3
    tip = c + [0.0, r + 0.005]
    pts = np.array([[[0.0, 1.2], [0.2, 2.5], [0.8, 2.9], [1.5, 2.9], [1.5, tip[1] + 0.6], tip]])
    torch = torch_pipe_clearance(pts, reqs.obstacles)
    assert abs(torch[0] - 0.005) < 1e-12
    (check,) = reqs.of(TorchClearance).cycle_checks(
        cycle_sample(clearance(cfg, pts), np.zeros((1, 6)), np.array([torch[0], ])))
    assert check.ok.all()
    (fail,) = reqs.of(TorchClearance).cycle_checks(
        cycle_sample(clearance(cfg, pts), np.zeros((1, 6)), torch - 2e-6))
    assert not fail.ok.any()


def test_its_pair_margins():
    t = TorchClearance(0.005, 0.015)
    assert t.pair_margin("torch", "pipe") == (0.005, KEY)
    assert t.pair_margin("link4", "torch") == (0.005, KEY)
    assert t.pair_margin("torch", "floor") is None and t.pair_margin("link2", "link4") is None
