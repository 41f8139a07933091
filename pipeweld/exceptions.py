"""Errors raised by pipeweld.

Every error derives from :class:`PipeweldError`. Each carries the offending
value and, where one exists, the valid range, so that the CLI can print a
single line that tells the user what to change.
"""

from __future__ import annotations

import os
from typing import Any


class PipeweldError(Exception):
    """Base class of every error pipeweld raises on purpose."""


class ConfigError(PipeweldError, ValueError):
    """A configuration field has a missing, malformed or out-of-range value.

    Attributes:
        field: dotted name of the field, e.g. ``robot.density``.
        value: the offending value as given.
        expected: a short description of what is valid.
    """

    def __init__(self, field: str, value: Any, expected: str) -> None:
        self.field = field
        self.value = value
        self.expected = expected
        super().__init__(f"{field}: invalid value {value!r} (expected {expected})")


class DuplicateKeyError(ConfigError):
    """A YAML mapping gives one key twice (YAML itself would keep the last without a word).

    Attributes:
        source: where the YAML came from, e.g. ``config.yaml`` or ``--set robot.density``.
        key: dotted path of the key from the top of the document, e.g. ``robot.density``.
        lines: the 1-based line numbers of its first and its second occurrence.
    """

    def __init__(self, source: str, key: str, first: int, second: int) -> None:
        super().__init__(key, [first, second], "each key once in its mapping")
        self.source = source
        self.key = key
        self.lines = (first, second)
        where = f"both on line {first}" if first == second else f"lines {first} and {second}"
        self.args = (f"{source}: key {key!r} given twice ({where})",)


def _shown_path(path: str | os.PathLike[str]) -> str:
    """``path`` quoted for a one-line message; a path of more than 160 characters is cut."""
    text = os.fspath(path)
    text = text if isinstance(text, str) else os.fsdecode(text)
    if len(text) <= 160:
        return repr(text)
    return f"{text[:60] + '...' + text[-60:]!r} ({len(text)} characters)"


class OutputPathError(PipeweldError, OSError):
    """An output path cannot be written (e.g. its folder does not exist).

    Attributes:
        path: the path as given.
        reason: why it cannot be written.
        option: the command-line option that gave it (e.g. ``-o``), if any.
    """

    def __init__(
        self, path: str | os.PathLike[str], reason: str, option: str | None = None
    ) -> None:
        self.path = path
        self.reason = reason
        self.option = option
        where = f"{option}: " if option else ""
        super().__init__(f"{where}output path {_shown_path(path)}: {reason}")


class NonFiniteValueError(PipeweldError, ValueError):
    """An output would hold NaN or an infinity; pipeweld never writes one.

    Attributes:
        document: the output (e.g. ``summary.json``).
        where: the key path (``motors.q2.peak``) or the column and row of the value.
        value: the non-finite value.
    """

    def __init__(self, document: str, where: str, value: Any) -> None:
        self.document = document
        self.where = where
        self.value = value
        super().__init__(f"{document}: {where} is {value!r} (expected a finite number)")


class InfeasiblePath(PipeweldError):
    """The weld path cannot be followed by the arm without violating a constraint.

    Attributes:
        reason: what fails (out of reach, collision, joint limit, ...).
        phi: seam angle [rad] of the first failing sample, if known.
        value: the offending quantity (e.g. a distance [m]), if known.
        valid: a description of the valid range, if known.
    """

    def __init__(
        self,
        reason: str,
        phi: float | None = None,
        value: Any = None,
        valid: str | None = None,
    ) -> None:
        self.reason = reason
        self.phi = phi
        self.value = value
        self.valid = valid
        msg = f"infeasible weld path: {reason}"
        if phi is not None:
            msg += f" at seam angle phi={phi:.6g} rad ({phi * 180.0 / 3.141592653589793:.2f} deg)"
        if value is not None:
            msg += f"; value {value!r}"
        if valid is not None:
            msg += f"; valid: {valid}"
        super().__init__(msg)


class ArcInfeasible(InfeasiblePath):
    """One arc of a weld procedure cannot be followed (pipeweld.procedure.arc_plans).

    Attributes:
        arc_index: the arc's index in the procedure's arcs, in welding order (a
            double-up pass is two arcs) [-].
        field: the pass's field, e.g. ``procedure.passes[1]``.
        reason, phi, value, valid: as :class:`InfeasiblePath`'s; ``reason`` names the
            pass, its half and the arc's radius.
    """

    def __init__(self, arc_index: int, field: str, reason: str, phi: float | None = None,
                 value: Any = None, valid: str | None = None) -> None:
        self.arc_index = arc_index
        self.field = field
        super().__init__(reason, phi, value, valid)


class CycleCollision(PipeweldError):
    """A phase of the weld cycle breaks a clearance or a joint limit (pipeweld.cycle).

    Attributes:
        phase: the phase's name (e.g. ``approach``).
        reason: what fails (e.g. "links 2..5 too close to the pipe").
        time: time since the start of the phase [s].
        place: where (the arm's joint positions there, as text).
        value: the offending quantity (e.g. a distance [m]).
        valid: the valid range.
    """

    def __init__(self, phase: str, reason: str, time: float, place: str, value: float,
                 valid: str) -> None:
        self.phase, self.reason, self.time = phase, reason, time
        self.place, self.value, self.valid = place, value, valid
        super().__init__(f"cycle phase {phase!r}: {reason} at {time:.4g} s into the phase "
                         f"({place}); value {value:.6g}; valid: {valid}")


class ModelError(PipeweldError):
    """A robot model (URDF / Pinocchio) is missing something pipeweld needs."""
