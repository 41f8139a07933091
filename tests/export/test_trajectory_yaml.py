import numpy as np
import pytest
import yaml

from pipeweld.exceptions import NonFiniteValueError
from pipeweld.export.controller_samples import ControllerSamples, controller_samples
from pipeweld.export.trajectory_yaml import joint_trajectory_yaml, yaml_float
from pipeweld.robot.description import JOINT_NAMES
from tests.export.export_support import fast_weld


def test_floats_read_back_as_the_same_floats():
    rng = np.random.default_rng(3)
    values = [1e-05, -2e-300, 1e22, 0.0, -0.0, 5.0, 1.5e16, *rng.normal(size=50) * 1e-7]
    for v in values:
        back = yaml.safe_load(yaml_float(v))
        assert isinstance(back, float) and back == v, (v, yaml_float(v))
    assert yaml.safe_load(repr(1e-05)) == "1e-05"  # why the .0 is needed (YAML 1.1)


def test_the_yaml_is_the_joint_trajectory_message(paper_cfg, paper_robot):
    _, motion = fast_weld(paper_cfg)
    w = controller_samples(motion, 10.0, paper_robot.model)
    msg = yaml.safe_load(joint_trajectory_yaml(w, JOINT_NAMES))
    assert msg["header"] == {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""}
    assert msg["joint_names"] == list(JOINT_NAMES)
    assert len(msg["points"]) == w.t.size
    for key, want in (("positions", w.q), ("velocities", w.dq), ("accelerations", w.ddq)):
        np.testing.assert_array_equal(np.array([p[key] for p in msg["points"]]), want)
    stamps = [p["time_from_start"] for p in msg["points"]]
    assert stamps[1] == {"sec": 0, "nanosec": 100_000_000}
    assert stamps[-1]["sec"] * 10**9 + stamps[-1]["nanosec"] == w.stamp_ns[-1]
    assert all(p["effort"] == [] for p in msg["points"])


def test_a_non_finite_point_is_refused():
    t = np.array([0.0, 1.0])
    z = np.zeros((2, 6))
    w = ControllerSamples(t=t, q=z, dq=z, ddq=z, effort=z)
    object.__setattr__(w, "ddq", np.full((2, 6), np.inf))  # built around the self-check
    with pytest.raises(NonFiniteValueError, match="point 0"):
        joint_trajectory_yaml(w, JOINT_NAMES)
