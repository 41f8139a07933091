import numpy as np

from pipeweld.planning.requirements.body_pairs import BodyPairs
from pipeweld.planning.requirements.requirement_set import (
    NODE_CONSTRAINTS,
    REGISTRY,
    requirement_set,
    workcell_pairs,
)
from tests.planning.requirements.small_arm import clearance, hinge_sample, path_sample, small_cfg

COPLANAR = {"construction.kind": "coplanar"}


def test_one_of_each_registered_class_in_order():
    reqs = requirement_set(small_cfg())
    assert tuple(type(r) for r in reqs.requirements) == REGISTRY
    assert NODE_CONSTRAINTS == ("reach", "singularity", "pipe", "floor", "bodies")
    assert isinstance(reqs.of(BodyPairs), BodyPairs)
    assert len({r.name for r in reqs.requirements}) == len(REGISTRY)


def test_a_pair_takes_the_largest_margin_any_requirement_claims():
    cfg = small_cfg(**{"planner.plinth_margin": 0.01, "planner.torch_margin": 0.02, **COPLANAR})
    reqs = requirement_set(cfg)
    assert reqs.pair_margin("column", "torch") == (
        0.02, "max(planner.plinth_margin, planner.torch_margin)")
    assert reqs.pair_margin("column", "link4") == (0.01, "planner.plinth_margin")
    assert reqs.pair_margin("link2", "torch") == (0.02, "planner.torch_margin")
    margins = dict(zip(reqs.obstacles.pairs, reqs.obstacles.pair_margins, strict=True))
    assert margins["column", "torch"] == 0.02 and margins["link2", "link4"] == 0.01
    spec = {(p.a, p.b): p for p in workcell_pairs(cfg)}
    assert spec["link5", "pipe"].source == "planner.clearance_margin"
    assert spec["torch", "pipe"].margin == 0.02 and spec["link3", "floor"].margin == 0.05


def test_hinges_come_group_by_group_with_a_zero_soft_column_without_a_target():
    cfg = small_cfg(**COPLANAR)
    reqs = requirement_set(cfg)
    clear = clearance(cfg, np.zeros((4, 6, 2)) + np.linspace(0, 1, 6)[:, None] + [0.0, 1.0])
    blocks = reqs.hinges(hinge_sample(clear, 4))
    widths = [b.shape[1] if b.ndim == 2 else 1 for b in blocks]
    # fast (5), soft (1 zero column), hard pipe/floor/column/pairs, sine, winding
    assert widths == [5, 1, 1, 1, 1, 1, 1, 1]
    assert not blocks[1].any()
    with_target = reqs.hinges(hinge_sample(clear, 4, clearance_target=0.6))
    assert len(with_target) == len(blocks) + 2  # soft pipe, floor, column


def test_the_first_failing_path_check_is_in_set_order():
    cfg = small_cfg(**{"planner.clearance_margin": 5.0})
    reqs = requirement_set(cfg)
    clear = clearance(cfg, np.zeros((2, 6, 2)) + [[0.0, 1.0]])
    checks = reqs.path_checks(path_sample(clear, np.zeros((2, 6)),
                                          joint_rate=np.array([0.0, 9.0])))
    failing = [c.reason for c in checks if not c.ok.all()]
    # every point at one place: the pipe, the link 5 - torch pair (stacked) and the rate fail
    assert failing == ["link 2..5 too close to the pipe",
                       "two bodies that share a plane too close (links, torch, column)",
                       "joint moves too fast along the seam"]
