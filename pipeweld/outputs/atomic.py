"""Atomic file and folder writers: a reader never sees a half-written output.

A file is written to a temporary sibling and renamed over the target. A whole
output folder is built in a temporary sibling folder and swapped in at the end,
so a failed job leaves the previous folder (or none) in place; its location is
checked first by :mod:`pipeweld.outputs.location`. The texts written come from
:mod:`pipeweld.outputs.text_formats`.

What a user may find after a run killed by ``kill -9`` or a power cut (no code runs
then, so nothing can clean up): hidden siblings of the output folder ``DIR`` named
``.DIR.<random>.tmp``, a half-built folder (the run died while writing; ``DIR`` is
the previous folder, untouched), or ``.DIR.<random>.old``, whose ``previous/`` is the
previous folder (the run died in the microseconds between moving it aside and
renaming the new one in). pipeweld never reads them: the names start with a dot and
end in ``.tmp``/``.old``, never a name pipeweld writes. They may be deleted. On any
other failure, Ctrl-C included (and SIGTERM, which the CLI raises like Ctrl-C), they are
removed and ``DIR`` is as it was.
"""

from __future__ import annotations

import contextlib
import errno
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

from pipeweld.exceptions import OutputPathError
from pipeweld.outputs.location import check_output_dir, temp_prefix


def _umask_mode(base: int) -> int:
    """Return ``base`` (0o666 for files, 0o777 for folders) less the process umask."""
    mask = os.umask(0)
    os.umask(mask)
    return base & ~mask


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file + rename).

    Only the folder is checked (it must exist); callers check the location up front
    with :func:`pipeweld.outputs.location.check_output_file`.

    Raises:
        OutputPathError: when the folder is missing, ``path`` is a folder, or writing fails.
    """
    path = Path(path)
    if not str(path) or path.is_dir():
        raise OutputPathError(path, "is a folder, expected a file name")
    if not path.parent.is_dir():
        raise OutputPathError(path, f"folder {str(path.parent)!r} does not exist")
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(prefix=temp_prefix(path.name), suffix=".tmp", dir=path.parent)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(tmp, _umask_mode(0o666))  # mkstemp makes 0600; outputs are for everyone
        os.replace(tmp, path)
    except BaseException as exc:
        if tmp is not None:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(tmp)
        if isinstance(exc, OSError) and not isinstance(exc, OutputPathError):
            raise OutputPathError(path, f"writing failed ({exc.strerror})") from exc
        raise
    return path


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Write UTF-8 ``text`` to ``path`` atomically."""
    return atomic_write_bytes(path, text.encode("utf-8"))


@contextlib.contextmanager
def atomic_output_dir(final_dir: str | Path, option: str | None = None) -> Iterator[Path]:
    """Build an output folder in a temporary sibling, then swap it in on success.

    The location is checked first (:func:`check_output_dir`; its parent must exist).
    On any exception, Ctrl-C included, the temporary folder is removed and
    ``final_dir`` is left as it was. Concurrent runs into one folder leave one run's
    complete folder (the last to finish).

    Args:
        final_dir: the output folder.
        option: the option that named it, for the error (e.g. ``-o``).

    Yields:
        The temporary folder to write into.

    Raises:
        OutputPathError: when the location is refused, or writing or swapping fails
            (an OSError in the body becomes one, with its reason).
    """
    final_dir = check_output_dir(final_dir, option)
    prefix = temp_prefix(final_dir.name)
    try:
        tmp = Path(tempfile.mkdtemp(prefix=prefix, suffix=".tmp", dir=final_dir.parent))
    except OSError as exc:
        reason = f"cannot create a folder ({exc.strerror})"
        raise OutputPathError(final_dir, reason, option) from None
    try:
        os.chmod(tmp, _umask_mode(0o777))  # mkdtemp makes 0700
        yield tmp
        _swap_in(tmp, final_dir, prefix)
    except BaseException as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        if isinstance(exc, OSError) and not isinstance(exc, OutputPathError):
            raise OutputPathError(final_dir, f"writing failed ({exc.strerror})", option) from exc
        raise


#: Times a swap is retried while concurrent runs keep swapping their folders in.
_SWAP_ATTEMPTS = 20


def _swap_in(tmp: Path, final_dir: Path, prefix: str) -> None:
    """Rename ``tmp`` to ``final_dir``, moving a previous folder aside and then removing it.

    A previous folder goes to ``.<name>.<random>.old/previous``; if the swap fails
    (Ctrl-C included) it is moved back.
    """
    olds: list[Path] = []
    try:
        for _ in range(_SWAP_ATTEMPTS):
            if os.path.lexists(final_dir):
                olds.append(Path(tempfile.mkdtemp(prefix=prefix, suffix=".old",
                                                  dir=final_dir.parent)))
                with contextlib.suppress(FileNotFoundError):  # a concurrent run moved it
                    os.replace(final_dir, olds[-1] / "previous")
            try:
                os.replace(tmp, final_dir)
                break
            except OSError as exc:  # a concurrent run swapped its folder in meanwhile
                if exc.errno not in (errno.ENOTEMPTY, errno.EEXIST):
                    raise
        else:
            raise OutputPathError(final_dir, "other runs kept replacing it; try again")
    except BaseException:
        previous = [old / "previous" for old in olds if (old / "previous").exists()]
        if previous and not os.path.lexists(final_dir):
            os.replace(previous[-1], final_dir)
        for old in olds:
            shutil.rmtree(old, ignore_errors=True)
        raise
    for old in olds:
        shutil.rmtree(old, ignore_errors=True)
