"""Run a straight-line program of numpy row operations, recorded once and replayed in blocks.

Why. Run directly on (N,) arrays, the Newton-Euler recursion allocates a few
hundred temporaries per call; on the project's VM their page faults (glibc
trims and regrows its heap) cost about as much as the arithmetic (measured:
~2500 faults per call for N = 10,000; the replay makes the recursion with
world axes ~25 % faster in benchmarks/bench_dynamics.py).

How. :func:`evaluate_rows` runs a *program*: a function from a list of input
rows to a list of output components, using only ``+``, ``-``, ``*``, unary
minus and unary ufuncs such as ``np.cos`` (operands may also be Python float
constants). For fewer than :data:`TAPE_MIN_SAMPLES` samples it is called on
the arrays. From there on it is called once on :class:`Symbol` inputs, which
record each operation; every temporary gets a row of a small workspace that is
reused as soon as the value is dead, outputs are computed straight into their
rows, and the tape is replayed block by block of samples with ``out=``. Same
operations in the same order: the same bits as the direct run.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

#: From this many samples on, :func:`evaluate_rows` replays a tape (recording and
#: allocating it costs ~0.5-2 ms, about a direct run of 1000-3000 samples).
TAPE_MIN_SAMPLES = 2048
#: Most samples per replayed block: the workspace (a few tens of rows) stays in cache.
TAPE_BLOCK = 4096


class Symbol:
    """A value of the recorded program: an input row (id >= 0) or a temporary (id < 0)."""

    __slots__ = ("tape", "id")

    def __init__(self, tape: list, ident: int) -> None:
        self.tape = tape
        self.id = ident

    def _op(self, func, a, b) -> Symbol:
        out = Symbol(self.tape, -len(self.tape) - 1)
        self.tape.append((func, out, a, b))
        return out

    def __add__(self, other):
        return self._op(np.add, self, other)

    def __radd__(self, other):
        return self._op(np.add, other, self)

    def __sub__(self, other):
        return self._op(np.subtract, self, other)

    def __rsub__(self, other):
        return self._op(np.subtract, other, self)

    def __mul__(self, other):
        return self._op(np.multiply, self, other)

    def __rmul__(self, other):
        return self._op(np.multiply, other, self)

    def __neg__(self):
        return self._op(np.multiply, self, -1.0)  # exact, as np.negative

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        """Record a unary ufunc call such as ``np.cos(symbol)``."""
        if method != "__call__" or kwargs or len(inputs) != 1:
            return NotImplemented
        return self._op(ufunc, self, None)


def evaluate_rows(
    program: Callable[[list[Any]], list[Any]], inputs: list[Array], outputs: list[Array]
) -> None:
    """Fill ``outputs[k]`` with ``program(inputs)[k]``, directly or by a tape replay.

    Args:
        program: maps a list of input rows to a list of output components (rows
            or float constants), with the operations the module docstring lists.
        inputs: (N,) rows, possibly strided views.
        outputs: (N,) writable rows, as many as the program returns.
    """
    if inputs[0].shape[0] < TAPE_MIN_SAMPLES:
        for row, comp in zip(outputs, program(inputs), strict=True):
            row[...] = comp
        return
    tape: list = []
    results = program([Symbol(tape, k) for k in range(len(inputs))])
    steps, copies, n_work = _allocate(tape, results, len(inputs), len(outputs))
    n = inputs[0].shape[0]
    blocks = -(-n // TAPE_BLOCK)
    block = -(-n // blocks)  # equal blocks of at most TAPE_BLOCK samples
    work = np.empty((n_work, block))
    n_in = len(inputs)
    for start in range(0, n, block):
        stop = min(start + block, n)
        rows = [x[start:stop] for x in inputs]
        rows += [x[start:stop] for x in outputs]
        rows += [w[: stop - start] for w in work]
        for func, a, b, o in steps:
            if b is None:
                func(rows[a], out=rows[o])
            else:
                func(
                    a if type(a) is float else rows[a],
                    b if type(b) is float else rows[b],
                    out=rows[o],
                )
        for k, ref in copies:
            rows[n_in + k][...] = ref if type(ref) is float else rows[ref]


def _allocate(tape: list, results: list, n_in: int, n_out: int):
    """Rows for the tape's values; returns (steps, copies, workspace rows).

    Rows are numbered inputs, then outputs, then workspace. An input is its own
    row; a temporary that is an output is computed straight into its output
    row; any other temporary takes a workspace row, given back when its last
    reader has run (liveness). ``copies`` fill the outputs that are inputs,
    constants or another output's value.
    """
    slot: dict[int, int] = {}
    for k, r in enumerate(results):
        if type(r) is Symbol and r.id < 0:
            slot.setdefault(r.id, k)
    last: dict[int, int] = {}
    for step, (_, _, a, b) in enumerate(tape):
        for x in (a, b):
            if type(x) is Symbol and x.id < 0:
                last[x.id] = step
    where: dict[int, int] = {}  # temporary id -> row
    free: list[int] = []
    n_work = 0
    steps = []
    for step, (func, out, a, b) in enumerate(tape):
        if out.id not in slot and out.id not in last:
            continue  # never read and not an output
        ra, rb = _ref(a, where), _ref(b, where)
        for x in (a, b):  # operands read for the last time give their row back first
            if type(x) is Symbol and last.get(x.id) == step and x.id in where:
                if x.id not in slot:
                    free.append(where.pop(x.id))
        if out.id in slot:
            where[out.id] = n_in + slot[out.id]
        else:
            if not free:
                free.append(n_in + n_out + n_work)
                n_work += 1
            where[out.id] = free.pop()
        steps.append((func, ra, rb, where[out.id]))
    copies = [
        (k, _ref(r, where))
        for k, r in enumerate(results)
        if not (type(r) is Symbol and r.id < 0 and slot[r.id] == k)
    ]
    return steps, copies, n_work


def _ref(x, where: dict[int, int]):
    """Operand reference: None, a float constant, or a row index."""
    if x is None:
        return None
    if type(x) is not Symbol:
        return float(x)
    return x.id if x.id >= 0 else where[x.id]
