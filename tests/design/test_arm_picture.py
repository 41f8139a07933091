"""design/arm_picture: each round's panel holds its weld's samples, or the planner's reason."""

from __future__ import annotations

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest

from pipeweld.config.loading import load_config
from pipeweld.design.arm_picture import best_arm_png, round_panel
from pipeweld.design.evaluation import RoundEvaluation
from pipeweld.design.fixed_point import DesignRound
from pipeweld.design.parts_choice import PartsChoice

REFUSAL = "ladder search: no reachable feasible pose at seam angle phi=0 rad"


def _round(trajectory) -> DesignRound:
    cfg = load_config(None, {})
    ev = RoundEvaluation(PartsChoice(("",) * 6, ("",) * 5), True, None, (0.0,) * 6, 1.0, {},
                         trajectory=trajectory)
    return DesignRound(1, cfg, None, ev, None, 0.0)


def test_a_refused_round_is_a_panel_with_the_planners_reason():
    refused = DesignRound(1, load_config(None, {}), None, None, REFUSAL, 0.0)
    panel = round_panel("configured arm", refused)
    assert panel.q is None and panel.effort is None and REFUSAL in panel.note
    png = best_arm_png(refused, refused)
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_round_with_its_trajectory_is_drawn_from_its_samples():
    rng = np.random.default_rng(4)
    q = np.column_stack([np.full(9, 3.0), rng.uniform(-1.0, 1.0, (9, 5))])
    traj = SimpleNamespace(q=q, phi=np.linspace(0.0, 1.0, 9),
                           dynamics=SimpleNamespace(effort=rng.normal(size=(9, 6))))
    panel = round_panel("design", _round(traj))
    assert panel.q is q and panel.effort is traj.dynamics.effort and panel.phi is traj.phi
    assert panel.note == "" and panel.cfg.name == "paper"


@pytest.mark.slow
def test_a_round_without_its_trajectory_is_planned_again_to_the_same_weld():
    """A round sent back from a worker (``light_outcome``): the same path, planned again."""
    from pipeweld.design.evaluation import evaluate_round
    from pipeweld.design.length_scale import scaled_config

    cfg = scaled_config(load_config(None, {"pipe.diameter": 0.2, "pipe.distance": 0.7}),
                        0.1439)
    ev = evaluate_round(cfg)
    full = DesignRound(1, cfg, None, ev, None, 0.0)
    light = dataclasses.replace(full, evaluation=dataclasses.replace(ev, trajectory=None,
                                                                      model=None))
    a, b = round_panel("design", full), round_panel("design", light)
    np.testing.assert_array_equal(b.q, a.q)
    np.testing.assert_array_equal(b.phi, a.phi)
    np.testing.assert_allclose(b.effort, a.effort, rtol=1e-12, atol=1e-9)
