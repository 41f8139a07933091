"""The ``trajectory_msgs/msg/JointTrajectory`` as YAML, for ``ros2 topic pub``.

``ros2 topic pub /joint_trajectory trajectory_msgs/msg/JointTrajectory "$(cat file)"``
(or, from ros2cli's ``--yaml-file`` on, ``--yaml-file file``) reads the message's fields:
a header (stamp 0: start now), the URDF's joint names and one flow-style line per
waypoint with positions, velocities, accelerations (SI: m, rad, and their rates), an
empty effort and ``time_from_start`` as ``{sec, nanosec}``.

Floats are written in full precision (``repr``), with a ``.0`` before an exponent that
lacks a point: YAML 1.1 (PyYAML, which ros2cli uses) reads ``1e-05`` as a string, but
``1.0e-05`` as a float. A shell argument holds at most 128 KiB (Linux's
MAX_ARG_STRLEN), a few hundred waypoints: for a longer trajectory use ``--yaml-file`` or a
larger ``export.waypoint_step``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from pipeweld.exceptions import NonFiniteValueError
from pipeweld.export.controller_samples import ControllerSamples


def yaml_float(value: float) -> str:
    """``repr`` of a finite float, as YAML 1.1 reads it back as that float."""
    text = repr(float(value))
    if "e" in text and "." not in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}.0e{exponent}"
    return text


def _floats(row: Sequence[float]) -> str:
    return "[" + ", ".join(yaml_float(v) for v in row) + "]"


def joint_trajectory_yaml(
    waypoints: ControllerSamples, names: Sequence[str], name: str = "joint_trajectory.yaml"
) -> str:
    """The YAML text of the JointTrajectory message of ``waypoints``.

    Args:
        waypoints: the trajectory's points.
        names: the joint names (the URDF's).
        name: the document's name, for the error.

    Raises:
        NonFiniteValueError: on a NaN or an infinity (ControllerSamples refuses them, so
            only for a sample built otherwise).
    """
    matrix = np.concatenate([waypoints.q, waypoints.dq, waypoints.ddq], axis=1)
    if not np.isfinite(matrix).all():
        row = int(np.argwhere(~np.isfinite(matrix))[0][0])
        raise NonFiniteValueError(name, f"point {row}", float(matrix[row].sum()))
    lines = [
        "header:",
        "  stamp: {sec: 0, nanosec: 0}",
        "  frame_id: ''",
        "joint_names: [" + ", ".join(names) + "]",
        "points:",
    ]
    n_j = len(names)
    for k, ns in enumerate(waypoints.stamp_ns.tolist()):
        sec, nanosec = divmod(ns, 1_000_000_000)
        row = matrix[k].tolist()
        lines.append(
            f"- {{positions: {_floats(row[:n_j])}, velocities: {_floats(row[n_j:2 * n_j])}, "
            f"accelerations: {_floats(row[2 * n_j:])}, effort: [], "
            f"time_from_start: {{sec: {sec}, nanosec: {nanosec}}}}}"
        )
    return "\n".join(lines) + "\n"
