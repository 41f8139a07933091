"""The cycle tests' reduced procedure: the example's root and cap, each one way round.

Each pass ccw from 3 o'clock in two sectors (its first two), so that its two arcs start
where the paper's weld does: two arcs plan faster than the example's ten (its cycle is
tested once, in test_multipass.py).
"""

from __future__ import annotations

import pytest

from pipeweld.config.job_config import Config, config_from_dict
from tests.procedure_support import example_data


def one_way(p: dict, start: float) -> dict:
    """Pass ``p`` of the example's YAML made one way (ccw) round from clock ``start``."""
    p = dict(p, direction="ccw", start_clock=start)
    p.pop("tie_in", None)
    half = (start + 6.0) % 12.0
    s = p["sectors"]
    p["sectors"] = [dict(s[0], from_clock=start, to_clock=half),
                    dict(s[1], from_clock=half, to_clock=start)]
    return p


def reduced_config(**overrides: object) -> Config:
    """The reduced two-pass procedure (root and cap), with ``overrides`` (dotted keys)."""
    data = example_data()
    passes = data["procedure"]["passes"]
    data["procedure"]["passes"] = [one_way(passes[0], 3.0), one_way(passes[4], 3.0)]
    cfg = config_from_dict(data, name="reduced")
    return cfg.replace(**overrides) if overrides else cfg


@pytest.fixture(scope="session")
def reduced_cfg() -> Config:
    """The reduced procedure's configuration."""
    return reduced_config()
