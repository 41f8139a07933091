"""The package's public face: a curated, sorted __all__ and one version."""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import subprocess
import sys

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
            "print(sorted(m for m in ('pinocchio', 'matplotlib', 'meshcat', 'xacro', 'scipy') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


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
