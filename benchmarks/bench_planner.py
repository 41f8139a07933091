"""Benchmark of the weld-path planner (issues 4, 13, 28): this planner against an old one.

Times ``plan_weld_path`` on the paper's weld (d = 3.0 m) and on an infeasible
configuration (the refusal), for this checkout and for the planner at commit
``BASELINE`` (main before issue 28's compiled search; ``--baseline eb9b44c`` is the
clearance planner before issue 13), extracted with ``git archive`` into a
temporary folder and run in a subprocess, in the same run, on the same machine. Prints
the median and best wall times, CPU times, the ratio new / old, the targets (plan
<= 0.5 s, issue 28; refusal <= 1.0 s, issue 13), and the peak |tau2| of both paths
(Pinocchio's gravity torques of the planned q). The machine may be shared: the load
average is printed; CPU time is less sensitive to the other processes than wall time.

Run: ``.venv/bin/python benchmarks/bench_planner.py [--repeats R] [--baseline COMMIT]``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

#: The planner before issue 28 (main at the start of that work); eb9b44c: before issue 13.
BASELINE = "d2540c9"
PLAN_TARGET_S = 0.5  # [s] issue 28: plan_weld_path of the paper's weld, median (13: 1.0 s)
REFUSE_TARGET_S = 1.0  # [s] issue 13: an infeasible configuration refused
#: An infeasible configuration that passes the up-front geometry checks: joints allowed to
#: turn at most 0.5 rad per rad of seam cannot follow it (only the search can tell).
INFEASIBLE = {"planner.max_joint_rate": 0.5}

_PROBE = r"""
import json, sys, time, warnings
warnings.simplefilter("ignore")
from pipeweld.config.loading import load_config
from pipeweld.exceptions import InfeasiblePath
from pipeweld.planning.planner import plan_weld_path
repeats, infeasible = int(sys.argv[1]), json.loads(sys.argv[2])
cfg = load_config()
plan_weld_path(cfg)  # warm-up: imports, caches
wall, cpu = [], []
for _ in range(repeats):
    w, c = time.perf_counter(), time.process_time()
    path = plan_weld_path(cfg)
    wall.append(time.perf_counter() - w); cpu.append(time.process_time() - c)
refuse, refuse_cpu, reason = [], [], ""
bad = cfg.replace(**infeasible)
for _ in range(repeats):
    w, c = time.perf_counter(), time.process_time()
    try:
        plan_weld_path(bad)
        reason = "planned (not refused)"
    except InfeasiblePath as exc:
        reason = exc.reason
    refuse.append(time.perf_counter() - w); refuse_cpu.append(time.process_time() - c)
from pipeweld.dynamics.rigid_body import gravity_torques
from pipeweld.robot.model import load_model
tau = gravity_torques(load_model(cfg), path.q)
print(json.dumps({"wall": wall, "cpu": cpu, "refuse": refuse, "refuse_cpu": refuse_cpu,
                  "reason": reason, "peak_tau2": float(abs(tau[:, 1]).max()),
                  "peak_tau3": float(abs(tau[:, 2]).max()),
                  "min_clearance": float(path.clearance.min())}))
"""


def _run(pythonpath: Path | None, repeats: int) -> dict:
    env = dict(os.environ, OMP_NUM_THREADS="1")
    if pythonpath is not None:
        env["PYTHONPATH"] = str(pythonpath)
    out = subprocess.run(
        [sys.executable, "-c", _PROBE, str(repeats), json.dumps(INFEASIBLE)],
        check=True, capture_output=True, text=True, env=env, cwd=pythonpath or None,
    )  # fmt: skip
    return json.loads(out.stdout.strip().splitlines()[-1])


def _baseline_tree(commit: str, into: Path) -> Path:
    """The package at ``commit``, with its robot_description inside, as an importable tree."""
    repo = Path(__file__).resolve().parents[1]
    archive = into / "baseline.tar"
    with archive.open("wb") as f:
        subprocess.run(
            ["git", "-C", str(repo), "archive", commit, "pipeweld", "robot_description"],
            check=True, stdout=f,
        )  # fmt: skip
    with tarfile.open(archive) as tar:
        tar.extractall(into / "tree", filter="data")
    tree = into / "tree"
    shutil.copytree(tree / "robot_description", tree / "pipeweld" / "robot_description")
    return tree


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="timed repeats (median, best)")
    parser.add_argument("--baseline", default=BASELINE, help="commit of the old planner")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        old = _run(_baseline_tree(args.baseline, Path(tmp)), args.repeats)
    new = _run(None, args.repeats)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"paper plan (d = 3.0 m), {args.repeats} repeats each, this checkout vs "
          f"{args.baseline} in the same run; load average {load:.2f} on {os.cpu_count()} CPUs")
    header = f"{'quantity':36s} {'new':>9s} {'old':>9s} {'new/old':>8s} {'target':>7s}"
    print(header)
    print("-" * len(header))

    def row(name: str, a: float, b: float, target: float | None = None) -> None:
        t = f"{target:7.2f}" if target is not None else f"{'':7s}"
        print(f"{name:36s} {a:9.3f} {b:9.3f} {a / b:8.2f} {t}")

    for key, name, target in (
        ("wall", "plan median wall [s]", PLAN_TARGET_S),
        ("cpu", "plan median CPU [s]", None),
        ("refuse", "refusal median wall [s]", REFUSE_TARGET_S),
        ("refuse_cpu", "refusal median CPU [s]", None),
    ):
        row(name, statistics.median(new[key]), statistics.median(old[key]), target)
    row("plan best wall [s]", min(new["wall"]), min(old["wall"]))
    row("peak |tau2| [N m]", new["peak_tau2"], old["peak_tau2"])
    row("peak |tau3| [N m]", new["peak_tau3"], old["peak_tau3"])
    # (new: surface distance; old: centre-line distance, 15 mm more for the same pose)
    row("min clearance links 2..5 [m]", new["min_clearance"], old["min_clearance"])
    print(f"refusal of {INFEASIBLE}: new: {new['reason']}; old: {old['reason']}")
    med, refuse = statistics.median(new["wall"]), statistics.median(new["refuse"])
    plan_ok = "meets" if med <= PLAN_TARGET_S else "MISSES"
    refuse_ok = "meets" if refuse <= REFUSE_TARGET_S else "MISSES"
    print(f"verdict: plan {plan_ok} the {PLAN_TARGET_S:g} s target, refusal {refuse_ok} the "
          f"{REFUSE_TARGET_S:g} s target")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
