"""Benchmark of the weld job on the paper's config: issue 5's outputs stage by stage, and
`pipeweld weld` end to end with every output.

Target (issue 5): <= 10 s wall time on 2 cores for the issue's outputs (time law,
model, plan, joint trajectories, dynamics, summary, and writing robot.urdf,
workcell.urdf, trajectory.csv, summary.json, report.md). That pipeline runs
in process with the diagrams and the forward-dynamics verification off (the
motor sizing and structural check always run; they are listed apart). The
table gives the median over a few runs after one warm-up run that pays for
the imports, each stage's share, the planner's share.

Then the diagrams (issue 11 item 8): the old rendering path, i.e. pipeweld/plots/diagrams.py
as of commit 82f5f45 (read with ``git show`` and loaded as a module, so the baseline is the
code that shipped, measured in this same run on the same trajectory), against the new one
rendered in this process and by a FigurePool of 1 (the job's default) and 2 worker
processes (cold: includes starting the workers; warm: a second batch in the same pool).
Last, the full ``pipeweld weld`` (diagrams, verification, animation) as a subprocess,
end to end with the imports, against the 5 s target, with its "diagrams" stage (the
job's wait for the figures after the verification and the animation).

With the full job, the example procedure's ``pipeweld weld``
(robot_description/config/pipe_5g_multipass.yaml: five passes double-up, ten arcs) as a
subprocess too, against that full single-pass job of the same run (issue 26: <= 3x).

Run: ``.venv/bin/python benchmarks/bench_weld.py [--runs N] [--full-runs N] [--no-full]
[--no-diagrams] [--no-procedure]``.
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import subprocess
import sys
import tempfile
import time
import types
from pathlib import Path

TARGET_S = 10.0  # issue 5: wall time for the issue's outputs on the paper's config [s]
FULL_TARGET_S = 5.0  # issue 11 item 8: the whole `pipeweld weld` on 2 cores [s]
DIAGRAMS_TARGET_S = 1.0  # issue 11 item 8: the diagrams stage [s]
OLD_DIAGRAMS = "82f5f45:pipeweld/plots/diagrams.py"  # the rendering before issue 11
REPO = Path(__file__).resolve().parent.parent
PLANNER_STAGE = "plan weld path"
OTHER_ISSUES = ("motor sizing", "structural check")  # always run, not issue 5's outputs
PROCEDURE = REPO / "robot_description" / "config" / "pipe_5g_multipass.yaml"
PROCEDURE_TARGET = 3.0  # issue 26: the example procedure's weld / the single-pass weld [-]


def _issue5_run(out: Path) -> tuple[float, dict[str, float]]:
    """One run of the issue-5 pipeline; returns the wall time [s] and seconds per stage."""
    from pipeweld.config.loading import load_config
    from pipeweld.weld.stages import Stages
    from pipeweld.weld.weld_job import run_weld
    from pipeweld.weld.weld_outputs import write_weld_outputs

    start = time.perf_counter()
    progress = Stages(quiet=True)
    cfg = progress.stage("load config", load_config, None, {"verify.enabled": False})
    result = run_weld(cfg, progress, plot_format=None)
    progress.stage("write outputs", write_weld_outputs, result, out)
    return time.perf_counter() - start, dict(progress.timings)


def _full_cli_run(out: Path, config: Path | None = None) -> tuple[float, dict[str, float]]:
    """`pipeweld weld` in a fresh interpreter: wall time [s] and the stage timings.

    Run as ``python -m pipeweld`` (what the ``pipeweld`` script runs), so that the time
    includes the interpreter's start and its exit as a user's command does.
    """
    extra = [] if config is None else ["--config", str(config)]
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "pipeweld", "weld", "--quiet", "-o", str(out),
                           *extra])
    wall = time.perf_counter() - start
    if done.returncode not in (0, 1):
        raise SystemExit(f"pipeweld weld failed with status {done.returncode}")
    return wall, json.loads((out / "summary.json").read_text())["timings"]


def _old_diagrams_module() -> types.ModuleType | None:
    """pipeweld/plots/diagrams.py of commit 82f5f45 as a module, or None.

    None without git, or when the old module no longer imports (issue 24 moved the
    modules it imports, e.g. ``pipeweld.config`` became a package): its row is then left
    out and said so.
    """
    try:
        source = subprocess.run(["git", "-C", str(REPO), "show", OLD_DIAGRAMS], check=True,
                                capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    module = types.ModuleType("bench_old_diagrams")
    try:
        exec(compile(source, OLD_DIAGRAMS, "exec"), module.__dict__)
    except ImportError as exc:
        print(f"bench_weld: no old-diagrams row: {OLD_DIAGRAMS} no longer imports ({exc})")
        return None
    return module


def _timed(func, *args) -> tuple[float, object]:
    start = time.perf_counter()
    value = func(*args)
    return time.perf_counter() - start, value


def _diagram_rows() -> list[tuple[str, float]]:
    """Seconds to render every diagram of the paper's weld, old code and new, one run each."""
    from pipeweld.config.loading import load_config
    from pipeweld.plots.diagrams import diagram_tasks, render_diagrams
    from pipeweld.plots.figure_pool import FigurePool
    from pipeweld.plots.rendering import figure_bytes, new_figure
    from pipeweld.weld.weld_job import run_weld

    cfg = load_config(None, {"verify.enabled": False})
    result = run_weld(cfg)
    traj, structure = result.trajectory, result.structure
    figure_bytes(new_figure((1.0, 1.0)), "png")  # matplotlib imported for both
    rows = []
    old = _old_diagrams_module()
    if old is not None:
        rows.append(("old diagrams (82f5f45), this process",
                     _timed(old.render_diagrams, traj, cfg, "png", structure)[0]))
    rows.append(("new diagrams, this process",
                 _timed(render_diagrams, traj, cfg, "png", structure)[0]))
    tasks = diagram_tasks(traj, cfg, structure)

    def pooled(pool: FigurePool) -> dict[str, bytes]:
        pool.submit_all(tasks)
        return pool.results()

    for workers in (1, 2):
        start = time.perf_counter()
        with FigurePool("png", workers=workers) as pool:
            pooled(pool)
            rows.append((f"new diagrams, {workers} worker(s), cold (with start)",
                         time.perf_counter() - start))
            rows.append((f"new diagrams, {workers} worker(s), warm", _timed(pooled, pool)[0]))
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3, help="timed runs of the issue-5 pipeline")
    parser.add_argument("--no-full", action="store_true", help="skip the full `pipeweld weld`")
    parser.add_argument("--no-diagrams", action="store_true", help="skip the diagram timings")
    parser.add_argument("--full-runs", type=int, default=1,
                        help="runs of the full `pipeweld weld` (the median is printed)")
    parser.add_argument("--no-procedure", action="store_true",
                        help="skip the example procedure's full weld (about 1 min)")
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="bench_weld.") as tmp:
        out = Path(tmp) / "paper"
        first, _ = _issue5_run(out)
        runs = [_issue5_run(out) for _ in range(max(args.runs, 1))]
        diagrams = [] if args.no_diagrams else _diagram_rows()
        fulls = [] if args.no_full else [_full_cli_run(Path(tmp) / f"full{i}")
                                         for i in range(max(args.full_runs, 1))]
        # The largest process of those runs (the job or its figure worker) [KiB on Linux].
        peak_rss_mib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0
        procedure = None
        if fulls and not args.no_procedure:
            procedure = _full_cli_run(Path(tmp) / "procedure", PROCEDURE)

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
    planner = median.get(PLANNER_STAGE, 0.0)
    print(f"planner share: {planner:.3f} s = {planner / issue5:.1%} of the issue-5 outputs")
    if diagrams:
        base = diagrams[0][1] if diagrams[0][0].startswith("old") else None
        print()
        print(f"{'diagrams of the paper weld (10 figures, png)':44s} {'time [s]':>9s} "
              f"{'old / this':>10s}")
        for name, seconds in diagrams:
            ratio = f"{base / seconds:10.2f}" if base is not None else f"{'n/a':>10s}"
            print(f"{name:44s} {seconds:9.3f} {ratio}")
        if base is None:
            print(f"(old diagrams: `git show {OLD_DIAGRAMS}` failed; no baseline)")
    if fulls:
        wall = statistics.median(w for w, _ in fulls)
        stages = sorted(fulls)[(len(fulls) - 1) // 2][1]  # the median run's own stages
        print()
        print(f"{'measure':44s} {'time [s]':>9s} {'target [s]':>10s} {'ratio':>7s}")
        print(f"{'full pipeweld weld (subprocess, all outputs)':44s} {wall:9.3f} "
              f"{FULL_TARGET_S:10.1f} {wall / FULL_TARGET_S:7.3f}")
        if len(fulls) > 1:
            print(f"  median of {len(fulls)} runs: " + ", ".join(f"{w:.2f}" for w, _ in fulls)
                  + f" s; peak RSS of a process {peak_rss_mib:.0f} MiB")
        d = stages.get("diagrams", float("nan"))
        print(f"{'  its diagrams stage (wait for the pool)':44s} {d:9.3f} "
              f"{DIAGRAMS_TARGET_S:10.1f} {d / DIAGRAMS_TARGET_S:7.3f}")
        for name in ("plan weld path", "structural check", "verification", "animation"):
            print(f"{'  its ' + name:44s} {stages.get(name, float('nan')):9.3f}")
    if fulls and procedure is not None:
        single, (multi, stages) = statistics.median(w for w, _ in fulls), procedure
        print()
        print(f"{'measure':44s} {'time [s]':>9s} {'/ single':>10s} {'target':>7s}")
        print(f"{'example procedure weld (10 arcs, subprocess)':44s} {multi:9.3f} "
              f"{multi / single:10.3f} {PROCEDURE_TARGET:7.1f}")
        for name in ("plan passes", "3-D collision check", "verification", "animation"):
            print(f"{'  its ' + name:44s} {stages.get(name, float('nan')):9.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
