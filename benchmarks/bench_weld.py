"""Benchmark of the weld job: `pipeweld weld` end to end on the paper's config, and each stage.

Target (issue 5): <= 10 s wall time on 2 cores for the issue's outputs. The
table gives the median over a few in-process runs (after one warm-up run that
pays for the imports), each stage's median and share, the planner's share,
and one cold run of the installed command in a fresh process.

Run: ``.venv/bin/python benchmarks/bench_weld.py [--runs N]``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGET_S = 10.0  # issue 5: wall time of `pipeweld weld` on the paper's config [s]
PLANNER_STAGE = "plan weld path"


def _run_in_process(out: Path) -> tuple[float, dict[str, float]]:
    from pipeweld.cli import main

    start = time.perf_counter()
    status = main(["weld", "--quiet", "-o", str(out)])
    wall = time.perf_counter() - start
    if status not in (0, 1):
        raise SystemExit(f"pipeweld weld failed with status {status}")
    timings = json.loads((out / "summary.json").read_text())["timings"]
    return wall, timings


def _run_cold(out: Path) -> float:
    exe = Path(sys.executable).with_name("pipeweld")
    start = time.perf_counter()
    subprocess.run([str(exe), "weld", "--quiet", "-o", str(out)], check=False)
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3, help="timed in-process runs (median)")
    parser.add_argument("--no-cold", action="store_true", help="skip the fresh-process run")
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="bench_weld.") as tmp:
        out = Path(tmp) / "paper"
        warm_up, _ = _run_in_process(out)
        walls, stages = [], []
        for _ in range(max(args.runs, 1)):
            wall, timings = _run_in_process(out)
            walls.append(wall)
            stages.append(timings)
        cold = None if args.no_cold else _run_cold(Path(tmp) / "cold")

    wall = statistics.median(walls)
    names = list(stages[0])
    median = {n: statistics.median(s.get(n, 0.0) for s in stages) for n in names}
    rest = max(wall - sum(median.values()), 0.0)
    rows = [(n, median[n]) for n in names] + [("write outputs, config, overhead", rest)]

    print(f"bench_weld: pipeweld weld on the paper's config, median of {len(walls)} runs")
    print(f"{'stage':34s} {'time [s]':>10s} {'share':>7s}")
    for name, sec in rows:
        print(f"{name:34s} {sec:10.3f} {sec / wall:7.1%}")
    print(f"{'total (in process)':34s} {wall:10.3f} {1.0:7.1%}")
    print()
    print(f"{'measure':34s} {'time [s]':>10s} {'target [s]':>10s} {'ratio':>7s}")
    print(f"{'end to end, in process (median)':34s} {wall:10.3f} {TARGET_S:10.1f} "
          f"{wall / TARGET_S:7.3f}")
    print(f"{'first run (imports, caches)':34s} {warm_up:10.3f} {TARGET_S:10.1f} "
          f"{warm_up / TARGET_S:7.3f}")
    if cold is not None:
        print(f"{'cold `pipeweld weld` process':34s} {cold:10.3f} {TARGET_S:10.1f} "
              f"{cold / TARGET_S:7.3f}")
    planner = median.get(PLANNER_STAGE, 0.0)
    print(f"planner share: {planner:.3f} s of {wall:.3f} s = {planner / wall:.1%}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
