"""Benchmark of the weld-path planner (issue 4): the paper's full plan, wall time.

Times ``plan_weld_path(load_config())`` (d = 3.0 m, plinth column as an
obstacle: ladder search on both elbow branches, fine search, spline smoothing,
verification on a 0.05 deg grid). Prints the median and best of the repeats,
the ratio to the 5 s target and to the prototype's 60 s (its range was
60-100 s on 2 cores; that prototype is not in this repository, so its figure is
a constant, not re-measured), and the minimum clearance of links 2..5 from the
pipe. The machine may be shared: the load average is printed.

Run: ``.venv/bin/python benchmarks/bench_planner.py [--repeats R]``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

TARGET_S = 5.0  # [s] issue 4 target, 2 cores
PROTOTYPE_S = 60.0  # [s] the prototype's time, lower end of its 60-100 s


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="timed repeats (median, best)")
    args = parser.parse_args(argv)

    import warnings

    from pipeweld.config import load_config
    from pipeweld.planning.planner import plan_weld_path

    warnings.simplefilter("ignore", RuntimeWarning)
    cfg = load_config()
    times = []
    path = None
    for _ in range(args.repeats):
        start = time.perf_counter()
        path = plan_weld_path(cfg)
        times.append(time.perf_counter() - start)
    med, best = statistics.median(times), min(times)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(
        f"paper plan (d = {cfg.pipe.distance} m, column obstacle), {args.repeats} repeats; "
        f"load average {load:.2f} on {os.cpu_count()} CPUs"
    )
    header = f"{'quantity':34s} {'value':>10s} {'target':>8s} {'ratio':>7s} {'vs 60 s':>8s}"
    print(header)
    print("-" * len(header))
    print(f"{'plan_weld_path median [s]':34s} {med:10.2f} {TARGET_S:8.1f} {med / TARGET_S:7.2f} "
          f"{med / PROTOTYPE_S:8.3f}")  # fmt: skip
    print(f"{'plan_weld_path best [s]':34s} {best:10.2f} {TARGET_S:8.1f} {best / TARGET_S:7.2f} "
          f"{best / PROTOTYPE_S:8.3f}")  # fmt: skip
    print(f"{'min clearance links 2..5 [m]':34s} {path.min_fine_clearance:10.3f}")
    print(f"{'min floor height [m]':34s} {path.floor_clearance.min():10.3f}")
    print(f"{'min column distance links 3..6 [m]':34s} {path.plinth_clearance.min():10.3f}")
    print(f"{'max |dq/dphi| [rad/rad]':34s} {path.max_joint_rate:10.3f}")
    print(f"{'max tip error [m]':34s} {path.max_tip_error:10.2g}")
    print(f"verdict: {'meets' if med <= TARGET_S else 'MISSES'} the {TARGET_S:g} s target; "
          f"{PROTOTYPE_S / med:.0f}x faster than the prototype")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
