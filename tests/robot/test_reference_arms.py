"""The example-robot-data locator when the test extra is not installed."""

from __future__ import annotations

import pytest

from pipeweld.exceptions import ModelError
from pipeweld.robot import reference_arms


def test_missing_example_robot_data_names_the_test_extra(tmp_path, monkeypatch):
    missing = [tmp_path / "a" / "robots", tmp_path / "b" / "robots"]
    monkeypatch.setattr(reference_arms, "_candidate_dirs", lambda: missing)
    with pytest.raises(ModelError, match=r"pip install 'pipeweld\[test\]'") as err:
        reference_arms.robots_dir()
    assert str(missing[0]) in str(err.value) and str(missing[1]) in str(err.value)
    with pytest.raises(ModelError, match="not found"):
        reference_arms.load_robot_model("ur5")


def test_the_folder_found_is_the_first_that_exists(tmp_path, monkeypatch):
    present = tmp_path / "b" / "robots"
    present.mkdir(parents=True)
    monkeypatch.setattr(reference_arms, "_candidate_dirs",
                        lambda: [tmp_path / "a" / "robots", present, tmp_path])
    assert reference_arms.robots_dir() == present
