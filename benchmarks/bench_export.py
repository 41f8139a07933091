"""Benchmark of the controller and ROS 2 export (issue 16): where its time goes.

For the paper's weld (planned once, not timed), the stages of
:func:`pipeweld.export.controller_export.controller_export` at ``export.rate`` (250 Hz
by default, about 0.16 M ticks) are timed one by one, in interleaved rounds (the
machine may be shared), and the table gives the median and best seconds and the
microseconds per tick:

* ``states``: the analytic path at the ticks (chain rule on q(phi(t)));
* ``efforts``: the inverse dynamics (``pin.rnea`` loop);
* ``cdr``: the JointState messages built in bulk (numpy on one rosbags template);
* ``cdr, rosbags``: the same one by one with rosbags' serialiser, on 2 % of the ticks
  and scaled (why the bulk build);
* ``bag``: the whole bag (cdr, the JointTrajectory, rosbags' sqlite writer);
* ``yaml``: the JointTrajectory YAML (waypoints every ``export.waypoint_step``);
* ``csv``: joint_states.csv (full-precision ``repr`` of every float, one join), and
  ``csv, csv_text``: the same text by pipeweld.outputs.text_formats.csv_text (per-row writer);
* ``total``: ``controller_export`` itself.

Run: ``.venv/bin/python benchmarks/bench_export.py [--rate HZ] [--repeats R]``.
"""

from __future__ import annotations

import argparse
import statistics
import time


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rate", type=float, default=250.0, help="export.rate [Hz]")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()

    from pipeweld.config.loading import load_config
    from pipeweld.dynamics.rigid_body import rnea_effort
    from pipeweld.export import controller_export as ce
    from pipeweld.export import controller_samples as cs
    from pipeweld.export import ros_bag as rb
    from pipeweld.export import trajectory_yaml as ty
    from pipeweld.motion.time_law import time_law_from_config
    from pipeweld.outputs.text_formats import csv_text
    from pipeweld.planning.planner import plan_weld_path
    from pipeweld.robot.description import JOINT_NAMES
    from pipeweld.robot.model import load_model

    cfg = load_config(None, {"export.rate": args.rate})
    model = load_model(cfg).model
    motion = cs.WeldMotion(plan_weld_path(cfg).joint_path, time_law_from_config(cfg))
    t = cs.tick_times(motion.duration, args.rate)
    samples = cs.controller_samples(motion, args.rate, model)
    waypoints = cs.controller_samples(motion, 1.0 / cfg.export.waypoint_step, model)
    store = rb.typestore()
    part = cs.ControllerSamples(t=samples.t[::50], q=samples.q[::50], dq=samples.dq[::50],
                                ddq=samples.ddq[::50], effort=samples.effort[::50])

    def one_by_one() -> None:
        cls, header = store.types[rb.JOINT_STATE], store.types["std_msgs/msg/Header"]
        for k in range(part.t.size):
            msg = cls(header=header(stamp=rb._time(store, int(part.stamp_ns[k])), frame_id=""),
                      name=list(JOINT_NAMES), position=part.q[k], velocity=part.dq[k],
                      effort=part.effort[k])
            store.serialize_cdr(msg, rb.JOINT_STATE)

    states = motion.states(t)
    cases = {
        "states": (lambda: motion.states(t), 1.0),
        "efforts": (lambda: rnea_effort(model, states.q, states.dq, states.ddq), 1.0),
        "cdr": (lambda: rb.joint_state_messages(samples, JOINT_NAMES, store), 1.0),
        "cdr, rosbags": (one_by_one, samples.t.size / part.t.size),
        "bag": (lambda: rb.ros_bag_files(samples, waypoints, JOINT_NAMES), 1.0),
        "yaml": (lambda: ty.joint_trajectory_yaml(waypoints, JOINT_NAMES), 1.0),
        "csv": (lambda: ce.controller_csv(samples), 1.0),
        "csv, csv_text": (lambda: csv_text(*ce.controller_table(samples)), 1.0),
        "total": (lambda: ce.controller_export(motion, model, cfg), 1.0),
    }
    times: dict[str, list[float]] = {name: [] for name in cases}
    for _ in range(args.repeats):
        for name, (run, scale) in cases.items():
            start = time.perf_counter()
            run()
            times[name].append((time.perf_counter() - start) * scale)
    n = samples.t.size
    print(f"paper weld: {motion.duration:.1f} s at {args.rate:g} Hz = {n} ticks, "
          f"{waypoints.t.size} waypoints; median of {args.repeats} rounds")
    print(f"{'stage':<14} {'median s':>9} {'best s':>8} {'µs/tick':>8}")
    for name, values in times.items():
        med = statistics.median(values)
        print(f"{name:<14} {med:9.3f} {min(values):8.3f} {1e6 * med / n:8.2f}")


if __name__ == "__main__":
    main()
