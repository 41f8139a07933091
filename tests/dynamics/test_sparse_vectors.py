"""Constant-skipping 3-vector algebra against dense numpy."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.dynamics.sparse_vectors import ConstMat3, RotZ, Vec3, add, cross, dot, mul, sub

N = 7


def mixed_vector(rng, pattern: str) -> tuple[Vec3, np.ndarray]:
    """A Vec3 of arrays ('a') and constants 0, 1, -1, c ('0', '1', 'm', 'c'); its dense form."""
    comps, dense = [], []
    for kind in pattern:
        if kind == "a":
            x = rng.normal(size=N)
            comps.append(x)
            dense.append(x)
        else:
            c = {"0": 0.0, "1": 1.0, "m": -1.0, "c": float(rng.normal())}[kind]
            comps.append(c)
            dense.append(np.full(N, c))
    return Vec3(*comps), np.array(dense)


def as_dense(v: Vec3) -> np.ndarray:
    return np.array([np.broadcast_to(np.asarray(c, dtype=float), (N,)) for c in v])


PATTERNS = ["aaa", "00a", "a0c", "1ma", "c0m", "000"]


@pytest.mark.parametrize("pu", PATTERNS)
@pytest.mark.parametrize("pv", PATTERNS)
def test_vector_operations_equal_dense_algebra(pu, pv):
    rng = np.random.default_rng(sum(map(ord, pu + pv)))
    (u, du), (v, dv) = mixed_vector(rng, pu), mixed_vector(rng, pv)
    k = rng.normal(size=N)
    np.testing.assert_allclose(as_dense(u + v), du + dv, rtol=1e-15, atol=0.0)
    np.testing.assert_allclose(as_dense(u * k), du * k, rtol=1e-15, atol=0.0)
    np.testing.assert_allclose(as_dense(cross(u, v)), np.cross(du, dv, axis=0), atol=1e-14)
    np.testing.assert_allclose(
        np.broadcast_to(dot(u, v), (N,)), np.sum(du * dv, axis=0), atol=1e-14
    )
    m = rng.normal(size=(3, 3))
    m[0, 1], m[2, 2] = 0.0, 1.0  # exact constants are skipped, not lost
    np.testing.assert_allclose(as_dense(ConstMat3(m) @ v), m @ dv, atol=1e-14)
    q = rng.uniform(-np.pi, np.pi, size=N)
    c, s = np.cos(q), np.sin(q)
    rz = np.array([[c, -s, 0 * c], [s, c, 0 * c], [0 * c, 0 * c, 0 * c + 1]])  # (3, 3, N)
    np.testing.assert_allclose(
        as_dense(RotZ(c, s) @ v), np.einsum("ijn,jn->in", rz, dv), atol=1e-14
    )
    np.testing.assert_allclose(
        as_dense(RotZ(c, s).T @ v), np.einsum("jin,jn->in", rz, dv), atol=1e-14
    )


def test_constants_zero_and_one_cost_no_operation():
    x = np.arange(3.0)
    assert mul(x, 0.0) == 0.0 and type(mul(x, 0.0)) is float
    assert mul(1.0, x) is x and add(0.0, x) is x and add(x, 0.0) is x and sub(x, 0.0) is x
    np.testing.assert_array_equal(mul(x, -1.0), -x)
    np.testing.assert_array_equal(sub(0.0, x), -x)
    assert mul(2.0, 3.0) == 6.0 and add(2.0, 3.0) == 5.0
    planar = cross(Vec3(0.0, 0.0, x), Vec3(0.0, 0.0, x + 1.0))  # parallel z vectors
    assert all(type(c) is float and c == 0.0 for c in planar)
