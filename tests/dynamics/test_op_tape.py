"""The recorded-and-replayed program gives the bits of the direct numpy run."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.dynamics.op_tape import TAPE_BLOCK, TAPE_MIN_SAMPLES, Symbol, _allocate, evaluate_rows


def program(x: list) -> list:
    """A chain of dependent operations, constants both sides, and every kind of output."""
    a, b, c = x
    t = np.cos(a) * b - np.sin(c)
    u = 2.0 * t + (1.5 - b) * -c
    for _ in range(20):  # a long chain of temporaries: the workspace must reuse rows
        u = u * 0.5 + t
    return [u, t, b, 3.0, u, -a]  # an output twice, an input and a constant among them


def direct(x: list) -> list:
    return [np.broadcast_to(np.asarray(r, dtype=float), x[0].shape) for r in program(x)]


@pytest.mark.parametrize("n", [1, TAPE_MIN_SAMPLES - 1, TAPE_MIN_SAMPLES, 2 * TAPE_BLOCK + 123])
def test_evaluate_rows_is_bitwise_the_direct_run(n):
    rng = np.random.default_rng(n)
    inputs = list(rng.normal(size=(n, 3)).T)  # strided rows, as the recursion passes them
    outputs = list(np.full((6, n), np.nan))
    evaluate_rows(program, inputs, outputs)
    for got, want in zip(outputs, direct(inputs), strict=True):
        np.testing.assert_array_equal(got, want)


def test_workspace_reuses_rows_of_dead_temporaries():
    tape: list = []
    results = program([Symbol(tape, k) for k in range(3)])
    steps, copies, n_work = _allocate(tape, results, 3, len(results))
    assert len(steps) == len(tape) > 40
    assert n_work <= 4  # a handful of rows for 40+ temporaries
    assert {k for k, _ in copies} == {2, 3, 4}  # the input, the constant, the repeated output
