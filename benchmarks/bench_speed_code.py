"""Benchmark of the speed code (issue 24 item 4): each piece against its plain form, in one run.

The whole jobs, measured in this run: (a) the paper's weld job as ``pipeweld weld`` runs
it (:func:`pipeweld.weld.weld_job.run_weld` with the png diagrams and the animation, no
file written), (b) one sweep point (:func:`pipeweld.sweep.runner.run_point` on the
paper's config, the worker's model cache warm) and, for the export pool, which only it
uses, (c) the paper's cycle job (:func:`pipeweld.cycle.cycle_job.run_cycle` and its files).

Each piece against its plain form, timed on the very calls the job makes (recorded
while the job runs; median of ``--repeats``):

* ``op_tape + sparse_vectors``: the Newton-Euler recursion of commit 34d1dcf (tape
  replay over constant-skipping vectors, read with ``git show``) against the plain
  recursion now in :mod:`pipeweld.dynamics.newton_euler`, on the job's (q, dq, ddq);
* ``packing``: :mod:`pipeweld.animation.packing` of 34d1dcf against what
  :mod:`pipeweld.animation.html_page` now does (msgpack's C packer, the bytes of
  ``umsgpack.packb``; until issue 28, ``umsgpack.packb`` itself) on the lowered
  commands, on the animation's commands; the bytes are compared;
* ``batch placements``: :func:`pipeweld.robot.batch_placements.batch_geometry_placements`
  against Pinocchio pose by pose (the fallback in :mod:`pipeweld.robot.collision`);
* ``figure pool`` / ``export pool``: the whole job with one worker process against the
  job with ``plot_workers=0`` / ``export_workers=0`` (in process), interleaved rounds;
* in-function imports: for each library that code imports inside functions (at
  34d1dcf), what importing it costs after ``import pipeweld.cli`` in a fresh
  interpreter (what moving it to a module top would add to ``pipeweld --help``), and at
  most what a job would pay too (nothing when the job imports it anyway).

"saves" is plain minus speed, times the calls of one job; "share" is that over the
job's wall time; a piece is kept if it saves >= 5 % of the weld job or of a sweep point
(of the cycle job for the export pool; of ``pipeweld --help`` for an import). The
machine may be shared: the load average is printed (the pool rows need a quiet machine:
a worker only pays when a core is free for it).

Run: ``.venv/bin/python benchmarks/bench_speed_code.py [--repeats R] [--rounds K] [--no-imports]``.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import statistics
import subprocess
import sys
import time
import types
from collections.abc import Callable
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
SPEED_COMMIT = "34d1dcf"  # the last commit with every piece of speed code
KEEP_SHARE = 0.05  # a piece is kept if it saves this share of a job
#: Libraries imported inside functions at 34d1dcf (the heavy ones and the rest).
DEFERRED = (
    "pinocchio", "matplotlib.figure", "meshcat.geometry", "scipy.interpolate", "scipy.optimize",
    "scipy.ndimage", "scipy.sparse", "scipy.spatial", "toppra", "rosbags.rosbag2",
    "rosbags.typesys", "distributed", "pyarrow.parquet", "xacro", "umsgpack", "cmeel.consts",
    "pipeweld.design.design_job", "pipeweld.sweep.sweep_job", "pipeweld.robot.visual_geometry",
    "yaml", "importlib.resources", "importlib.metadata", "xml.etree.ElementTree", "webbrowser",
    "hashlib", "selectors", "multiprocessing",
)  # fmt: skip


def _git_module(path: str, name: str) -> types.ModuleType:
    """``path`` at :data:`SPEED_COMMIT` as a module registered as ``name``."""
    source = subprocess.run(["git", "-C", str(REPO), "show", f"{SPEED_COMMIT}:{path}"],
                            check=True, capture_output=True, text=True).stdout
    module = types.ModuleType(name)
    sys.modules[name] = module
    exec(compile(source, f"{SPEED_COMMIT}:{path}", "exec"), module.__dict__)
    return module


def _speed_module(name: str) -> types.ModuleType:
    """The module ``name`` from the package if it is still there, else from 34d1dcf."""
    if name in sys.modules:
        return sys.modules[name]
    if importlib.util.find_spec(name) is not None:
        return importlib.import_module(name)
    return _git_module(name.replace(".", "/") + ".py", name)


def _median_time(func: Callable[[], Any], repeats: int) -> float:
    func()  # warm-up
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        func()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


class _Recorder:
    """Records the calls the jobs make to the pieces (module attributes wrapped while on)."""

    def __init__(self) -> None:
        import pipeweld.animation.html_page as page
        import pipeweld.dynamics.rigid_body as rigid_body
        import pipeweld.robot.collision as collision

        self.calls: dict[str, list[Any]] = {"dynamics": [], "collision": [], "animation": []}
        self._undo: list[Callable[[], None]] = []
        self._wrap(rigid_body, "newton_euler_unchecked", "dynamics", lambda a: a[:4])
        self._wrap(collision, "check_trajectory", "collision", lambda a: (a[0], a[1]))
        self._wrap(page._RecordingWindow, "send", "animation", lambda a: (a[0], a[1]))

    def _wrap(self, owner: Any, attr: str, key: str, keep: Callable) -> None:
        real = getattr(owner, attr)

        def recorded(*args, **kwargs):
            self.calls[key].append(keep(args))
            return real(*args, **kwargs)

        setattr(owner, attr, recorded)
        self._undo.append(lambda: setattr(owner, attr, real))

    def take(self) -> dict[str, list[Any]]:
        """The calls so far; recording starts again."""
        out = self.calls
        self.calls = {k: [] for k in out}
        return out

    def close(self) -> None:
        for undo in self._undo:
            undo()


def _dynamics_pair(calls: list[Any]) -> tuple[Callable, Callable]:
    """The 34d1dcf recursion and the plain one, each over the job's calls."""
    _speed_module("pipeweld.dynamics.sparse_vectors")
    _speed_module("pipeweld.dynamics.op_tape")
    old = _git_module("pipeweld/dynamics/newton_euler.py", "bench_speed_newton_euler")
    from pipeweld.dynamics.newton_euler import newton_euler_unchecked

    def run(func: Callable) -> Callable:
        return lambda: [func(*args, world=True) for args in calls]

    return run(old.newton_euler_unchecked), run(newton_euler_unchecked)


