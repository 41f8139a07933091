"""The cycle's ros/ files made in a worker (pipeweld.cycle.export_pool) equal those made here."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.cycle.export_pool import ExportPool
from pipeweld.export.controller_export import export_files
from pipeweld.export.controller_samples import ControllerSamples


def _samples(n: int, seed: int) -> ControllerSamples:
    rng = np.random.default_rng(seed)
    t = np.arange(n) / 250.0
    q, dq, ddq, effort = (rng.normal(size=(n, 6)) for _ in range(4))
    return ControllerSamples(t=t, q=q, dq=dq, ddq=ddq, effort=effort)


def test_the_worker_makes_the_same_files_as_this_process():
    ticks, waypoints = _samples(500, 1), _samples(20, 2)
    here = export_files(ticks, waypoints)
    with ExportPool(1) as pool:
        pool.submit(ticks, waypoints)
        there = pool.files()
    assert sorted(there) == sorted(here)
    for name in ("ros/joint_states.csv", "ros/joint_trajectory.yaml"):
        assert there[name] == here[name]
    with ExportPool(0) as pool:  # no worker: made here
        pool.submit(ticks, waypoints)
        assert pool.files()["ros/joint_states.csv"] == here["ros/joint_states.csv"]


def test_files_before_a_submit_is_an_error():
    with ExportPool(0) as pool, pytest.raises(RuntimeError, match="nothing submitted"):
        pool.files()
