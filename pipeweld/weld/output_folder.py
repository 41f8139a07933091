"""Writing a job's output folder atomically, its missing parent folders made and undone.

Every job makes its folder's contents first (its :class:`~pipeweld.weld.manifest.Manifest`)
and :func:`write_output_folder` writes them: built in a temporary folder, then swapped
in, so a failed run leaves a previous folder as it was.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from pipeweld.outputs.atomic import atomic_output_dir, atomic_write_bytes
from pipeweld.outputs.location import check_output_dir, make_parents, remove_empty


def write_output_folder(
    files: Mapping[str, str | bytes], out_dir: str | Path, option: str | None = None
) -> Path:
    """Write ``files`` (relative path -> content) as the output folder, atomically.

    Its missing parent folders are created, and removed again on a failure; a previous
    ``out_dir`` is left as it was.

    Args:
        files: the folder's contents, keyed by relative path (e.g. ``plots/q.png``).
        out_dir: the output folder.
        option: the option that named ``out_dir``, for the error (e.g. ``-o``).

    Returns:
        The output folder.

    Raises:
        OutputPathError: when ``out_dir`` cannot be written
            (:func:`pipeweld.outputs.location.check_output_dir`) or writing fails.
    """
    out_dir = check_output_dir(out_dir, option, parents=True)
    made = make_parents(out_dir, option)
    try:
        with atomic_output_dir(out_dir, option) as tmp:
            for name, content in files.items():
                target = tmp / name
                target.parent.mkdir(parents=True, exist_ok=True)
                data = content if isinstance(content, bytes) else content.encode("utf-8")
                atomic_write_bytes(target, data)
    except BaseException:
        remove_empty(made)
        raise
    return out_dir
