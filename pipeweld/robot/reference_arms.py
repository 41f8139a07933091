"""Locate and load the reference arms shipped by example-robot-data (v6).

Version 6 of ``example-robot-data`` installs only the robot files (URDF, SRDF,
meshes) under its cmeel prefix, ``<site-packages>/cmeel.prefix/share/
example-robot-data/robots/``, and no Python loader. This module finds that
folder from the installed distribution's metadata (falling back to the cmeel
prefix of every ``sys.path`` entry), and builds kinematic/dynamic Pinocchio
models from the URDF files. Only the kinematic tree and the inertias are
parsed, never the geometry, so the ``package://`` mesh paths in those files
need not resolve.

These arms are test and benchmark references for the dynamics code: a UR5
(6 revolute joints, three axis directions) and a Panda (7 revolute joints and
a prismatic finger pair, a kinematic tree). example-robot-data (about 400 MB)
is in the ``test`` extra, not a runtime dependency: nothing here imports it,
and without it :func:`robots_dir` raises a ModelError that says
``pip install 'pipeweld[test]'``.
"""

from __future__ import annotations

import importlib.metadata
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from pipeweld.exceptions import ModelError

if TYPE_CHECKING:
    import pinocchio as pin

#: Robots folder relative to a cmeel prefix.
ROBOTS_SUBDIR = Path("share") / "example-robot-data" / "robots"

#: Short names of a few arms, relative to the robots folder.
KNOWN_ROBOTS: dict[str, str] = {
    "ur3": "ur_description/urdf/ur3_robot.urdf",
    "ur5": "ur_description/urdf/ur5_robot.urdf",
    "ur10": "ur_description/urdf/ur10_robot.urdf",
    "panda": "panda_description/urdf/panda.urdf",
    "double_pendulum": "double_pendulum_description/urdf/double_pendulum.urdf",
}


def _candidate_dirs() -> list[Path]:
    """Folders where the robots folder may be, most specific first."""
    candidates: list[Path] = []
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        dist = None
    if dist is not None:
        candidates.append(Path(str(dist.locate_file("cmeel.prefix"))) / ROBOTS_SUBDIR)
    try:  # here: cmeel is optional, and ~0.02 s more on `pipeweld --help`
        from cmeel.consts import CMEEL_PREFIX
    except ImportError:
        CMEEL_PREFIX = "cmeel.prefix"  # noqa: N806 - same name as the cmeel constant
    for entry in sys.path:
        if entry:
            candidates.append(Path(entry) / CMEEL_PREFIX / ROBOTS_SUBDIR)
    candidates.append(Path(sys.prefix) / ROBOTS_SUBDIR)
    seen: set[Path] = set()
    unique = []
    for c in candidates:
        if c not in seen:
            seen.add(c)
            unique.append(c)
    return unique


def robots_dir() -> Path:
    """Return the example-robot-data ``robots`` folder.

    Raises:
        ModelError: when example-robot-data is not installed, naming the
            folders that were searched.
    """
    candidates = _candidate_dirs()
    for c in candidates:
        if c.is_dir():
            return c
    searched = ", ".join(str(c) for c in candidates[:4])
    raise ModelError(
        f"example-robot-data robots folder not found (searched {searched}, ...); "
        "the reference arms are test data, not a runtime dependency: "
        "install them with pip install 'pipeweld[test]'"
    )


def available_robots() -> tuple[str, ...]:
    """Names of the robot description folders installed, e.g. ``ur_description``."""
    return tuple(sorted(p.name for p in robots_dir().iterdir() if p.is_dir()))


def robot_urdf_path(name: str) -> Path:
    """Return the URDF path of a known short name or of a path relative to the robots folder.

    Args:
        name: a key of :data:`KNOWN_ROBOTS` (``"ur5"``, ``"panda"``, ...) or a
            relative path such as ``"ur_description/urdf/ur5_robot.urdf"``.

    Raises:
        ModelError: when the file does not exist; the message lists the known
            names and the description folders installed.
    """
    root = robots_dir()
    path = root / KNOWN_ROBOTS.get(name, name)
    if not path.is_file():
        raise ModelError(
            f"robot {name!r}: no URDF at {path}; known names: {', '.join(KNOWN_ROBOTS)}; "
            f"installed descriptions: {', '.join(available_robots())}"
        )
    return path


def load_robot_model(name: str) -> pin.Model:
    """Build the fixed-base Pinocchio model (no geometry) of an example-robot-data arm.

    Args:
        name: as for :func:`robot_urdf_path`.

    Returns:
        ``pinocchio.Model`` with gravity -9.81 z [m/s^2].

    Raises:
        ModelError: when the file is missing or Pinocchio cannot parse it.
    """
    # Here, not at the top: pinocchio ~0.1 s more on `pipeweld --help`.
    import pinocchio as pin

    path = robot_urdf_path(name)
    try:
        return pin.buildModelFromUrdf(str(path))
    except (RuntimeError, ValueError) as exc:
        raise ModelError(f"robot {name!r}: Pinocchio cannot parse {path}: {exc}") from None
