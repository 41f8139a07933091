"""plots/best_arm.png: the links drawn are the forward kinematics of the worst sample."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeweld.config.loading import load_config
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.plots.best_arm import LINK_GIDS, ArmPanel, best_arm_figure, worst_sample
from pipeweld.plots.rendering import figure_bytes

N = 40  # samples of each synthetic weld


def _weld(seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A seeded stand-in weld: (N, 6) poses, (N, 6) efforts [N, N m], (N,) seam angles."""
    rng = np.random.default_rng(seed)
    q = np.column_stack([rng.uniform(2.5, 3.5, N), rng.uniform(-1.5, 1.5, (N, 5))])
    return q, rng.normal(0.0, 50.0, (N, 6)), np.linspace(0.0, 2.0 * math.pi, N)


def _argmax_abs_tau2(effort: np.ndarray) -> int:
    """The first sample of the largest |tau2|, by a plain loop (not numpy's argmax)."""
    best = 0
    for i in range(len(effort)):
        if abs(effort[i][1]) > abs(effort[best][1]):
            best = i
    return best


def _lines(ax) -> dict[str, np.ndarray]:
    return {ln.get_gid(): np.asarray(ln.get_xydata(), dtype=float) for ln in ax.get_lines()
            if ln.get_gid() is not None}


def _panels():
    cfg = load_config(None, {})
    design = load_config(None, {"pipe.distance": 1.5, "robot.link_lengths":
                                [0.9, 0.8, 0.7, 0.6, 0.5]})
    q0, e0, phi0 = _weld(1)
    q1, e1, phi1 = _weld(2)
    e1[7, 1] = -1e4  # the design's peak is a negative torque: |tau2| decides
    return (ArmPanel("configured arm", cfg, q0, e0, phi0),
            ArmPanel("design", design, q1, e1, phi1))


def test_the_drawn_links_are_the_forward_kinematics_of_the_peak_tau2_sample():
    panels = _panels()
    fig = best_arm_figure(*panels)
    assert len(fig.axes) == 2
    for ax, panel in zip(fig.axes, panels, strict=True):
        k = _argmax_abs_tau2(panel.effort)
        lengths = panel.cfg.robot.link_lengths
        joints = forward_kinematics(panel.q[k], lengths).joint_positions_in_world
        lines = _lines(ax)
        for i, gid in enumerate(LINK_GIDS[:4]):  # link k from joint k to joint k+1
            np.testing.assert_allclose(lines[gid], joints[i:i + 2], rtol=0.0, atol=1e-12)
        # link 6 from joint 6 to the torch's back end, torch.length + stickout before the tip
        theta6 = math.fsum(panel.q[k, 1:])
        axis = np.array([math.cos(theta6), math.sin(theta6)])
        t = panel.cfg.torch
        back = joints[5] - (t.stickout + t.length) * axis
        nozzle = joints[5] - t.stickout * axis
        np.testing.assert_allclose(lines["link6"], [joints[4], back], rtol=0.0, atol=1e-12)
        np.testing.assert_allclose(lines["torch"], [back, nozzle], rtol=0.0, atol=1e-12)
        np.testing.assert_allclose(lines["electrode"], [nozzle, joints[5]], rtol=0.0,
                                   atol=1e-12)
        np.testing.assert_allclose(lines["tip"], [joints[5]], rtol=0.0, atol=1e-12)
        assert f"sample {k + 1} of {N}" in ax.get_title()
        assert f"{abs(panel.effort[k, 1]):.4g} N m" in ax.get_title()
    assert "sample 8 of" in fig.axes[1].get_title()  # the planted negative peak
    # one window for both panels, so that the arms compare
    assert fig.axes[0].get_xlim() == fig.axes[1].get_xlim()
    assert fig.axes[0].get_ylim() == fig.axes[1].get_ylim()
    assert figure_bytes(fig)[:8] == b"\x89PNG\r\n\x1a\n"


def test_worst_sample_is_the_first_largest_absolute_tau2():
    effort = np.zeros((5, 6))
    effort[:, 1] = [1.0, -3.0, 3.0, 2.0, -3.0]
    effort[:, 2] = [0.0, 0.0, 0.0, 99.0, 0.0]  # another joint does not count
    assert worst_sample(effort) == 1 == _argmax_abs_tau2(effort)
    assert worst_sample(effort, joint=3) == 3
    for seed in range(5):
        e = _weld(seed)[1]
        assert worst_sample(e) == _argmax_abs_tau2(e)


@pytest.mark.parametrize("bad", [np.zeros((0, 6)), np.zeros((3, 5)), np.zeros(6)])
def test_worst_sample_refuses_what_is_not_n_by_6(bad):
    with pytest.raises(ValueError, match="effort"):
        worst_sample(bad)


def test_a_panel_without_a_path_is_drawn_with_its_note():
    _, design = _panels()
    cfg = load_config(None, {})
    why = "the planner finds no path: no pose at the seam's start"
    fig = best_arm_figure(ArmPanel("configured arm", cfg, note=why), design)
    empty, drawn = fig.axes
    assert not set(LINK_GIDS) & set(_lines(empty))  # no arm in the path-less panel
    assert set(LINK_GIDS) <= set(_lines(drawn))
    notes = [t.get_text() for t in empty.texts if t.get_gid() == "note"]
    assert notes and " ".join(notes[0].split()) == why
    assert "no weld path" in empty.get_title()
    assert figure_bytes(fig)[:8] == b"\x89PNG\r\n\x1a\n"
    # neither arm planned: the cell alone, twice
    both = best_arm_figure(ArmPanel("configured arm", cfg, note=why),
                           ArmPanel("design", cfg, note=why))
    assert all(not set(LINK_GIDS) & set(_lines(ax)) for ax in both.axes)
    assert figure_bytes(both)[:4] == b"\x89PNG"
