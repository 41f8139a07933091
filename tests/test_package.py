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
