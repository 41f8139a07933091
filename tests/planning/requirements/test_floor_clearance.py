import numpy as np

from pipeweld.planning.requirements.floor_clearance import KEY, FloorClearance
from pipeweld.planning.requirements.requirement import HARD, SOFT
from pipeweld.planning.requirements.requirement_set import requirement_set
from tests.planning.requirements.small_arm import (
    clearance,
    cycle_sample,
    dense,
    hinge_sample,
    joints,
    node_measures,
    path_sample,
    random_q,
    small_cfg,
)


def test_reads_its_key():
    cfg = small_cfg(**{"planner.floor_margin": 0.12})
    assert requirement_set(cfg).of(FloorClearance).margin == 0.12
    assert FloorClearance.keys == (KEY,)


def test_the_lowest_point_is_the_lowest_joint_less_half_a_width():
    cfg = small_cfg()
    pts = joints(cfg, random_q(cfg, 100, seed=2))
    clear = clearance(cfg, pts)
    p = dense(pts[:, :-1], pts[:, 1:])  # every link 2..6 and the torch's axis
    np.testing.assert_allclose(clear.floor_min, p[..., 1].min(axis=(-1, -2)) - 0.05, atol=1e-12)
    # A link hanging from z = 1.2 straight down by 1 m, the chain above it: by hand.
    q = np.array([[1.2, -np.pi / 2, np.pi / 2, np.pi / 2, 0.0, 0.0]])
    assert clearance(cfg, joints(cfg, q)).floor_min[0] == 1.2 - 1.0 - 0.05


def test_its_verdicts():
    floor = FloorClearance(0.05)
    m = node_measures(floor=np.array([0.04, 0.05, 0.3]), n=3)
    np.testing.assert_array_equal(floor.node_pass(m), [False, True, True])
    np.testing.assert_allclose(floor.node_slack(m), [-0.01, 0.0, 0.25], atol=1e-15)
    assert floor.pair_margin("link2", "floor") == (0.05, KEY)
    assert floor.pair_margin("torch", "floor") == (0.05, KEY)
    assert floor.pair_margin("link2", "pipe") is None


def test_checks_and_hinges_on_hand_made_heights():
    cfg = small_cfg(**{"planner.floor_margin": 0.3})
    base = np.column_stack([[0.0, 1.0, 2.0, 3.0, 4.0, 4.6], np.full(6, 0.3)])
    chain = np.stack([base + [0.0, dz] for dz in (0.0, 0.1, -0.05)])  # lows 0.25, 0.35, 0.2
    clear = clearance(cfg, chain)
    np.testing.assert_allclose(clear.floor_min, [0.25, 0.35, 0.2], atol=1e-12)
    floor = requirement_set(cfg).of(FloorClearance)
    (path,) = floor.path_checks(path_sample(clear, np.zeros((3, 6))))
    (cycle,) = floor.cycle_checks(cycle_sample(clear, np.zeros((3, 6)), np.ones(3)))
    for check in (path, cycle):
        np.testing.assert_array_equal(check.ok, [False, True, False])
        assert check.valid == ">= planner.floor_margin 0.3 m"
    soft, hard = floor.hinges(hinge_sample(clear, 3, clearance_target=0.6, headroom=0.0))
    assert (soft.group, hard.group) == (SOFT, HARD)
    np.testing.assert_allclose(hard.values, [50.0, 0.0, 100.0], atol=1e-9)
