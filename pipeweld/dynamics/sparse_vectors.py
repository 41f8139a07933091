"""3-vectors over N samples whose components may be exact constants.

The Newton-Euler recursion of :mod:`pipeweld.dynamics.newton_euler` works on vectors
whose three components are each an (N,) array over the samples or an exact
Python float constant (0.0 most often: the base is at rest, a planar arm's
angular velocity has no x or y component, an axis-permutation placement
moves components without mixing them). The operations below skip products
with 0 and +-1 and sums with 0, so the recursion costs only the terms that are
not identically zero. The values are those of dense algebra up to rounding
(they are bit for bit when no constant is involved). Measured on the paper's
planar arm (N = 10,000): 0.28 µs per sample, against 1.6 µs for the same
recursion in dense (3, N) numpy algebra.

A component may also be a :class:`pipeweld.dynamics.op_tape.Symbol`, which records the
operations instead of running them; nothing here depends on which.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any, SupportsFloat

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
#: One component over the N samples: an (N,) array, an exact float constant, or
#: a tape symbol (:mod:`pipeweld.dynamics.op_tape`). Any on purpose: the recursion is
#: duck-typed over the three (a Union would need every mixed operator declared).
Comp = Any


def add(a: Comp, b: Comp) -> Comp:
    """Sum a + b, skipping a constant 0."""
    if type(a) is float:
        if a == 0.0:
            return b
        return a + b if type(b) is float else b + a
    if type(b) is float and b == 0.0:
        return a
    return a + b


def sub(a: Comp, b: Comp) -> Comp:
    """Difference a - b, skipping a constant 0."""
    if type(b) is float:
        if b == 0.0:
            return a
        return a - b
    if type(a) is float and a == 0.0:
        return -b
    return a - b


def mul(a: Comp, b: Comp) -> Comp:
    """Product a * b, skipping a constant factor 0 or +-1."""
    if type(b) is not float:
        if type(a) is not float:
            return a * b
        a, b = b, a
    if type(a) is float or (b != 0.0 and b != 1.0 and b != -1.0):
        return a * b
    if b == 0.0:
        return 0.0
    return a if b == 1.0 else -a


class Vec3:
    """A 3-vector of components (see the module docstring); immutable.

    ``u + v``, ``u * k`` (k a component), ``cross(u, v)``, ``dot(u, v)``;
    iterating gives the three components.
    """

    __slots__ = ("x", "y", "z")

    def __init__(self, x: Comp, y: Comp, z: Comp) -> None:
        self.x, self.y, self.z = x, y, z

    @classmethod
    def const(cls, values: Iterable[SupportsFloat]) -> Vec3:
        """A constant vector from three numbers (e.g. a (3,) array), as exact floats."""
        x, y, z = (float(v) for v in values)
        return cls(x, y, z)

    def __iter__(self):
        return iter((self.x, self.y, self.z))

    def __add__(self, other: Vec3) -> Vec3:
        return Vec3(add(self.x, other.x), add(self.y, other.y), add(self.z, other.z))

    def __mul__(self, k: Comp) -> Vec3:
        return Vec3(mul(self.x, k), mul(self.y, k), mul(self.z, k))


#: The zero vector and the joint axis Ẑ of a joint-aligned frame.
ZERO = Vec3(0.0, 0.0, 0.0)
Z_AXIS = Vec3(0.0, 0.0, 1.0)


def cross(u: Vec3, v: Vec3) -> Vec3:
    """Cross product u × v."""
    return Vec3(
        sub(mul(u.y, v.z), mul(u.z, v.y)),
        sub(mul(u.z, v.x), mul(u.x, v.z)),
        sub(mul(u.x, v.y), mul(u.y, v.x)),
    )


def dot(u: Vec3, v: Vec3) -> Comp:
    """Dot product u · v."""
    return add(add(mul(u.x, v.x), mul(u.y, v.y)), mul(u.z, v.z))


class ConstMat3:
    """A constant 3x3 matrix; ``M @ v`` for a :class:`Vec3` v."""

    __slots__ = ("rows",)

    def __init__(self, matrix: Array) -> None:
        self.rows = tuple(Vec3.const(row) for row in np.asarray(matrix, dtype=float))

    def __matmul__(self, v: Vec3) -> Vec3:
        r0, r1, r2 = self.rows
        return Vec3(dot(r0, v), dot(r1, v), dot(r2, v))


class RotZ:
    """Rotation about z by q, given c = cos q and s = sin q; ``Rz @ v`` and ``Rz.T @ v``."""

    __slots__ = ("c", "s", "transposed")

    def __init__(self, c: Comp, s: Comp, transposed: bool = False) -> None:
        self.c, self.s, self.transposed = c, s, transposed

    @property
    def T(self) -> RotZ:  # noqa: N802 (the matrix transpose, as numpy spells it)
        """The inverse rotation Rz(q)ᵀ = Rz(-q)."""
        return RotZ(self.c, self.s, not self.transposed)

    def __matmul__(self, v: Vec3) -> Vec3:
        c, s = self.c, self.s
        if self.transposed:
            return Vec3(add(mul(c, v.x), mul(s, v.y)), sub(mul(c, v.y), mul(s, v.x)), v.z)
        return Vec3(sub(mul(c, v.x), mul(s, v.y)), add(mul(s, v.x), mul(c, v.y)), v.z)
