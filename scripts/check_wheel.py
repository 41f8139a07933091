"""Check that a built pipeweld wheel (and sdist) hold what an installed pipeweld needs.

Usage: ``python scripts/check_wheel.py DIST_DIR`` where DIST_DIR holds the
``pipeweld-*.whl`` (and optionally the ``pipeweld-*.tar.gz``) that
``python -m build`` wrote. Prints a summary of the wheel and exits 0, or prints
one line per missing or unexpected file and exits 1.

What is checked, against the checkout this script sits in:
- every xacro template of ``robot_description/urdf``, ``config/paper.yaml``, the
  example ``config/pipe_5g_multipass.yaml`` and
  ``package.xml`` under ``pipeweld/robot_description/``;
- every catalogue ``pipeweld/data/*.yaml``, ``pipeweld/py.typed`` and
  ``pipeweld/__main__.py``;
- ``LICENSE`` in the ``.dist-info`` and ``License-Expression: BSD-3-Clause``
  in its METADATA; the ``pipeweld`` console script;
- nothing outside ``pipeweld/`` and the ``.dist-info`` (no ``tests/``, no
  top-level ``robot_description``);
- the sdist, when present, carries LICENSE, CITATION.cff, the robot description,
  the tests and constraints/lowest.txt.
"""

from __future__ import annotations

import sys
import tarfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def expected_wheel_files() -> list[str]:
    """The data files the wheel must hold, read off the checkout."""
    description = ROOT / "robot_description"
    files = [f"pipeweld/robot_description/urdf/{p.name}"
             for p in sorted((description / "urdf").glob("*.xacro"))]
    files += ["pipeweld/robot_description/config/paper.yaml",
              "pipeweld/robot_description/config/pipe_5g_multipass.yaml",
              "pipeweld/robot_description/config/profiles.yaml",
              "pipeweld/robot_description/package.xml",
              "pipeweld/robot_description/__init__.py"]
    catalogues = sorted((ROOT / "pipeweld" / "data").glob("*.yaml"))
    files += [f"pipeweld/data/{p.name}" for p in catalogues]
    files += ["pipeweld/py.typed", "pipeweld/__init__.py", "pipeweld/__main__.py"]
    return files


def check_wheel(wheel: Path) -> list[str]:
    """Return one message per problem found in ``wheel`` (empty when it is complete)."""
    with zipfile.ZipFile(wheel) as zf:
        names = zf.namelist()
        tops = {n.split("/")[0] for n in names}
        dist_info = sorted(t for t in tops if t.endswith(".dist-info"))
        if len(dist_info) != 1:
            return [f"{wheel.name}: expected one .dist-info folder, found {dist_info}"]
        info = dist_info[0]
        metadata = zf.read(f"{info}/METADATA").decode()
        entry_points = zf.read(f"{info}/entry_points.txt").decode()
    problems = [f"missing {f}" for f in expected_wheel_files() if f not in names]
    if f"{info}/licenses/LICENSE" not in names:
        problems.append(f"missing {info}/licenses/LICENSE")
    if "License-Expression: BSD-3-Clause" not in metadata.splitlines():
        problems.append("METADATA has no 'License-Expression: BSD-3-Clause'")
    if "pipeweld = pipeweld.cli:run" not in entry_points:
        problems.append("entry_points.txt has no 'pipeweld = pipeweld.cli:run' console script")
    problems += [f"unexpected top-level entry {t!r} (only pipeweld/ and {info}/ belong)"
                 for t in sorted(tops - {"pipeweld", info})]
    problems += [f"unexpected test file {n}" for n in names
                 if "/tests/" in f"/{n}" or Path(n).name.startswith("test_")]
    return problems


def check_sdist(sdist: Path) -> list[str]:
    """Return one message per file missing from ``sdist``."""
    with tarfile.open(sdist) as tf:
        names = {n.split("/", 1)[1] for n in tf.getnames() if "/" in n}
    wanted = ["LICENSE", "CITATION.cff", "pyproject.toml", "README.md",
              "constraints/lowest.txt", "robot_description/config/paper.yaml",
              "robot_description/config/pipe_5g_multipass.yaml",
              "robot_description/config/profiles.yaml",
              "robot_description/package.xml", "tests/conftest.py"]
    wanted += [f"robot_description/urdf/{p.name}"
               for p in sorted((ROOT / "robot_description" / "urdf").glob("*.xacro"))]
    return [f"{sdist.name}: missing {w}" for w in wanted if w not in names]


def summary(wheel: Path) -> str:
    """A short listing of the wheel: file count per top folder, and every non-Python file."""
    with zipfile.ZipFile(wheel) as zf:
        infos = zf.infolist()
    counts: dict[str, int] = {}
    for i in infos:
        top = "/".join(i.filename.split("/")[:2]) if i.filename.startswith("pipeweld/") else \
            i.filename.split("/")[0]
        if top.endswith(".py"):
            top = "pipeweld/*.py"
        counts[top] = counts.get(top, 0) + 1
    lines = [f"{wheel.name}: {len(infos)} files, {sum(i.file_size for i in infos)} bytes unpacked"]
    lines += [f"  {n:4d}  {top}" for top, n in sorted(counts.items())]
    lines += [f"  data: {i.filename}" for i in infos
              if not i.filename.endswith(".py") and ".dist-info/" not in i.filename]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    """Check the wheel (and sdist) in ``argv[0]``; return 0 when complete, 1 otherwise."""
    if len(argv) != 1:
        print(__doc__.splitlines()[2], file=sys.stderr)
        return 2
    dist = Path(argv[0])
    wheels = sorted(dist.glob("pipeweld-*.whl"))
    if len(wheels) != 1:
        print(f"check_wheel: expected one pipeweld wheel in {dist}, found {wheels}",
              file=sys.stderr)
        return 1
    problems = check_wheel(wheels[0])
    for sdist in sorted(dist.glob("pipeweld-*.tar.gz")):
        problems += check_sdist(sdist)
    print(summary(wheels[0]))
    for p in problems:
        print(f"check_wheel: {p}", file=sys.stderr)
    if not problems:
        print("check_wheel: the wheel holds the robot description, the catalogues, py.typed "
              "and LICENSE, and nothing outside pipeweld/")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
