"""The package's public face: a curated, sorted __all__ and one version."""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import subprocess
import sys

import pytest

import pipeweld


def test_all_is_sorted_and_every_name_exists():
    assert pipeweld.__all__ == sorted(pipeweld.__all__)
    for name in pipeweld.__all__:
        assert hasattr(pipeweld, name), name
    # Every lazily loaded name is the object its module defines, and each is public.
    assert set(pipeweld._LAZY) <= set(pipeweld.__all__)
    for name, module in pipeweld._LAZY.items():
        assert getattr(pipeweld, name) is getattr(importlib.import_module(module), name), name
    assert "plan_weld_path" in dir(pipeweld)
    # No public name shadows a submodule (`import pipeweld.simulate as sim` is the module).
    for name in pipeweld.__all__:
        assert importlib.util.find_spec(f"pipeweld.{name}") is None, name
    with pytest.raises(AttributeError, match="no attribute 'no_such_name'"):
        pipeweld.no_such_name  # noqa: B018


def test_one_version():
    assert importlib.metadata.version("pipeweld") == pipeweld.__version__


def test_import_does_not_load_the_heavy_libraries():
    code = ("import sys, pipeweld, pipeweld.cli; "
            "print(sorted(m for m in ('pinocchio', 'matplotlib', 'meshcat', 'xacro', 'scipy') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
