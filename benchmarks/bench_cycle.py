"""Benchmark of the cycle job (issue 16) on the paper's config: where its time goes.

Target (issue 16): the whole ``pipeweld cycle`` for the paper's robot in <= 10 s on 2
cores. Each round runs :func:`pipeweld.cycle.cycle_job.run_cycle` in this process on the
same planned weld (the ``ros/`` files are made in the job's process: the worker process
of earlier versions saved nothing, benchmarks/bench_speed_code.py). The table gives each
stage's median and best seconds over the rounds and its share of the job. Last,
``pipeweld cycle`` end to end as a subprocess (imports, planner, writing), with its ratio
to the target.

Run: ``.venv/bin/python benchmarks/bench_cycle.py [--rounds N] [--no-cli]``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGET_S = 10.0  # issue 16: the whole cycle job on 2 cores [s]
REPO = Path(__file__).resolve().parent.parent


def _job(cfg, plan) -> tuple[float, dict[str, float]]:
    """One in-process cycle job; wall time [s] and seconds per stage (files made too)."""
    from pipeweld.cycle.cycle_job import cycle_files, run_cycle
    from pipeweld.weld.stages import Stages

    start = time.perf_counter()
    progress = Stages(quiet=True)
    result = run_cycle(cfg, progress, plan=lambda _: plan)
    progress.stage("cycle files", cycle_files, result)
    return time.perf_counter() - start, dict(progress.timings)


def _table(runs: list[tuple[float, dict[str, float]]]) -> None:
    stages = list(runs[0][1])
    print(f"{'stage':24s} {'median s':>9s} {'best s':>8s} {'share':>6s}")
    wall = statistics.median(w for w, _ in runs)
    for name in stages:
        values = [t.get(name, 0.0) for _, t in runs]
        med = statistics.median(values)
        print(f"{name:24s} {med:9.3f} {min(values):8.3f} {med / wall:6.1%}")
    print(f"{'job (in process)':24s} {wall:9.3f} {min(w for w, _ in runs):8.3f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--no-cli", action="store_true", help="skip the end-to-end CLI runs")
    args = parser.parse_args()

    from pipeweld.config.loading import load_config
    from pipeweld.planning.planner import plan_weld_path

    cfg = load_config(None)
    start = time.perf_counter()
    plan = plan_weld_path(cfg)
    planner = time.perf_counter() - start
    _job(cfg, plan)  # warm-up: imports
    runs = [_job(cfg, plan) for _ in range(args.rounds)]
    print(f"paper cycle, {args.rounds} rounds after a warm-up; load average "
          f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} cpus; planner once {planner:.2f} s "
          "(in the table: the stand-in returning that plan)")
    _table(runs)
    if args.no_cli:
        return
    walls = []
    for _ in range(args.rounds):
        with tempfile.TemporaryDirectory() as tmp:
            start = time.perf_counter()
            subprocess.run([sys.executable, "-m", "pipeweld", "cycle", "--quiet", "-o",
                            str(Path(tmp) / "cycle")], check=True, cwd=REPO)
            walls.append(time.perf_counter() - start)
    med = statistics.median(walls)
    print(f"pipeweld cycle end to end (subprocess, planner and imports included): median "
          f"{med:.2f} s, best {min(walls):.2f} s, target {TARGET_S:g} s "
          f"({med / TARGET_S:.2f} x): "
          f"{'met' if med <= TARGET_S else 'NOT met'}")


if __name__ == "__main__":
    main()
