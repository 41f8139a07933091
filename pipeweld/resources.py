"""Where the packaged data lives: the robot description and the catalogues.

The ROS-style description package ``robot_description/`` (``urdf/``,
``config/``, ``package.xml``) sits at the top of the repository, so that
``xacro robot_description/urdf/pipeweld.urdf.xacro`` works from a checkout
without pipeweld. The wheel carries the same folder as the resource package
``pipeweld.robot_description`` (see ``[tool.setuptools.package-dir]`` in
pyproject.toml); an editable install maps that name onto the top-level folder.
The code finds it through :mod:`importlib.resources`, never through a path
relative to the source tree.

xacro needs real files (it resolves ``xacro:include`` against the file
system), so pipeweld does not run from a zipped install.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from pipeweld.exceptions import ModelError

#: The resource package that holds ``robot_description/``.
DESCRIPTION_PACKAGE = "pipeweld.robot_description"


def description_dir() -> Path:
    """The folder of the robot description package (``urdf/``, ``config/``, ``package.xml``).

    Raises:
        ModelError: when the installed package has no description (a broken install).
    """
    try:
        root = Path(str(files(DESCRIPTION_PACKAGE)))
    except (ModuleNotFoundError, TypeError) as exc:
        raise ModelError(f"the robot description is not installed ({exc})") from None
    if not (root / "urdf").is_dir():
        raise ModelError(f"the robot description at {root} has no urdf/ folder")
    return root


def urdf_dir() -> Path:
    """The folder of the xacro templates, ``robot_description/urdf``."""
    return description_dir() / "urdf"


def paper_config_path() -> Path:
    """The paper's configuration, ``robot_description/config/paper.yaml``."""
    return description_dir() / "config" / "paper.yaml"
