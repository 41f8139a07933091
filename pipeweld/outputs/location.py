"""Output locations: checked before the work starts, so a run never fails at its end.

:func:`check_output_path` refuses, with one :class:`OutputPathError` naming the
option and the path, an output that could not be written: an empty path, a name the
file system does not take (a part over NAME_MAX, the whole over PATH_MAX less a
reserve for temporary names), a pseudo file system (/proc, /sys, /dev), the working
directory, ``/`` or a folder holding the working directory, a missing parent folder
(unless it will be created), and a folder in which the file system will not let us
create an entry, tested by creating and removing one (the only reliable test: root
ignores permission bits; read-only mounts and pseudo file systems refuse anyway).
"""

from __future__ import annotations

import contextlib
import errno
import fnmatch
import os
import stat
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path

from pipeweld.exceptions import OutputPathError

#: Trees of kernel state, not files: no output goes there (also refused by device, so that
#: a symlink or bind mount into them is caught). /dev is refused by device only, so that
#: the tmpfs /dev/shm stays usable.
PSEUDO_TREES = ("/proc", "/sys")
PSEUDO_DEVICES = ("/proc", "/sys", "/dev")
#: Bytes of PATH_MAX kept free beyond an output folder's path: its temporary sibling
#: (``.<name>.<random>.tmp``, 14 more) and the longest file the job writes in it.
FOLDER_RESERVE = 128
#: Bytes of PATH_MAX kept free beyond an output file's path: its temporary sibling.
FILE_RESERVE = 16

#: Most bytes of the output's name kept in a temporary sibling's name (NAME_MAX is 255).
TEMP_NAME_BYTES = 200

_Fail = Callable[[str], OutputPathError]


def temp_prefix(name: str) -> str:
    """``.<name>.`` for a temporary sibling, the name cut so that the sibling's fits NAME_MAX."""
    while len(os.fsencode(name)) > TEMP_NAME_BYTES:
        name = name[:-1]
    return f".{name}."


def _nearest_existing(path: Path, fail: _Fail) -> Path:
    """The deepest existing ancestor of ``path`` (``path`` itself included); a folder."""
    for candidate in (path, *path.parents):
        try:
            st = os.stat(candidate)
        except (FileNotFoundError, NotADirectoryError):
            continue
        except OSError as exc:  # ENAMETOOLONG on a too-long part: its parent tells the limit
            if exc.errno == errno.ENAMETOOLONG:
                continue
            raise fail(f"cannot look at {str(candidate)!r} ({exc.strerror})") from None
        if not stat.S_ISDIR(st.st_mode):
            raise fail(f"{str(candidate)!r} is a file, not a folder")
        return candidate
    raise fail("no part of it exists")  # pragma: no cover - "/" always exists


def _check_name_lengths(
    given: Path, existing: Path, target: Path, folder: bool, fail: _Fail
) -> None:
    """Each new part of ``given`` <= NAME_MAX; its absolute ``target`` + reserve < PATH_MAX."""
    try:
        name_max = os.pathconf(existing, "PC_NAME_MAX")
        path_max = os.pathconf(existing, "PC_PATH_MAX")
    except (OSError, ValueError):  # no limits reported: the POSIX values of Linux
        name_max, path_max = 255, 4096
    for part in given.relative_to(existing).parts:
        size = len(os.fsencode(part))
        if size > name_max:
            raise fail(f"a name of {size} bytes is longer than the file system takes "
                       f"(NAME_MAX {name_max} bytes)")
    size = len(os.fsencode(str(target)))
    reserve = FOLDER_RESERVE if folder else FILE_RESERVE
    if size + reserve >= path_max:
        raise fail(f"the path is {size} bytes, longer than the file system takes (PATH_MAX "
                   f"{path_max} bytes, less {reserve} kept for temporary names)")


