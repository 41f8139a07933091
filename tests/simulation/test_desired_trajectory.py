"""Tests of the desired-trajectory sampling (pipeweld.simulation.desired_trajectory)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from pipeweld.exceptions import ModelError
from pipeweld.simulation.desired_trajectory import sample_desired
from tests.simulate_support import AMP, OMEGA, Q0, sine_desired


def test_a_tuple_and_an_object_with_q_dq_ddq_sample_alike():
    t = np.linspace(0.0, 2.0, 9)  # [s]
    as_tuple = sample_desired(sine_desired, t)
    as_object = sample_desired(lambda tt: SimpleNamespace(**dict(zip(
        ("q", "dq", "ddq"), sine_desired(tt), strict=True))), t)  # fmt: skip
    np.testing.assert_array_equal(as_tuple.t, t)
    np.testing.assert_allclose(as_tuple.q, Q0 + AMP * np.sin(OMEGA * t[:, None]), rtol=1e-15)
    for name in ("q", "dq", "ddq"):
        np.testing.assert_array_equal(getattr(as_tuple, name), getattr(as_object, name))
        assert getattr(as_tuple, name).flags.c_contiguous


def test_malformed_desired_trajectories_raise_model_errors_naming_the_array():
    t = np.linspace(0.0, 1.0, 4)
    with pytest.raises(ModelError, match=r"desired\(t\)\.dq has shape \(4, 5\)"):
        sample_desired(lambda tt: (np.zeros((4, 6)), np.zeros((4, 5)), np.zeros((4, 6))), t)
    bad = np.zeros((4, 6))
    bad[2, 3] = np.nan
    with pytest.raises(ModelError, match=r"desired\(t\)\.ddq has non-finite"):
        sample_desired(lambda tt: (np.zeros((4, 6)), np.zeros((4, 6)), bad), t)
