"""Benchmark of ``pipeweld design``: the time per round of the sizing loop, and the whole job.

Target (issue 14): ``pipeweld design`` for the paper's pipe <= 30 s on 2 cores.

Baseline, measured in this same run: one weld round without the sizing, i.e. what
every round must do anyway (build the robot model, plan the least-torque path, time it
and compute its dynamics). A round's ratio to it shows what the sizing adds (the
actuator and profile selections); the whole job's ratio shows how many rounds' worth
of work the loop costs. Then the same for a small pipe (D = 0.2 m at 0.7 m, the paper's
link ratios at 0.1439) whose design works, and its ``--scale-lengths`` search.

``--optimize`` (issue 25) adds: candidates per second of ``design --optimize``'s
evaluation with 1 and 2 LocalCluster workers (the same batch of small-pipe candidates on
warm clusters; target 2 workers >= 1.8x), and the search on the paper's pipe
(``--trials`` candidates, 2 workers): the time to its best (or nearest) candidate, what it
found and its binding constraint.

Issues 25 and 28 add one candidate's full evaluation (``evaluate_candidate``: the screen and
the whole sizing loop, as a Dask worker runs it) on one core, the median over the first
``--candidates`` small-pipe candidates of the batch above (after one warm-up candidate),
against the targets 1 s (issue 25) and 0.5 s (issue 28), and the median round of those loops.

Run: ``.venv/bin/python benchmarks/bench_design.py [--no-small] [--optimize [--trials N]]
[--candidates N] [--candidate-only]``.
"""

from __future__ import annotations

import argparse
import statistics
import time

TARGET_S = 30.0  # issue 14: pipeweld design for the paper's pipe on 2 cores [s]
SMALL = {"pipe.diameter": 0.2, "pipe.distance": 0.7}
SMALL_SCALE = 0.1439


def _baseline_round(cfg) -> float:
    """Model, plan, time law and dynamics of one round, without the sizing [s]."""
    from pipeweld.motion.time_law import time_law_from_config
    from pipeweld.motion.trajectory import joint_trajectory, weld_trajectory
    from pipeweld.planning.planner import plan_weld_path
    from pipeweld.robot.model import load_model

    start = time.perf_counter()
    robot = load_model(cfg)
    path = plan_weld_path(cfg)
    law = time_law_from_config(cfg)
    joints = joint_trajectory(path.joint_path, law, law.sample_times(cfg.weld.dt))
    weld_trajectory(joints, robot.model, cfg)
    return time.perf_counter() - start


def _design_rows(label: str, cfg, baseline: float) -> list[tuple[str, float, str]]:
    from pipeweld.design.design_job import run_design

    start = time.perf_counter()
    result = run_design(cfg)
    total = time.perf_counter() - start
    rows = []
    for r in result.summary["rounds"]:
        what = "checked" if r["checked"] else ("ok" if r["ok"] else "fails")
        rows.append((f"{label}: round {r['index']} ({what})", r["seconds"], ""))
    verdict = "works" if result.feasible else "no design: " + result.summary["binding"][
        "constraint"]
    rows.append((f"{label}: whole design job, {len(result.summary['rounds'])} rounds "
                 f"({verdict})", total, ""))
    return [(name, sec, f"{sec / baseline:6.2f}x") for name, sec, _ in rows]


SCALING_TARGET = 1.8  # issue 25: 2 workers' candidates per second over 1 worker's
CANDIDATE_TARGET_S = 1.0  # issue 25: one candidate's full evaluation, median [s]
CANDIDATE_TARGET_28_S = 0.5  # issue 28: a design candidate on one core [s]


def _small_tasks(n: int):
    from pipeweld.config.loading import load_config
    from pipeweld.design.candidate import CandidateTask
    from pipeweld.design.search_space import Variables

    cfg = load_config(None, SMALL)
    base = [SMALL_SCALE * v for v in cfg.robot.link_lengths]
    return [CandidateTask(i, cfg, Variables(0.65 + 0.02 * i, tuple(
        v * (1.0 + 0.05 * (i % 3)) for v in base))) for i in range(n)]


def _candidates_per_second(workers: int, n: int) -> float:
    """Candidates per second of a warm LocalCluster of ``workers`` on ``n`` candidates."""
    from contextlib import ExitStack

    from pipeweld.design.candidate import evaluate_candidate
    from pipeweld.parallel.dask_client import dask_client, map_in_order

    with ExitStack() as stack:
        client = dask_client(stack, None, workers)
        map_in_order(client, evaluate_candidate, _small_tasks(workers), "warm")
        start = time.perf_counter()
        map_in_order(client, evaluate_candidate, _small_tasks(n), "bench")
        return n / (time.perf_counter() - start)


def _round_stages(cfg) -> list[tuple[str, float]]:
    """The stages of one design round (``evaluate_round``'s calls, in its order) [s]."""
    from pipeweld.design.evaluation import evaluate_round
    from pipeweld.motion.loaded_motion import LoadedMotion
    from pipeweld.motion.time_law import time_law_from_config
    from pipeweld.motion.trajectory import joint_trajectory, weld_trajectory
    from pipeweld.planning.planner import plan_weld_path
    from pipeweld.robot.model import load_model
    from pipeweld.sizing.actuator_selection import select_actuators
    from pipeweld.sizing.profile_selection import select_profiles

    out, mark = [], time.perf_counter()

    def lap(name: str) -> None:
        nonlocal mark
        now = time.perf_counter()
        out.append((name, now - mark))
        mark = now

    robot = load_model(cfg)
    lap("robot model (URDF by xacro, Pinocchio)")
    path = plan_weld_path(cfg)
    lap("planner")
    law = time_law_from_config(cfg)
    joints = joint_trajectory(path.joint_path, law, law.sample_times(cfg.weld.dt))
    loaded = LoadedMotion.of_weld(weld_trajectory(joints, robot.model, cfg))
    lap("time law and dynamics")
    select_actuators(loaded, cfg, robot.model, cfg.design.objective)
    lap("actuator sizing")
    select_profiles(loaded, cfg, cfg.design.objective)
    lap("profile sizing")
    evaluate_round(cfg)
    lap("the whole round (evaluate_round)")
    return out


