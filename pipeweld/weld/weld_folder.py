"""Reading a ``pipeweld weld`` output folder back: its configuration, motion and robot.

``pipeweld animate --from DIR`` plays DIR/trajectory.csv with DIR/robot.urdf and
DIR/config.yaml (when present). :func:`read_weld_folder` reads and checks them, each
error naming the file (and the option) at fault.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import os
import sys
import tempfile
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.config.loading import load_config, parse_override
from pipeweld.exceptions import ConfigError, DuplicateKeyError, ModelError
from pipeweld.outputs.text_formats import read_trajectory_csv

Array = NDArray[np.float64]


@dataclass(frozen=True)
class WeldFolder:
    """What a weld folder holds, read back.

    Attributes:
        cfg: its configuration (DIR/config.yaml, named after the folder), or the one given.
        t: (N,) sample times [s].
        q: (N, 6) joint positions (q1 [m], q2..q6 [rad]).
        urdf: DIR/robot.urdf's text, checked to be the arm; None when absent.
    """

    cfg: Config
    t: Array
    q: Array
    urdf: str | None


def read_weld_folder(
    folder: Path, sets: Sequence[str], configured: Callable[[], Config], config_given: bool
) -> WeldFolder:
    """Read the weld folder ``folder`` (``--from``).

    Args:
        folder: the folder.
        sets: the ``--set KEY=VALUE`` texts, applied to DIR/config.yaml.
        configured: makes the configuration of ``--config`` and ``--set``, used when
            ``--config`` is given or the folder holds no config.yaml.
        config_given: whether ``--config`` was given.

    Raises:
        ConfigError: naming ``--from`` when the folder holds no trajectory.csv, else the
            file and the field at fault.
    """
    csv_path, urdf_path, cfg_path = (
        folder / n for n in ("trajectory.csv", "robot.urdf", "config.yaml")
    )
    if not csv_path.is_file():
        raise ConfigError("--from", str(folder), "a `pipeweld weld` folder with trajectory.csv")
    if not config_given and cfg_path.is_file():
        cfg = folder_config(cfg_path, dict(parse_override(text) for text in sets))
        cfg = dataclasses.replace(cfg, name=folder.resolve().name)
    else:
        cfg = configured()
    t, q = read_trajectory_csv(csv_path, cfg.weld.max_samples)
    return WeldFolder(cfg, t, q, folder_urdf(urdf_path))


def folder_config(path: Path, overrides: dict[str, Any]) -> Config:
    """The configuration of a weld folder, its errors naming the file unless --set's own.

    Raises:
        ConfigError: naming ``path`` and the field, or the ``--set`` field at fault.
    """
    try:
        return load_config(path, overrides)
    except DuplicateKeyError:
        raise  # names config.yaml, the key and both lines
    except ConfigError as exc:
        given = {key.partition("[")[0] for key in overrides}
        if exc.field.startswith(path.name) or exc.field.partition("[")[0] in given:
            raise  # a YAML error (config.yaml line N) or the --set field
        if exc.field == "--config":  # the file as a whole: empty, a list, not UTF-8
            raise ConfigError(f"--from {path.parent}", path.name, exc.expected) from None
        raise ConfigError(f"{path}: {exc.field}", exc.value, exc.expected) from None


def folder_urdf(path: Path) -> str | None:
    """The robot URDF of a weld folder, checked to be the pipeweld arm; None when absent.

    urdfdom prints its parse errors on file descriptor 2, and skips an element it cannot
    parse (a mass of ``nan``) with only that message: they are caught, any of them
    refuses the file, and they become part of the one-line error.

    Raises:
        ConfigError: naming the file when it is not UTF-8, not a URDF or not the arm.
    """
    from pipeweld.robot.visual_geometry import robot_geometry

    if not path.is_file():
        return None
    expected = "the robot URDF of a `pipeweld weld` folder (or no robot.urdf)"
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, ValueError) as exc:
        raise ConfigError(str(path), str(exc)[:80], expected) from None
    failure: str | None = None
    with fd2_caught() as printed:
        try:
            robot_geometry(text)
        except (ModelError, ValueError, RuntimeError) as exc:
            failure = str(exc)
    if failure is None and "Error" in printed.getvalue():  # urdfdom skipped a bad element
        failure = "urdfdom could not parse all of it"
    if failure is not None:
        lines = [line.strip() for line in (failure + "\n" + printed.getvalue()).splitlines()]
        reason = "; ".join(line for line in lines if line and not line.startswith("at line"))
        raise ConfigError(str(path), reason[:160], expected)
    return text


@contextlib.contextmanager
def fd2_caught() -> Iterator[io.StringIO]:
    """What a C library writes to file descriptor 2 meanwhile, caught instead of shown."""
    sink = io.StringIO()
    try:
        saved = os.dup(2)
    except OSError:  # no descriptor 2: nothing to catch
        yield sink
        return
    sys.stderr.flush()
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield sink
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            sink.write(tmp.read().decode("utf-8", "replace"))
