"""Write constraints/dev.txt: exact versions of the tools that judge the code.

The lock holds every package that the ``dev`` extra (linters, type checker, test runner
and its plugins, stubs, reference engines) brings in beyond the runtime dependencies,
with the version installed in this interpreter's environment. The runtime dependencies
and what they pull in are left out on purpose: they keep their tested range
(constraints/lowest.txt at the bottom, the newest releases at the top).

Run it through ``make lock``, which installs the newest ``.[dev]`` into a fresh venv
and calls this script with that venv's Python; then run ``make test`` and commit the
lock if it passes.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import tempfile
from importlib.metadata import PackageNotFoundError, distribution
from pathlib import Path

from packaging.requirements import Requirement

HEADER = """\
# The tools that judge the code, pinned to exact versions (issue 23): ruff, mypy,
# import-linter, pytest and its plugins, hypothesis, the type stubs, the reference
# engines of the test extra, and everything they pull in beyond the runtime
# dependencies. `make dev` and `make test` install `.[dev]` with `-c constraints/dev.txt`.
# The runtime dependencies are not here: they keep their tested range
# (constraints/lowest.txt at the bottom, the newest releases at the top).
#
# Refresh: `make lock` (a fresh venv with the newest `.[dev]`, then
# scripts/lock_dev_tools.py), then `make test`, and commit this file if it passes.
# Written by scripts/lock_dev_tools.py with Python {python}.
"""


def _canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _closure(roots: list[tuple[str, set[str]]]) -> dict[str, str]:
    """Installed distributions reachable from ``roots`` (name, extras): name -> version."""
    seen: dict[str, str] = {}
    todo = list(roots)
    while todo:
        name, extras = todo.pop()
        try:
            dist = distribution(name)
        except PackageNotFoundError:
            continue  # an optional dependency whose marker did not apply here
        key = _canonical(dist.metadata["Name"])
        first = key not in seen
        seen[key] = dist.version
        for text in dist.requires or []:
            req = Requirement(text)
            envs = [{"extra": e} for e in extras] or [{"extra": ""}]
            if req.marker is not None and not any(req.marker.evaluate(env) for env in envs):
                continue
            if first or req.marker is not None:
                todo.append((req.name, set(req.extras)))
    return seen


def dev_lock(project: str = "pipeweld") -> dict[str, str]:
    """Packages the dev extra adds beyond the runtime closure: canonical name -> version."""
    runtime = _closure([(project, set())])
    everything = _closure([(project, {"dev", "test"})])
    return {n: v for n, v in everything.items() if n not in runtime}


def main(argv: list[str] | None = None) -> int:
    """Write the lock file named on the command line (default constraints/dev.txt)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", nargs="?", type=Path, default=Path("constraints/dev.txt"))
    args = parser.parse_args(argv)
    lock = dev_lock()
    if not lock:
        print("lock_dev_tools: no dev packages installed (pip install -e '.[dev]' first)",
              file=sys.stderr)
        return 2
    python = ".".join(map(str, sys.version_info[:3]))
    text = HEADER.format(python=python) + "".join(f"{n}=={v}\n" for n, v in sorted(lock.items()))
    out: Path = args.output
    with tempfile.NamedTemporaryFile("w", dir=out.parent, delete=False, suffix=".tmp") as f:
        f.write(text)
    os.replace(f.name, out)
    print(f"lock_dev_tools: {len(lock)} pins -> {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
