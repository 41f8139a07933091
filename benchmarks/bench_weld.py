"""Benchmark of the weld job on the paper's config: issue 5's outputs stage by stage, and
`pipeweld weld` end to end with every output.

Target (issue 5): <= 10 s wall time on 2 cores for the issue's outputs (time law,
model, plan, joint trajectories, dynamics, summary, and writing robot.urdf,
workcell.urdf, trajectory.csv, summary.json, report.md). That pipeline runs
in process with the diagrams and the forward-dynamics verification off (the
motor sizing and structural check always run; they are listed apart). The
table gives the median over a few runs after one warm-up run that pays for
the imports, each stage's share, the planner's share, then one in-process run
of the full `pipeweld weld` (diagrams, verification, animation) for scale.

Run: ``.venv/bin/python benchmarks/bench_weld.py [--runs N] [--no-full]``.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

TARGET_S = 10.0  # issue 5: wall time for the issue's outputs on the paper's config [s]
PLANNER_STAGE = "plan weld path"
OTHER_ISSUES = ("motor sizing", "structural check")  # always run, not issue 5's outputs


def _issue5_run(out: Path) -> tuple[float, dict[str, float]]:
    """One run of the issue-5 pipeline; returns the wall time [s] and seconds per stage."""
    from pipeweld.cli import Progress
    from pipeweld.config import load_config
    from pipeweld.job import run_weld, write_weld_outputs

    start = time.perf_counter()
    progress = Progress(quiet=True)
    cfg = progress.stage("load config", load_config, None, {"verify.enabled": False})
    result = run_weld(cfg, progress, plot_format=None)
    progress.stage("write outputs", write_weld_outputs, result, out)
    return time.perf_counter() - start, dict(progress.timings)


def _full_cli_run(out: Path) -> float:
    from pipeweld.cli import main

    start = time.perf_counter()
    status = main(["weld", "--quiet", "-o", str(out)])
    if status not in (0, 1):
        raise SystemExit(f"pipeweld weld failed with status {status}")
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3, help="timed runs of the issue-5 pipeline")
    parser.add_argument("--no-full", action="store_true", help="skip the full `pipeweld weld`")
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="bench_weld.") as tmp:
        out = Path(tmp) / "paper"
        first, _ = _issue5_run(out)
        runs = [_issue5_run(out) for _ in range(max(args.runs, 1))]
        full = None if args.no_full else _full_cli_run(Path(tmp) / "full")

    walls = [w for w, _ in runs]
    names = list(runs[0][1])
    median = {n: statistics.median(s.get(n, 0.0) for _, s in runs) for n in names}
    wall = statistics.median(walls)
    other = sum(median.get(n, 0.0) for n in OTHER_ISSUES)
    issue5 = wall - other
    rest = max(wall - sum(median.values()), 0.0)

    print(f"bench_weld: paper config, issue-5 outputs, median of {len(walls)} runs "
          f"(first run {first:.2f} s with imports)")
    print(f"{'stage':28s} {'time [s]':>9s} {'share':>7s}")
    for name in names:
        tag = "  (other issue)" if name in OTHER_ISSUES else ""
        print(f"{name:28s} {median[name]:9.3f} {median[name] / wall:7.1%}{tag}")
    print(f"{'overhead':28s} {rest:9.3f} {rest / wall:7.1%}")
    print(f"{'total':28s} {wall:9.3f} {1.0:7.1%}")
    print()
    print(f"{'measure':44s} {'time [s]':>9s} {'target [s]':>10s} {'ratio':>7s}")
    print(f"{'issue-5 outputs (without motors/structure)':44s} {issue5:9.3f} "
          f"{TARGET_S:10.1f} {issue5 / TARGET_S:7.3f}")
    print(f"{'issue-5 pipeline as run (with them)':44s} {wall:9.3f} "
          f"{TARGET_S:10.1f} {wall / TARGET_S:7.3f}")
    if full is not None:
        print(f"{'full pipeweld weld (all outputs)':44s} {full:9.3f} "
              f"{TARGET_S:10.1f} {full / TARGET_S:7.3f}")
    planner = median.get(PLANNER_STAGE, 0.0)
    print(f"planner share: {planner:.3f} s = {planner / issue5:.1%} of the issue-5 outputs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