def _check_not_pseudo(existing: Path, fail: _Fail) -> None:
    """Refuse a location in /proc, /sys or on the device of /proc, /sys or /dev."""
    real = os.path.realpath(existing)
    for tree in PSEUDO_TREES:
        if real == tree or real.startswith(tree + os.sep):
            raise fail(f"{tree} is a pseudo file system (kernel state), not a place for files")
    device = os.stat(real).st_dev
    root_device = os.stat(os.sep).st_dev
    for tree in PSEUDO_DEVICES:
        try:
            tree_device = os.stat(tree).st_dev
        except OSError:  # no such tree here
            continue
        if device == tree_device != root_device:
            raise fail(f"{tree} is a pseudo file system (kernel state), not a place for files")


def _check_not_cwd(target: Path, fail: _Fail) -> None:
    """Refuse the working directory, ``/`` and every folder that holds the working directory."""
    real = Path(os.path.realpath(target))
    cwd = Path(os.path.realpath(os.getcwd()))
    if real == Path(real.anchor):
        raise fail("is the root folder")
    if real == cwd:
        raise fail("is the working directory; give a folder name")
    if real in cwd.parents:
        raise fail("holds the working directory; give a folder name")


def _probe(folder: Path, name: str, fail: _Fail) -> None:
    """Create and remove an entry named after ``name`` in ``folder``: ask the file system.

    Permission bits and os.access do not tell (root ignores them; a read-only mount, a
    full inode table or a pseudo file system refuse anyway), nor does pathconf tell which
    characters a name may hold, so create ``.<name>.<random>.probe``, the name a temporary
    sibling will have, and remove it.
    """
    try:
        os.rmdir(tempfile.mkdtemp(prefix=temp_prefix(name), suffix=".probe", dir=folder))
    except OSError as exc:
        raise fail(f"cannot create anything in {str(folder)!r} ({exc.strerror})") from None


#: What pipeweld writes at the top of an output folder (``weld``, ``cycle``, ``plan``,
#: ``scripts/regenerate_urdf.py``). An existing folder is replaced only when it is empty
#: or holds nothing else, so that ``-o ~/Documents`` never deletes a user's files.
#: tests/outputs/test_location.py holds this list to what the commands really write.
PIPEWELD_OUTPUTS = (
    "animation.html", "config.yaml", "diagnosis.json", "diagnosis.md", "path.csv", "plots",
    "poses.png", "report.md",
    "robot.urdf", "robot_D*.urdf", "ros", "summary.json", "trajectory.csv", "verification.csv",
    "workcell.urdf", "workcell_D*.urdf",
    # pipeweld sweep (pipeweld.sweep.sweep_job)
    "atlas.md", "parts", "spec.yaml", "sweep.csv", "sweep.parquet", "urdf",
    # pipeweld design (pipeweld.design.design_job)
    "bom.csv", "bom.md", "design.json", "design.yaml", "design_report.md", "history.csv",
    "history.parquet", "pareto.csv",
    # pipeweld procedure (pipeweld.weld.procedure_job)
    "procedure.csv",
)


def _is_folder_or_gone(target: Path) -> bool:
    """Whether ``target`` is a folder or absent, seen again if it vanishes between two looks.

    A concurrent run into the same folder moves it aside and swaps its own in, so one
    look can find it present (``lexists``) and then missing (``is_dir`` False); a file
    stays a file on every look.
    """
    for _ in range(_LOOKS):
        if target.is_dir():
            return True
        if not os.path.lexists(target):
            return True
    return False


#: Looks at an output folder that concurrent runs keep moving aside and swapping in.
_LOOKS = 3


def _check_replaceable(target: Path, fail: _Fail) -> None:
    """Refuse to replace a folder that holds anything pipeweld did not write."""
    try:
        foreign = sorted(e.name for e in os.scandir(target)
                         if not any(fnmatch.fnmatchcase(e.name, p) for p in PIPEWELD_OUTPUTS))
    except FileNotFoundError:  # a concurrent run moved it aside meanwhile: nothing to keep
        return
    except OSError as exc:
        raise fail(f"cannot be read ({exc.strerror})") from None
    if foreign:
        shown = ", ".join(repr(n) for n in foreign[:3]) + (", ..." if len(foreign) > 3 else "")
        raise fail(f"exists and holds files pipeweld did not write ({shown}); it would be "
                   "replaced whole: give a new or empty folder")


