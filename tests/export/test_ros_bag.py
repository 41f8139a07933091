import math

import numpy as np

from pipeweld.export.controller_samples import controller_samples
from pipeweld.export.ros_bag import (
    JOINT_STATE,
    JOINT_STATES_TOPIC,
    JOINT_TRAJECTORY,
    TRAJECTORY_TOPIC,
    joint_state_messages,
    ros_bag_files,
    typestore,
)
from pipeweld.motion.trajectory import joint_trajectory
from pipeweld.robot.description import JOINT_NAMES
from tests.export.export_support import fast_weld


def _read_bag(folder):
    from rosbags.rosbag2 import Reader

    store = typestore()
    out: dict[str, list] = {}
    with Reader(folder) as reader:
        for connection, stamp, raw in reader.messages():
            msg = store.deserialize_cdr(raw, connection.msgtype)
            out.setdefault(connection.topic, []).append((connection.msgtype, stamp, msg))
    return out


def test_bulk_joint_states_equal_rosbags_serialisation(paper_cfg, paper_robot):
    _, motion = fast_weld(paper_cfg)
    s = controller_samples(motion, 250.0, paper_robot.model)
    store = typestore()
    raw = joint_state_messages(s, JOINT_NAMES, store)
    cls, header, stamp = (store.types[k] for k in (
        JOINT_STATE, "std_msgs/msg/Header", "builtin_interfaces/msg/Time"))
    for k in (0, 1, 777, s.t.size - 1):
        sec, nanosec = divmod(int(s.stamp_ns[k]), 10**9)
        msg = cls(header=header(stamp=stamp(sec=sec, nanosec=nanosec), frame_id=""),
                  name=list(JOINT_NAMES), position=s.q[k], velocity=s.dq[k], effort=s.effort[k])
        assert raw[k] == bytes(store.serialize_cdr(msg, JOINT_STATE)), k


def test_the_bag_read_back_is_the_analytic_trajectory(tmp_path, paper_cfg, paper_robot):
    _, motion = fast_weld(paper_cfg)
    samples = controller_samples(motion, 250.0, paper_robot.model)
    waypoints = controller_samples(motion, 10.0, paper_robot.model)
    files = ros_bag_files(samples, waypoints, JOINT_NAMES, "bag")
    assert sorted(files) == ["bag/bag.db3", "bag/metadata.yaml"]
    for name, data in files.items():
        (tmp_path / name).parent.mkdir(exist_ok=True)
        (tmp_path / name).write_bytes(data)
    bag = _read_bag(tmp_path / "bag")
    states = bag[JOINT_STATES_TOPIC]
    # every tick k / 250 s and the end time: duration x rate + 1 when whole, one more if not
    assert len(states) == math.floor(motion.duration * 250.0) + 2
    t = np.array([m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec for _, _, m in states])
    np.testing.assert_allclose(t, samples.t, rtol=0, atol=1e-9)
    np.testing.assert_array_equal([stamp for _, stamp, _ in states], samples.stamp_ns)
    ref = joint_trajectory(motion.joint_path, motion.law, samples.t)  # independent evaluation
    q = np.array([m.position for _, _, m in states])
    dq = np.array([m.velocity for _, _, m in states])
    np.testing.assert_allclose(q, ref.q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(dq, ref.dq, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(np.array([m.effort for _, _, m in states]), samples.effort)
    assert {msgtype for msgtype, _, _ in states} == {JOINT_STATE}
    assert all(list(m.name) == list(JOINT_NAMES) for _, _, m in states)

    [(msgtype, stamp, traj)] = bag[TRAJECTORY_TOPIC]
    assert msgtype == JOINT_TRAJECTORY and stamp == 0
    assert list(traj.joint_names) == list(JOINT_NAMES)
    assert len(traj.points) == waypoints.t.size == math.floor(motion.duration * 10.0) + 2
    tw = np.array([p.time_from_start.sec + 1e-9 * p.time_from_start.nanosec for p in traj.points])
    np.testing.assert_allclose(tw, waypoints.t, rtol=0, atol=1e-9)
    refw = joint_trajectory(motion.joint_path, motion.law, waypoints.t)
    for field, want in (("positions", refw.q), ("velocities", refw.dq),
                        ("accelerations", refw.ddq)):
        got = np.array([getattr(p, field) for p in traj.points])
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-12, err_msg=field)
    assert all(len(p.effort) == 0 for p in traj.points)
