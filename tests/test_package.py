"""The package's public face: a curated, sorted __all__ and one version."""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pipeweld


def test_all_is_sorted_and_every_name_exists():
    assert pipeweld.__all__ == sorted(pipeweld.__all__)
    for name in pipeweld.__all__:
        assert hasattr(pipeweld, name), name
    # Every public name is the object its defining module holds.
    for name in pipeweld.__all__:
        obj = getattr(pipeweld, name)
        module = getattr(obj, "__module__", None)
        if module is not None and module.startswith("pipeweld."):
            assert getattr(importlib.import_module(module), name) is obj, name
    # No public name shadows a submodule (`import pipeweld.simulation as s` is the package).
    for name in pipeweld.__all__:
        assert importlib.util.find_spec(f"pipeweld.{name}") is None, name


def test_one_version():
    assert importlib.metadata.version("pipeweld") == pipeweld.__version__


def test_import_does_not_load_the_heavy_libraries():
    code = ("import sys, pipeweld, pipeweld.cli; "
            "print(sorted(m for m in ('pinocchio', 'matplotlib', 'meshcat', 'xacro', 'scipy', "
            "'dask', 'distributed', 'pyarrow') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_public_names_load_on_first_use_and_a_worker_imports_only_its_stage():
    # `import pipeweld` loads no stage; the figure workers of the weld job import the
    # plots (not the planner, the job or the animation) and nothing else.
    code = ("import sys, pipeweld; before = sorted(m for m in sys.modules "
            "if m.startswith('pipeweld.')); import pipeweld.plots.figure_pool; "
            "print(before, sorted(m for m in ('pipeweld.weld.weld_job', "
            "'pipeweld.planning.planner', "
            "'pipeweld.animation.html_page', 'pipeweld.simulation.simulator') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[] []"
    assert dir(pipeweld) == sorted(pipeweld.__all__)
    from pipeweld.weld.weld_job import run_weld

    assert pipeweld.run_weld is run_weld
    try:
        pipeweld.no_such_name  # noqa: B018
    except AttributeError as exc:
        assert "no_such_name" in str(exc)
    else:
        raise AssertionError("pipeweld.no_such_name did not raise AttributeError")


def test_no_import_cycles_between_modules():
    """No module imports itself through others, at the top or inside a function.

    The layer contract (``lint-imports``) forbids imports up the layers; this
    also rules out circles inside one layer.
    """
    import grimp

    graph = grimp.build_graph("pipeweld")
    modules = sorted(m for m in graph.modules if m != "pipeweld")

    def imported_by(m: str) -> list[str]:
        return sorted(x for x in graph.find_modules_directly_imported_by(m)
                      if x != "pipeweld" and not m.startswith(x + "."))

    state: dict[str, int] = {}  # 1 on the stack, 2 done
    cycles: list[list[str]] = []

    def visit(m: str, stack: list[str]) -> None:
        state[m] = 1
        for n in imported_by(m):
            if state.get(n) == 1:
                cycles.append(stack[stack.index(n):] + [n])
            elif n not in state:
                visit(n, [*stack, n])
        state[m] = 2

    for m in modules:
        if m not in state:
            visit(m, [m])
    assert cycles == []


def test_python_m_pipeweld_is_the_pipeweld_command(tmp_path):
    """``python -m pipeweld`` runs pipeweld.cli.main, from any folder, with its exit status.

    Through :func:`pipeweld.cli.run`, which ends the process at once: what the command
    printed into a pipe arrives (flushed) and the exit handlers run.
    """
    env = {**os.environ, "COLUMNS": "100"}

    def run(*cmd: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path, env=env,
                              timeout=120)

    version = run(sys.executable, "-m", "pipeweld", "--version")
    assert (version.returncode, version.stdout) == (0, f"pipeweld {pipeweld.__version__}\n")
    helped = run(sys.executable, "-m", "pipeweld", "--help")
    assert helped.returncode == 0 and helped.stderr == ""
    assert helped.stdout.startswith("usage: pipeweld ")
    for command in ("urdf", "plan", "weld", "animate", "sweep"):
        assert command in helped.stdout
    # The same text as the console script that pip installs (the entry point).
    script = run(str(Path(sys.executable).parent / "pipeweld"), "--help")
    assert script.stdout == helped.stdout
    # Bad input: exit status 2 and one line, through run().
    bad = run(sys.executable, "-m", "pipeweld", "urdf", "--set", "robot.density=0",
              "-o", str(tmp_path / "x.urdf"))
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1
    assert list(tmp_path.iterdir()) == []
    # A command that works: its file, its last line (stdout is a pipe, block-buffered), a
    # thread pool's task that ends after main() (joined, as at an interpreter's exit) and
    # an exit handler's line, then status 0.
    robot = tmp_path / "robot.urdf"
    code = f"""
import atexit, os, sys, time
from concurrent.futures import ThreadPoolExecutor
from pipeweld.cli import run

def late_task():
    while not os.path.exists({str(robot)!r}):  # written just before main() returns
        time.sleep(0.01)
    time.sleep(0.3)
    print("task done")

atexit.register(print, "exit handler ran")
ThreadPoolExecutor(1).submit(late_task)
sys.argv = ["pipeweld", "urdf", "-o", {str(robot)!r}]
run()
"""
    ok = run(sys.executable, "-c", code)
    assert ok.returncode == 0, ok.stderr
    assert ok.stdout.endswith(f"wrote {robot}\ntask done\nexit handler ran\n"), ok.stdout
    assert robot.read_text(encoding="utf-8").startswith("<?xml")


def test_lower_bounds_are_the_lowest_constraints():
    """Each runtime dependency's lower bound is its pin in constraints/lowest.txt, which CI runs."""
    import re
    import tomllib

    root = Path(__file__).resolve().parent.parent
    project = tomllib.loads((root / "pyproject.toml").read_text())["project"]
    bounds = {}
    for requirement in project["dependencies"]:
        name, lowest = re.fullmatch(r"([A-Za-z0-9_.-]+)>=([0-9][0-9.]*)", requirement).groups()
        bounds[name.lower()] = lowest
    pins = {}
    for line in (root / "constraints" / "lowest.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            name, version = line.split("==")
            pins[name.strip().lower()] = version.strip()
    assert bounds == pins
    # The reference arms (about 400 MB) and the test tools stay out of the runtime.
    for heavy in ("example-robot-data", "yourdfpy", "playwright", "mujoco", "pybullet"):
        assert heavy not in bounds
        assert any(r.startswith(heavy) for r in project["optional-dependencies"]["test"])


def test_every_subpackage_lists_its_modules_sorted():
    """Each subpackage's __all__ is the sorted list of its modules (no re-exports)."""
    import importlib
    import pkgutil

    for sub in pkgutil.iter_modules(pipeweld.__path__):
        if not sub.ispkg or sub.name == "robot_description":
            continue
        pkg = importlib.import_module(f"pipeweld.{sub.name}")
        modules = sorted(m.name for m in pkgutil.iter_modules(pkg.__path__))
        assert list(pkg.__all__) == modules, sub.name