def check_output_path(
    path: str | os.PathLike[str] | None,
    option: str | None = None,
    *,
    folder: bool,
    parents: bool = False,
) -> Path:
    """Check an output location before the work starts; return it as a Path.

    The location must be a non-empty path whose new parts the file system takes
    (each <= NAME_MAX, the whole < PATH_MAX less a reserve for temporary names), not on a
    pseudo file system (/proc, /sys, /dev), not the working directory, ``/`` or a folder
    holding the working directory, not an existing folder that holds anything but
    pipeweld's own outputs (:data:`PIPEWELD_OUTPUTS`), and the folder it goes in (or,
    with ``parents``, its nearest existing ancestor) must let us create an entry,
    tested by creating and removing one.

    Args:
        path: the output file or folder as given (e.g. ``-o``'s text; ``""`` is refused).
        option: the option that gave it, named in the error (e.g. ``-o``).
        folder: True for an output folder (replaced as a whole), False for a file.
        parents: whether missing parent folders will be created (else they must exist).

    Raises:
        OutputPathError: naming ``option`` and ``path``, on the first check that fails.
    """
    text = "" if path is None else os.fspath(path)
    text = text if isinstance(text, str) else os.fsdecode(text)

    def fail(reason: str) -> OutputPathError:
        return OutputPathError(text, reason, option)

    if not text:
        raise fail("is empty; give a " + ("folder" if folder else "file") + " name")
    if "\0" in text:
        raise fail("contains a NUL character")
    given = Path(os.path.normpath(text))  # as the user wrote it, for the messages
    target = Path(os.path.abspath(text))
    existing = _nearest_existing(given.parent, fail)
    _check_name_lengths(given, existing, target, folder, fail)
    _check_not_pseudo(existing, fail)
    _check_not_cwd(target, fail)
    if existing != given.parent and not parents:
        raise fail(f"folder {str(given.parent)!r} does not exist")
    if folder and os.path.lexists(target):
        if not _is_folder_or_gone(target):
            raise fail("exists and is not a folder")
        if os.path.ismount(target):
            raise fail("is a mount point, which cannot be replaced; give a folder inside it")
        _check_replaceable(target, fail)
    if not folder and target.is_dir():
        raise fail("is a folder, expected a file name")
    new_parts = given.relative_to(existing).parts  # the first is what goes in ``existing``
    _probe(existing, new_parts[0] if new_parts else given.name, fail)
    return Path(text)


def check_output_file(path: str | os.PathLike[str] | None, option: str | None = None) -> Path:
    """:func:`check_output_path` for a file whose folder exists."""
    return check_output_path(path, option, folder=False)


def check_output_dir(
    path: str | os.PathLike[str] | None, option: str | None = None, parents: bool = False
) -> Path:
    """:func:`check_output_path` for an output folder."""
    return check_output_path(path, option, folder=True, parents=parents)


def make_parents(path: Path, option: str | None = None) -> list[Path]:
    """Create the missing parent folders of ``path``; return them, outermost first.

    Raises:
        OutputPathError: when one cannot be created.
    """
    missing = [p for p in reversed(path.parents) if not p.exists()]
    for made, p in enumerate(missing):
        try:
            p.mkdir()
        except FileExistsError:
            continue
        except OSError as exc:
            remove_empty(missing[:made])
            reason = f"cannot create folder {str(p)!r} ({exc.strerror})"
            raise OutputPathError(path, reason, option) from None
    return missing


def remove_empty(folders: Sequence[Path]) -> None:
    """Remove the folders of ``folders`` that are empty, innermost first (from make_parents)."""
    for p in reversed(folders):
        with contextlib.suppress(OSError):
            p.rmdir()


