"""A ROS 2 bag of the motion, written with the pure-Python ``rosbags`` package (no ROS).

The bag (storage sqlite3, metadata version 8, message definitions of ROS 2 Jazzy, which
Humble's and Jazzy's ``sensor_msgs``/``trajectory_msgs`` share) holds two topics:

* ``/joint_trajectory``: one ``trajectory_msgs/msg/JointTrajectory`` with every waypoint
  (positions, velocities, accelerations and ``time_from_start``; no efforts, which a
  position or velocity ``joint_trajectory_controller`` refuses), stamped 0 = "start now";
* ``/joint_states``: one ``sensor_msgs/msg/JointState`` per controller tick, with the
  positions, velocities and feed-forward efforts.

Time stamps count from 0 at the start of the motion (``ros2 bag play`` publishes at
the recorded spacing). Serialising 10⁵ messages one by one with rosbags takes about
0.1 ms each, so the JointState messages are built in bulk: one message is serialised by
rosbags, and its byte layout (the fixed joint names, then the time stamp and the three
arrays at fixed offsets) is filled for every tick with numpy. The tests read the bag
back with rosbags' reader and deserialiser.

The bag is a folder (``metadata.yaml`` and ``<name>.db3``): :func:`ros_bag_files`
builds it in a temporary folder and returns its files' contents, which the job writes
into the output folder atomically with the rest.
"""

from __future__ import annotations

import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Literal

import numpy as np

from pipeweld.export.controller_samples import ControllerSamples

#: Topic of the JointState messages.
JOINT_STATES_TOPIC = "/joint_states"
#: Topic of the JointTrajectory message (a joint_trajectory_controller's command topic
#: is ``/<controller>/joint_trajectory``: remap it on playback).
TRAJECTORY_TOPIC = "/joint_trajectory"
JOINT_STATE = "sensor_msgs/msg/JointState"
JOINT_TRAJECTORY = "trajectory_msgs/msg/JointTrajectory"
#: rosbag2 metadata version written (ROS 2 Jazzy's).
BAG_VERSION: Literal[8] = 8


def typestore() -> Any:
    """The rosbags type store of ROS 2 Jazzy (imported here: not at ``import pipeweld``)."""
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_JAZZY)


def _time(store: Any, ns: int) -> Any:
    """A ``builtin_interfaces/msg/Time`` (or Duration, same fields) of ``ns`` nanoseconds."""
    sec, nanosec = divmod(int(ns), 1_000_000_000)
    return store.types["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanosec)


def joint_state_messages(
    samples: ControllerSamples, names: Sequence[str], store: Any
) -> list[bytes]:
    """One CDR-serialised ``sensor_msgs/msg/JointState`` per sample.

    Args:
        samples: the controller ticks.
        names: the joint names (the URDF's).
        store: the rosbags type store (:func:`typestore`).

    Returns:
        The serialised messages, as rosbags' ``serialize_cdr`` makes them (the tests
        compare them byte for byte).
    """
    cls = store.types[JOINT_STATE]
    header = store.types["std_msgs/msg/Header"]
    n_j = len(names)
    marks = [np.arange(n_j, dtype=float) + base for base in (1.25e3, 2.25e3, 3.25e3)]
    probe = cls(header=header(stamp=_time(store, 7 * 10**9 + 11), frame_id=""),
                name=list(names), position=marks[0], velocity=marks[1], effort=marks[2])
    template = np.frombuffer(bytes(store.serialize_cdr(probe, JOINT_STATE)), dtype=np.uint8)
    raw = template.tobytes()
    stamp_at = raw.index(np.array([7, 11], dtype="<u4").tobytes())
    array_at = [raw.index(m.astype("<f8").tobytes()) for m in marks]
    n = samples.t.shape[0]
    out = np.tile(template, (n, 1))
    sec, nanosec = np.divmod(samples.stamp_ns, 1_000_000_000)
    stamps = np.column_stack([sec, nanosec]).astype("<u4")
    out[:, stamp_at:stamp_at + 8] = stamps.view(np.uint8).reshape(n, 8)
    for at, values in zip(array_at, (samples.q, samples.dq, samples.effort), strict=True):
        block = np.ascontiguousarray(values, dtype="<f8").view(np.uint8).reshape(n, 8 * n_j)
        out[:, at:at + 8 * n_j] = block
    return [row.tobytes() for row in out]


def joint_trajectory_message(waypoints: ControllerSamples, names: Sequence[str], store: Any) -> Any:
    """The ``trajectory_msgs/msg/JointTrajectory`` of every waypoint (stamp 0: start now)."""
    point = store.types["trajectory_msgs/msg/JointTrajectoryPoint"]
    duration = store.types["builtin_interfaces/msg/Duration"]
    header = store.types["std_msgs/msg/Header"]
    points = []
    for k, ns in enumerate(waypoints.stamp_ns):
        sec, nanosec = divmod(int(ns), 1_000_000_000)
        points.append(point(
            positions=waypoints.q[k].copy(), velocities=waypoints.dq[k].copy(),
            accelerations=waypoints.ddq[k].copy(), effort=np.zeros(0),
            time_from_start=duration(sec=sec, nanosec=nanosec),
        ))
    return store.types[JOINT_TRAJECTORY](
        header=header(stamp=_time(store, 0), frame_id=""), joint_names=list(names), points=points
    )


def ros_bag_files(
    samples: ControllerSamples, waypoints: ControllerSamples, names: Sequence[str],
    name: str = "bag",
) -> dict[str, bytes]:
    """Build the bag in a temporary folder; return its files keyed ``<name>/<file>``.

    Args:
        samples: the controller ticks, one JointState each.
        waypoints: the JointTrajectory's points.
        names: the joint names (the URDF's).
        name: the bag folder's name (rosbags names the database after it).

    Returns:
        ``{"<name>/metadata.yaml": ..., "<name>/<name>.db3": ...}``.
    """
    # Here, not at the top: rosbags ~0.05 s more on `pipeweld --help`.
    from rosbags.rosbag2 import Writer

    store = typestore()
    states = joint_state_messages(samples, names, store)
    trajectory = store.serialize_cdr(joint_trajectory_message(waypoints, names, store),
                                     JOINT_TRAJECTORY)
    with tempfile.TemporaryDirectory(prefix="pipeweld-bag-") as tmp:
        folder = Path(tmp) / name
        with Writer(folder, version=BAG_VERSION) as writer:
            cmd = writer.add_connection(TRAJECTORY_TOPIC, JOINT_TRAJECTORY, typestore=store)
            state = writer.add_connection(JOINT_STATES_TOPIC, JOINT_STATE, typestore=store)
            writer.write(cmd, 0, trajectory)
            for stamp, data in zip(samples.stamp_ns.tolist(), states, strict=True):
                writer.write(state, stamp, data)
        return {f"{name}/{p.name}": p.read_bytes() for p in sorted(folder.iterdir())}
