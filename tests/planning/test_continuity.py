"""Why the ladder's paths die, against a reference programme on the small arm.

The reference (:func:`tests.planning.small_arm.reference_minimax`) recomputes every edge's
joint steps in float64 from the nodes' angles: the least joint rate at which a grid path
exists is the least, over the paths, of the largest joint step on the path over the rung
spacing, a minimax the bisection of :func:`needed_joint_rate` must bracket.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.geometry.seam import seam_from_config
from pipeweld.planning.continuity import (
    RATE_TOLERANCE,
    continuity_failure,
    needed_joint_rate,
)
from pipeweld.planning.requirements.requirement_set import NODE_CONSTRAINTS
from pipeweld.planning.search import COARSE_RATE, Ladder, build_ladder
from tests.planning.small_arm import (
    allowed_without,
    coarse_cfg,
    largest_step_edges,
    rate_edges,
    reference_minimax,
)

REACH = 2  # the search's grid steps per rung


def _small(paper_cfg, **changes):
    cfg = coarse_cfg(paper_cfg, **changes)
    seam = seam_from_config(cfg)
    return cfg, seam, build_ladder(cfg, seam)


def _dphi(ladder: Ladder) -> float:
    return float(ladder.phi[1] - ladder.phi[0])


def _node_cost(allowed: np.ndarray) -> np.ndarray:
    return np.where(allowed, 0.0, np.inf)


def _reference_rate(ladder: Ladder) -> float:
    """Least max_joint_rate [rad/rad] with a grid path: min over paths of the largest step / h."""
    best = math.inf
    for grid in ladder.branches:
        steps = largest_step_edges(grid.nodes.theta4, grid.nodes.theta5, REACH, _dphi(ladder))
        for k in ladder.windings:
            value, _ = reference_minimax(_node_cost(allowed_without(grid.nodes, k)), steps, REACH)
            best = min(best, value)
    return best / (COARSE_RATE * abs(_dphi(ladder)))


def _edges(ladder: Ladder, rate: bool = True) -> list[list[np.ndarray]]:
    """Per branch, the reference's edge costs: the rate limit's, or every edge (rate=False)."""
    out = []
    for grid in ladder.branches:
        t4, t5 = grid.nodes.theta4, grid.nodes.theta5
        if rate:
            out.append(rate_edges(t4, t5, REACH, _dphi(ladder), ladder.settings.max_step))
        else:
            out.append([np.zeros((25,) + t4.shape[1:])] * (len(ladder.phi) - 1))
    return out


def _reference_paths(ladder: Ladder, edges: list[list[np.ndarray]], skip: str | None = None):
    """(any path, latest rung where every path died) over the branches and windings."""
    found, died = False, 0
    for grid, branch_edges in zip(ladder.branches, edges, strict=True):
        for k in ladder.windings:
            cost = _node_cost(allowed_without(grid.nodes, k, skip))
            value, d = reference_minimax(cost, branch_edges, REACH)
            found |= math.isfinite(value)
            died = max(died, d)
    return found, died


def test_no_failure_when_the_small_arm_has_a_path(paper_cfg):
    cfg, seam, ladder = _small(paper_cfg)
    assert _reference_paths(ladder, _edges(ladder))[0]
    assert continuity_failure(cfg, seam) is None


@pytest.mark.parametrize(
    "changes",
    [
        {"planner.max_joint_rate": 0.3},
        {"planner.max_joint_rate": 0.6},
        {"planner.max_joint_rate": 0.3, "weld.direction": "cw"},  # phi decreasing
        {"planner.max_joint_rate": 0.5, "pipe.centre_height": 2.0},
    ],
)
def test_a_low_rate_limit_binds_and_the_needed_rate_brackets_the_reference(paper_cfg, changes):
    cfg, seam, ladder = _small(paper_cfg, **changes)
    found, died = _reference_paths(ladder, _edges(ladder))
    assert not found and _reference_paths(ladder, _edges(ladder, rate=False))[0]
    failure = continuity_failure(cfg, seam)
    assert failure is not None
    assert failure.rate_binds and failure.constraint is None
    want = _reference_rate(ladder)
    assert cfg.planner.max_joint_rate < want
    top = want * (1.0 + RATE_TOLERANCE) * (1.0 + 1e-5)  # the bisection's bracket, float32
    assert want * (1.0 - 1e-5) <= failure.needed_rate <= top
    assert failure.phi_died == float(ladder.phi[died])
    assert failure.phi_reached == float(ladder.phi[died - 1])


def test_needed_joint_rate_from_above_stays_within_the_tolerance(paper_cfg):
    _, _, ladder = _small(paper_cfg, **{"planner.max_joint_rate": 0.3})
    least = _reference_rate(ladder)
    for start in (0.1 * least, 0.9 * least, 1.5 * least):
        got = needed_joint_rate(ladder, start)
        assert got >= max(start, least * (1.0 - 1e-5))
        assert got <= max(start, least) * (1.0 + RATE_TOLERANCE) * (1.0 + 1e-5)


@pytest.mark.parametrize(
    ("changes", "want"),
    [
        ({"pipe.centre_height": 1.0}, "pipe"),
        ({"construction.column": "in_plane", "pipe.distance": 2.8}, "bodies"),
        ({"pipe.distance": 9.0}, None),  # out of reach: no one constraint restores a path
    ],
)
def test_the_constraint_whose_removal_restores_a_path(paper_cfg, changes, want):
    cfg, seam, ladder = _small(paper_cfg, **changes)
    edges = _edges(ladder)
    found, died = _reference_paths(ladder, edges)
    assert not found and not _reference_paths(ladder, _edges(ladder, rate=False))[0]  # no rate
    restores = [c for c in NODE_CONSTRAINTS if _reference_paths(ladder, edges, skip=c)[0]]
    assert (restores[0] if restores else None) == want
    failure = continuity_failure(cfg, seam)
    assert failure is not None
    assert not failure.rate_binds and failure.needed_rate is None
    assert failure.constraint == want
    assert failure.phi_died == float(ladder.phi[died])
    assert failure.phi_reached == float(ladder.phi[max(died - 1, 0)])