def _candidate_rows(n: int) -> None:
    """One candidate's evaluation in this process (one core), median of ``n``; its rounds."""
    from pipeweld.design.candidate import evaluate_candidate

    tasks = _small_tasks(n + 1)
    evaluate_candidate(tasks[0])  # warm-up: imports, catalogues, numba caches
    seconds, cpu, rounds, lines = [], [], [], []
    for task in tasks[1:]:
        start, start_cpu = time.perf_counter(), time.process_time()
        r = evaluate_candidate(task)
        seconds.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
        done = [] if r.outcome is None else r.outcome.rounds
        rounds += [x.seconds for x in done]
        lines.append(f"  candidate {task.number}: {seconds[-1]:.2f} s ({cpu[-1]:.2f} s CPU), "
                     f"{len(done)} rounds, {r.verdict}, moving mass {r.moving_mass}")
    med = statistics.median(seconds)
    print(f"\none candidate's evaluation, median of {n} (D 0.2 m pipe, 1 core): {med:.2f} s "
          f"wall, {statistics.median(cpu):.2f} s CPU; "
          f"{med / CANDIDATE_TARGET_S:.1f}x the {CANDIDATE_TARGET_S:g} s target (issue 25), "
          f"{med / CANDIDATE_TARGET_28_S:.1f}x the {CANDIDATE_TARGET_28_S:g} s target (issue 28)")
    print(f"one design round, median of {len(rounds)}: {statistics.median(rounds):.2f} s")
    print("\n".join(lines))
    if r.outcome is not None and r.outcome.rounds:
        print(f"the stages of candidate {task.number}'s last round:")
        for name, sec in _round_stages(r.outcome.final.cfg):
            print(f"  {name:40s} {sec:6.2f} s")


def _optimize_rows(trials: int) -> None:
    from pipeweld.config.loading import load_config
    from pipeweld.design.optimize_job import run_optimize

    one, two = _candidates_per_second(1, 4), _candidates_per_second(2, 4)
    print(f"\ncandidates per second, D 0.2 m pipe: 1 worker {one:.3f}, 2 workers {two:.3f}: "
          f"{two / one:.2f}x (target {SCALING_TARGET}x: "
          f"{'met' if two / one >= SCALING_TARGET else 'NOT met'})")
    start = time.perf_counter()
    result = run_optimize(load_config(None, {"design.trials": trials}), workers=2)
    wall = time.perf_counter() - start
    o = result.summary["optimization"]
    found = "best" if o["best"] is not None else "nearest"
    values = ", ".join(f"{k} {v:.3f}" for k, v in o["variables"].items())
    print(f"paper pipe, {trials} candidates on 2 workers: {wall:.1f} s; {o['screened_out']} "
          f"screened out, {o['planned']} planned, {o['feasible']} working; {found}: trial "
          f"{o['nearest']} ({values} m), moving mass {o['moving_mass']} kg; "
          f"binding: {o['binding'] or 'none'}; weld check: {o['weld_check']}")


def main() -> None:
    """Print the table."""
    from pipeweld.config.loading import load_config
    from pipeweld.design.length_scale import scaled_config

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-small", action="store_true", help="only the paper's pipe")
    parser.add_argument("--optimize", action="store_true", help="also design --optimize")
    parser.add_argument("--trials", type=int, default=24, help="--optimize's paper search")
    parser.add_argument("--candidates", type=int, default=3,
                        help="candidates of the one-candidate median")
    parser.add_argument("--candidate-only", action="store_true",
                        help="only the one-candidate median")
    args = parser.parse_args()
    if args.candidate_only:
        _candidate_rows(args.candidates)
        return
    paper = load_config(None)
    _baseline_round(paper)  # warm-up: imports, caches
    baseline = statistics.median(_baseline_round(paper) for _ in range(3))
    rows = [("baseline: one round without the sizing (median of 3)", baseline, "  1.00x")]
    rows += _design_rows("paper pipe", paper, baseline)
    paper_total = rows[-1][1]
    if not args.no_small:
        small = scaled_config(load_config(None, SMALL), SMALL_SCALE)
        rows += _design_rows("D 0.2 m pipe", small, baseline)
        search = load_config(None, {**SMALL, "design.scale_lengths": True})
        rows += _design_rows("D 0.2 m pipe, --scale-lengths", search, baseline)[-1:]
    width = max(len(r[0]) for r in rows)
    print(f"{'stage':{width}s}  {'seconds':>8s}  {'/ baseline':>10s}")
    for name, sec, ratio in rows:
        print(f"{name:{width}s}  {sec:8.2f}  {ratio:>10s}")
    met = "met" if paper_total <= TARGET_S else "NOT met"
    print(f"\npaper pipe design: {paper_total:.1f} s against the {TARGET_S:.0f} s target: {met}")
    _candidate_rows(args.candidates)
    if args.optimize:
        _optimize_rows(args.trials)


if __name__ == "__main__":
    main()
