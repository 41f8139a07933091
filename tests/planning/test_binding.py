"""The binding constraint and the closest poses, on hand-made counts and the small arm."""

import itertools
import math

import numpy as np

from pipeweld.geometry.seam import seam_from_config
from pipeweld.planning.binding import (
    RungCounts,
    binding_constraint,
    closest_poses,
    node_passes,
    rung_counts,
)
from pipeweld.planning.nodes import Nodes
from pipeweld.planning.requirements.requirement_set import NODE_CONSTRAINTS
from tests.planning.requirements.small_arm import small_cfg


def _counts(**given) -> RungCounts:
    keys = list(NODE_CONSTRAINTS) + [f"{a}+{b}" for a, b in
                                     itertools.combinations(NODE_CONSTRAINTS, 2)]
    without = {k: np.zeros(4, dtype=np.int64) for k in keys}
    for k, v in given.items():
        without[k.replace("_", "+")] = np.asarray(v, dtype=np.int64)
    return RungCounts(np.linspace(0.0, 1.0, 4), np.zeros(4, dtype=np.int64), without)


def test_the_constraint_that_gives_back_the_most_poses_binds():
    counts = _counts(pipe=[0, 3, 2, 9], floor=[0, 1, 4, 0])
    binding, given = binding_constraint(counts, np.array([1, 2]))
    assert binding == ("pipe",) and given["pipe"] == 5 and given["floor"] == 5 - 0
    assert binding_constraint(counts, np.array([2]))[0] == ("floor",)
    # a tie goes to the first in the requirements' order
    assert binding_constraint(_counts(bodies=[1, 0, 0, 0], reach=[1, 0, 0, 0]),
                              np.array([0]))[0] == ("reach",)


def test_a_pair_binds_when_no_single_constraint_gives_a_pose_back():
    counts = _counts(floor_bodies=[0, 2, 0, 0], pipe_floor=[0, 1, 0, 0])
    binding, given = binding_constraint(counts, np.array([1]))
    assert binding == ("floor", "bodies") and given["floor+bodies"] == 2
    assert binding_constraint(_counts(), np.array([1]))[0] == ()


def test_out_of_reach_is_not_also_counted_as_singular():
    shape = (1, 3)
    passes = {c: np.ones(shape, dtype=bool) for c in NODE_CONSTRAINTS}
    passes["reach"] = np.array([[True, False, False]])
    passes["singularity"] = np.array([[False, False, True]])
    z = np.zeros(shape)
    nodes = Nodes(z, z, passes, np.zeros(shape, np.int8), np.zeros((5, *shape), np.float32), z, z)
    out = node_passes(nodes)
    np.testing.assert_array_equal(out["singularity"], [[False, True, True]])
    np.testing.assert_array_equal(out["reach"], passes["reach"])


def test_an_impossible_floor_margin_binds_and_the_closest_pose_falls_short_by_it():
    # A floor margin above the arm's reach: every pose fails ``floor``, and only that.
    margin = 3.0
    cfg = small_cfg(**{"planner.floor_margin": margin, "planner.grid_step": math.radians(10.0)})
    seam = seam_from_config(cfg)
    phi = np.array([math.pi / 2])  # the tip on top of the pipe
    counts = rung_counts(cfg, seam, phi)
    assert counts.feasible[0] == 0
    binding, given = binding_constraint(counts, np.array([0]))
    assert binding == ("floor",) and given["floor"] > 0
    (pose, *_) = closest_poses(cfg, seam, float(phi[0]), count=2)
    assert pose.failed == ("floor",)
    # The nodes measure joints 3..5 (joint 2 tops the plinth, joint 6 is on the wrist
    # circle: both fixed by the seam): the lowest less half a link width, against the margin.
    low = pose.joints_in_world[1:4, 1].min() - 0.05
    assert abs(pose.shortfall - (margin - low)) < 1e-9
