"""Benchmark of the cycle job (issue 16) on the paper's config: where its time goes.

Target (issue 16): the whole ``pipeweld cycle`` for the paper's robot in <= 10 s on 2
cores. Each round runs :func:`pipeweld.cycle.cycle_job.run_cycle` in this process twice,
on the same planned weld: the baseline makes the ``ros/`` files in the job's own process
(``export_workers=0``, as the first version did), the job's default in an
:class:`pipeweld.cycle.export_pool.ExportPool` worker while the cycle is simulated and
animated. The table gives each stage's median and best seconds over the rounds, its
share of the job, and the median over rounds of the ratio to the same round's baseline
(the machine may be shared: rounds interleave the two). Last, ``pipeweld cycle`` end to
end as a subprocess (imports, planner, writing), against the target.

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


def _job(cfg, plan, workers: int) -> tuple[float, dict[str, float]]:
    """One in-process cycle job; wall time [s] and seconds per stage (files made too)."""
    from pipeweld.cycle.cycle_job import cycle_files, run_cycle
    from pipeweld.weld.stages import Stages

    start = time.perf_counter()
    progress = Stages(quiet=True)
    result = run_cycle(cfg, progress, plan=lambda _: plan, export_workers=workers)
    progress.stage("cycle files", cycle_files, result)
    return time.perf_counter() - start, dict(progress.timings)


def _table(runs: dict[str, list[tuple[float, dict[str, float]]]]) -> None:
    base, case = runs["baseline"], runs["worker"]
    stages = list(case[0][1])
    print(f"{'stage':24s} {'median s':>9s} {'best s':>8s} {'share':>6s} {'ratio':>7s}")
    wall = statistics.median(w for w, _ in case)
    for name in stages:
        values = [t.get(name, 0.0) for _, t in case]
        ratios = [t.get(name, 0.0) / b[1][name] for (_, t), b in zip(case, base, strict=True)
                  if b[1].get(name, 0.0) > 0.0]
        ratio = f"{statistics.median(ratios):6.2f}x" if ratios else "   new"
        med = statistics.median(values)
        print(f"{name:24s} {med:9.3f} {min(values):8.3f} {med / wall:6.1%} {ratio:>7s}")
    ratio = statistics.median(w / b[0] for (w, _), b in zip(case, base, strict=True))
    print(f"{'job (worker)':24s} {wall:9.3f} {min(w for w, _ in case):8.3f} {'':6s} "
          f"{ratio:6.2f}x")
    print(f"{'job (baseline, in proc)':24s} {statistics.median(w for w, _ in base):9.3f} "
          f"{min(w for w, _ in base):8.3f} {'':6s} {1.0:6.2f}x")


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
    _job(cfg, plan, 0)  # warm-up: imports
    runs: dict[str, list] = {"baseline": [], "worker": []}
    for _ in range(args.rounds):
        runs["baseline"].append(_job(cfg, plan, 0))
        runs["worker"].append(_job(cfg, plan, 1))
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
          f"{med:.2f} s, best {min(walls):.2f} s, target {TARGET_S:g} s: "
          f"{'met' if med <= TARGET_S else 'NOT met'}")


if __name__ == "__main__":
    main()
