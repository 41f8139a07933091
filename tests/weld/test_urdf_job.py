"""The urdf job (pipeweld.weld.urdf_job): a new pipe size and scaled links, then the files."""

from __future__ import annotations

import math

import pytest

from pipeweld.exceptions import ConfigError
from pipeweld.robot.description import render_robot_urdf, render_workcell_urdf
from pipeweld.weld.urdf_job import urdf_config, write_urdfs


def test_links_are_scaled_each_by_the_factor_and_nothing_else_changes(paper_cfg):
    cfg = urdf_config(paper_cfg, None, "keep-surface", 1.25)
    for new, old in zip(cfg.robot.link_lengths, paper_cfg.robot.link_lengths, strict=True):
        assert new == 1.25 * old
    assert cfg.pipe == paper_cfg.pipe
    assert urdf_config(paper_cfg, None, "keep-surface", None) == paper_cfg


def test_a_new_pipe_keeping_its_centre_moves_only_its_size(paper_cfg):
    cfg = urdf_config(paper_cfg, 2.0 * paper_cfg.pipe.diameter, "keep-centre", None)
    assert cfg.pipe.diameter == 2.0 * paper_cfg.pipe.diameter
    assert (cfg.pipe.distance, cfg.pipe.centre_height) == (paper_cfg.pipe.distance,
                                                           paper_cfg.pipe.centre_height)


@pytest.mark.parametrize("factor", [0.0, -1.0, math.inf, math.nan])
def test_a_scale_that_is_not_a_finite_positive_number_is_refused(paper_cfg, factor):
    with pytest.raises(ConfigError) as caught:
        urdf_config(paper_cfg, None, "keep-surface", factor)
    assert caught.value.field == "--scale-links"


def test_the_urdfs_written_are_the_rendered_ones(paper_cfg, tmp_path):
    robot = write_urdfs(paper_cfg, tmp_path / "robot.urdf", None)
    assert robot == render_robot_urdf(paper_cfg) == (tmp_path / "robot.urdf").read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["robot.urdf"]
    write_urdfs(paper_cfg, tmp_path / "r.urdf", tmp_path / "cell.urdf")
    assert (tmp_path / "cell.urdf").read_text() == render_workcell_urdf(paper_cfg)