def _packing_pair(calls: list[Any]) -> tuple[Callable, Callable, bool]:
    """34d1dcf's packer and pack_command over the animation's commands; whether bytes agree."""
    from meshcat.commands import SetAnimation

    from pipeweld.animation.html_page import pack_command

    packing = _speed_module("pipeweld.animation.packing")
    ids = calls[-1][0].ids.ids if calls else {}
    commands = [command for _, command in calls]

    def speed() -> list[bytes]:
        return [packing.pack_animation(c, ids) if isinstance(c, SetAnimation)
                else packing.packb(c.lower(), ids) for c in commands]

    def plain() -> list[bytes]:
        return [pack_command(c.lower(), ids) for c in commands]

    return speed, plain, speed() == plain()


def _placements_pair(calls: list[Any]) -> tuple[Callable, Callable, bool]:
    """Batch placements and Pinocchio pose by pose over the job's collision checks."""
    import numpy as np

    from pipeweld.robot.batch_placements import batch_geometry_placements
    from pipeweld.robot.collision import _Evaluator

    def speed() -> list[Any]:
        return [batch_geometry_placements(s.model, s.geometry, q) for s, q in calls]

    def plain() -> list[Any]:
        return [_Evaluator(s, np.ascontiguousarray(q, dtype=float)).placements()
                for s, q in calls]

    same = all(np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
               for a, b in zip(speed(), plain(), strict=True))
    return speed, plain, same


def _weld_job(workers: int) -> float:
    from pipeweld.config.loading import load_config
    from pipeweld.weld.weld_job import run_weld

    start = time.perf_counter()
    run_weld(load_config(), plot_format="png", animation=True, plot_workers=workers)
    return time.perf_counter() - start


