from __future__ import annotations

import numpy as np

from pipeweld.config.job_config import config_digest, config_from_dict
from pipeweld.sweep.points import data_digest, sweep_points
from pipeweld.sweep.spec import load_spec
from tests.sweep.support import write_spec


def test_grid_is_the_cartesian_product_last_axis_fastest(tmp_path):
    spec = load_spec(write_spec(tmp_path, {"pipe.diameter": [0.8, 1.0, 1.2],
                                           "pipe.distance": [2.9, 3.1]}))
    points = sweep_points(spec)
    assert [p.index for p in points] == list(range(6))
    assert [p.values for p in points] == [(d, x) for d in (0.8, 1.0, 1.2) for x in (2.9, 3.1)]
    for p in points:
        assert (p.data["pipe"]["diameter"], p.data["pipe"]["distance"]) == p.values
        assert p.data["verify"]["enabled"] is False  # the verification never runs per point
        assert p.digest == data_digest(p.data)
    assert len({p.digest for p in points}) == 6
    # The digest follows the configuration's values: a config built from the data has
    # the same canonical form, so equal data means equal settings.
    cfg = config_from_dict(points[0].data)
    assert config_digest(cfg) == data_digest(cfg.to_dict())


def test_link_scale_and_element_axes(tmp_path, paper_cfg):
    spec = load_spec(write_spec(tmp_path, {"robot.link_lengths[4]": [2.0],
                                           "link_scale": [0.5, 1.0]}))
    lengths = [p.data["robot"]["link_lengths"] for p in sweep_points(spec)]
    base = list(paper_cfg.robot.link_lengths[:4]) + [2.0]
    np.testing.assert_allclose(lengths[0], 0.5 * np.array(base), rtol=0, atol=1e-15)
    np.testing.assert_allclose(lengths[1], base, rtol=0, atol=0)


def test_latin_hypercube_has_one_point_per_stratum_and_is_seeded(tmp_path):
    axes = {"pipe.diameter": {"start": 0.5, "stop": 1.5}, "pipe.distance": {"start": 2.8,
            "stop": 3.6}, "structure.stations": {"start": 11, "stop": 50}}
    n = 20
    spec = load_spec(write_spec(tmp_path, axes, sampling="lhs", points=n, seed=7))
    points = sweep_points(spec)
    assert len(points) == n
    values = np.array([p.values for p in points], dtype=float)
    for k, (lo, hi) in enumerate(((0.5, 1.5), (2.8, 3.6))):
        strata = np.floor((values[:, k] - lo) / (hi - lo) * n).astype(int)
        assert sorted(strata) == list(range(n))  # each of the n strata exactly once
    assert all(isinstance(p.values[2], int) and 11 <= p.values[2] <= 50 for p in points)
    again = sweep_points(load_spec(write_spec(tmp_path, axes, sampling="lhs", points=n, seed=7,
                                              name="again.yaml")))
    assert [p.values for p in again] == [p.values for p in points]
    other = sweep_points(load_spec(write_spec(tmp_path, axes, sampling="lhs", points=n, seed=8,
                                              name="other.yaml")))
    assert [p.values for p in other] != [p.values for p in points]


def test_lhs_list_axis_draws_each_value_equally(tmp_path):
    spec = load_spec(write_spec(tmp_path, {"structure.material": ["pmma", "al6061_t6"]},
                                sampling="lhs", points=10, seed=0))
    drawn = [p.values[0] for p in sweep_points(spec)]
    assert sorted(drawn) == ["al6061_t6"] * 5 + ["pmma"] * 5
