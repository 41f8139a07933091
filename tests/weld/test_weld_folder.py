"""Reading a weld folder back (pipeweld.weld.weld_folder): what animate --from plays."""

from __future__ import annotations

import os

import numpy as np
import pytest

from pipeweld.config.loading import load_config
from pipeweld.exceptions import ConfigError
from pipeweld.outputs.text_formats import csv_text, yaml_text
from pipeweld.robot.description import render_robot_urdf
from pipeweld.weld.weld_folder import fd2_caught, folder_urdf, read_weld_folder


@pytest.fixture(scope="module")
def weld_dir(tmp_path_factory, paper_cfg):
    folder = tmp_path_factory.mktemp("weld") / "my-weld"
    folder.mkdir()
    t = np.linspace(0.0, 2.0, 5)
    q = np.outer(t, np.arange(1.0, 7.0))
    header = ["t", *(f"q{i}" for i in range(1, 7)), "extra"]
    (folder / "trajectory.csv").write_text(csv_text(header, [t, *q.T, -t]))
    (folder / "robot.urdf").write_text(render_robot_urdf(paper_cfg))
    cfg = paper_cfg.replace(**{"robot.density": 1500.0})
    (folder / "config.yaml").write_text(yaml_text(cfg.to_dict(), "config.yaml"))
    return folder


def _never():
    raise AssertionError("the --config configuration was made")


def test_the_folder_gives_the_motion_its_robot_and_its_config_named_after_it(weld_dir):
    read = read_weld_folder(weld_dir, ["weld.dt=0.2"], _never, config_given=False)
    t = np.linspace(0.0, 2.0, 5)
    np.testing.assert_array_equal(read.t, t)
    np.testing.assert_array_equal(read.q, np.outer(t, np.arange(1.0, 7.0)))
    assert read.cfg.name == "my-weld"
    assert read.cfg.robot.density == 1500.0 and read.cfg.weld.dt == 0.2  # file, then --set
    assert read.urdf == (weld_dir / "robot.urdf").read_text()


def test_config_given_wins_over_the_folders(weld_dir, paper_cfg):
    read = read_weld_folder(weld_dir, [], lambda: paper_cfg, config_given=True)
    assert read.cfg is paper_cfg


def test_a_folder_without_trajectory_is_refused_naming_from(tmp_path):
    with pytest.raises(ConfigError, match="--from") as caught:
        read_weld_folder(tmp_path, [], _never, config_given=False)
    assert caught.value.field == "--from"


def test_a_bad_field_of_the_folder_config_names_the_file(tmp_path, weld_dir):
    folder = tmp_path / "w"
    folder.mkdir()
    (folder / "trajectory.csv").write_bytes((weld_dir / "trajectory.csv").read_bytes())
    text = (weld_dir / "config.yaml").read_text().replace("density: 1500.0", "density: -1.0")
    (folder / "config.yaml").write_text(text)
    with pytest.raises(ConfigError) as caught:
        read_weld_folder(folder, [], _never, config_given=False)
    assert caught.value.field == f"{folder / 'config.yaml'}: robot.density"
    # a --set field at fault is named as given
    with pytest.raises(ConfigError) as caught:
        read_weld_folder(weld_dir, ["robot.density=-2"], _never, config_given=False)
    assert caught.value.field == "robot.density"


def test_no_robot_urdf_is_none_and_a_broken_one_is_refused(tmp_path, paper_cfg):
    assert folder_urdf(tmp_path / "robot.urdf") is None
    bad = tmp_path / "robot.urdf"
    bad.write_text(render_robot_urdf(paper_cfg).replace('<mass value="', '<mass value="nan" x="',
                                                        1))
    with pytest.raises(ConfigError, match="robot URDF of a `pipeweld weld` folder"):
        folder_urdf(bad)
    bad.write_bytes(b"\xff\xfe not utf-8")
    with pytest.raises(ConfigError, match=str(bad)):
        folder_urdf(bad)


def test_what_is_written_to_descriptor_2_is_caught_not_shown(capfd):
    with fd2_caught() as printed:
        os.write(2, b"urdfdom: Error\n")
    assert printed.getvalue() == "urdfdom: Error\n"
    assert capfd.readouterr().err == ""
    assert load_config().name == "paper"  # descriptor 2 is back
    os.write(2, b"shown\n")
    assert capfd.readouterr().err == "shown\n"