def _cycle_job(workers: int) -> float:
    from pipeweld.config.loading import load_config
    from pipeweld.cycle.cycle_job import cycle_files, run_cycle

    start = time.perf_counter()
    cycle_files(run_cycle(load_config(), export_workers=workers))
    return time.perf_counter() - start


def _sweep_point() -> Callable[[], float]:
    from pipeweld.config.loading import load_config
    from pipeweld.sweep.points import data_digest
    from pipeweld.sweep.runner import ModelCache, PointTask, run_point

    data = load_config().replace(**{"verify.enabled": False}).to_dict()
    task, cache = PointTask(0, data_digest(data), {}, data, "paper"), ModelCache()

    def point() -> float:
        row, _ = run_point(task, cache)
        if not row["feasible"]:
            raise SystemExit(f"the benchmark's sweep point is not feasible: {row}")
        return float(row["seconds"])

    return point


def _rounds(job: Callable[[int], float], rounds: int) -> tuple[float, float]:
    """Median wall time [s] of ``job(1)`` and ``job(0)`` over interleaved rounds."""
    pooled, inline = [], []
    for _ in range(rounds):
        pooled.append(job(1))
        inline.append(job(0))
    return statistics.median(pooled), statistics.median(inline)


def _startup(code: str, repeats: int) -> float:
    """Median wall time [s] of ``python -c code`` (a fresh interpreter each time)."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _import_cost(name: str, repeats: int) -> float:
    """Median time [s] ``name`` takes to import in ``import pipeweld.cli; import name``.

    Read from ``python -X importtime`` (the cumulative time of its own line): what it adds
    to ``pipeweld --help`` now if pipeweld.cli imports it, or would add if it did.
    """
    code = f"import pipeweld.cli\nimport {name}"
    times = []
    for _ in range(repeats):
        done = subprocess.run([sys.executable, "-X", "importtime", "-c", code], check=True,
                              capture_output=True, text=True)
        cumulative = 0.0
        for line in done.stderr.splitlines():
            parts = line.split("|")
            if len(parts) == 3 and parts[2].strip() == name:
                cumulative = float(parts[1]) * 1e-6
        times.append(cumulative)
    return statistics.median(times)


def _loaded_by(code: str) -> set[str]:
    """The modules a fresh interpreter has loaded after ``code``."""
    script = f"{code}\nimport json, sys; print(json.dumps(sorted(sys.modules)))"
    done = subprocess.run([sys.executable, "-c", script], check=True, capture_output=True,
                          text=True)
    return set(json.loads(done.stdout.splitlines()[-1]))


WELD_CODE = ("from pipeweld.config.loading import load_config\n"
             "from pipeweld.weld.weld_job import run_weld\n"
             "run_weld(load_config(), plot_format='png', animation=True)")
SWEEP_CODE = ("from pipeweld.config.loading import load_config\n"
              "from pipeweld.weld.weld_job import run_weld\n"
              "import pipeweld.sweep.worker\n"
              "run_weld(load_config().replace(**{'verify.enabled': False}))")


def _import_rows(repeats: int, weld: float, point: float) -> list[tuple]:
    """Per library imported in functions at 34d1dcf: its cost on ``pipeweld --help``, the jobs.

    The last column says where it is imported now: at a module top (loaded by
    ``import pipeweld.cli``) or still inside functions.
    """
    help_code = "import sys; sys.argv = ['pipeweld', '--help']\nfrom pipeweld.cli import main\n" \
                "try:\n    main()\nexcept SystemExit:\n    pass"
    cli = _startup("import pipeweld.cli", repeats)
    helped = _startup(help_code, repeats)
    in_weld, in_point = _loaded_by(WELD_CODE), _loaded_by(SWEEP_CODE)
    at_start = _loaded_by("import pipeweld.cli")
    rows = [("import pipeweld.cli", cli, None, None, ""),
            ("pipeweld --help", helped, None, None, "")]
    for name in DEFERRED:
        extra = _import_cost(name, repeats)
        weld_extra = 0.0 if name in in_weld else extra
        point_extra = 0.0 if name in in_point else extra
        where = "top" if name in at_start else "in functions"
        rows.append((name, extra, weld_extra / weld, point_extra / point, where))
    return rows


def _piece_row(name: str, job: str, speed: float, plain: float, whole: float) -> str:
    saves = plain - speed
    ratio = plain / speed if speed > 0 else float("nan")
    return (f"{name:26s} {job:11s} {speed:9.3f} {plain:9.3f} {ratio:6.2f}x {saves:8.3f} "
            f"{saves / whole:7.1%}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="timed repeats of each piece")
    parser.add_argument("--rounds", type=int, default=2, help="rounds of each whole job")
    parser.add_argument("--no-imports", action="store_true", help="skip the import table")
    args = parser.parse_args(argv)

    recorder = _Recorder()
    _weld_job(1)  # warm-up: imports, caches
    weld_calls = recorder.take()
    weld, weld_inline = _rounds(_weld_job, args.rounds)
    point = _sweep_point()
    point()  # warm-up: the worker's model cache
    times = [point() for _ in range(max(args.rounds, 1))]
    recorder.take()
    times.append(point())  # the calls of this one point are recorded
    point_calls = recorder.take()
    point_time = statistics.median(times)
    recorder.close()
    _cycle_job(0)  # warm-up
    cycle, cycle_inline = _rounds(_cycle_job, args.rounds)

    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"bench_speed_code: paper config; load average {load:.2f} on {os.cpu_count()} CPUs; "
          f"pieces: median of {args.repeats}, jobs: median of {args.rounds} rounds")
    print(f"whole jobs: weld job {weld:.2f} s, sweep point {point_time:.2f} s, "
          f"cycle job {cycle:.2f} s")
    header = (f"{'piece':26s} {'job':11s} {'speed [s]':>9s} {'plain [s]':>9s} {'ratio':>7s} "
              f"{'saves [s]':>8s} {'share':>7s}")
    print(header)
    print("-" * len(header))
    notes = []
    for job, calls, whole in (("weld job", weld_calls, weld),
                              ("sweep point", point_calls, point_time)):
        speed, plain = _dynamics_pair(calls["dynamics"])
        print(_piece_row("op_tape + sparse_vectors", job, _median_time(speed, args.repeats),
                         _median_time(plain, args.repeats), whole))
        if calls["animation"]:
            speed, plain, same = _packing_pair(calls["animation"])
            print(_piece_row("packing", job, _median_time(speed, args.repeats),
                             _median_time(plain, args.repeats), whole))
            notes.append(f"packing and umsgpack give the same bytes: {same}")
        speed, plain, same = _placements_pair(calls["collision"])
        print(_piece_row("batch placements", job, _median_time(speed, args.repeats),
                         _median_time(plain, args.repeats), whole))
        notes.append(f"batch placements equal Pinocchio's ({job}): {same}")
    print(_piece_row("figure pool (1 worker)", "weld job", weld, weld_inline, weld))
    print(_piece_row("export pool (1 worker)", "cycle job", cycle, cycle_inline, cycle))
    print()
    for note in notes:
        print(note)
    if args.no_imports:
        return 0
    print()
    rows = _import_rows(args.repeats, weld, point_time)
    helped = rows[1][1]
    print(f"{'import':30s} {'[s]':>7s} {'of --help':>9s} {'of weld':>8s} {'of point':>8s}"
          "  imported")
    for name, seconds, of_weld, of_point, where in rows:
        if of_weld is None:
            print(f"{name:30s} {seconds:7.3f}")
            continue
        print(f"{name:30s} {seconds:7.3f} {seconds / helped:9.1%} {of_weld:8.1%} "
              f"{of_point:8.1%}  {where}")
    print(f"(kept inside functions: the libraries that cost >= {KEEP_SHARE:.0%} of "
          "`pipeweld --help`; the job columns are at most: 0 when the job imports it anyway)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
