"""Output locations refused before any work: one OutputPathError naming the option and
the path, and nothing left behind (the probe entry included)."""

from __future__ import annotations

import errno
import os
import uuid
from pathlib import Path

import pytest

from pipeweld.exceptions import OutputPathError
from pipeweld.outputs.location import check_output_dir, check_output_file, make_parents


def _listing(*folders: Path) -> dict[Path, list[str]]:
    return {f: sorted(os.listdir(f)) for f in folders}


@pytest.fixture
def in_cwd(tmp_path, monkeypatch):
    """tmp_path/cwd as the working directory; yields it."""
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    (cwd / "a_file").write_text("x")
    monkeypatch.chdir(cwd)
    return cwd


TAG = f"pipeweld-test-{uuid.uuid4().hex[:8]}"
BAD_FOLDERS = [
    ("", "is empty"),
    (".", "is the working directory"),
    ("./", "is the working directory"),
    ("..", "holds the working directory"),
    ("../..", "holds the working directory"),
    ("/", "is the root folder"),
    (f"/sys/{TAG}", "/sys is a pseudo file system"),
    (f"/proc/{TAG}", "/proc is a pseudo file system"),
    (f"/proc/self/{TAG}", "/proc is a pseudo file system"),
    (f"/dev/{TAG}", "/dev is a pseudo file system"),
    ("n" * 300, "a name of 300 bytes is longer than the file system takes (NAME_MAX 255"),
    ("sub/" + "n" * 256, "a name of 256 bytes"),
    ("/".join(["p" * 100] * 50), "longer than the file system takes (PATH_MAX 4096"),
    ("a_file", "exists and is not a folder"),
    ("a_file/x", "'a_file' is a file, not a folder"),
    ("missing/x", "folder 'missing' does not exist"),
    ("bad\0name", "contains a NUL character"),
]


# Test ids without the random TAG: pytest-xdist's workers must collect the same names.
@pytest.mark.parametrize(
    ("path", "needle"),
    BAD_FOLDERS,
    ids=[f"{i}-{needle[:40]}" for i, (_, needle) in enumerate(BAD_FOLDERS)],
)
def test_bad_folders_are_refused_with_one_line_and_no_trace(in_cwd, path, needle):
    before = _listing(in_cwd, in_cwd.parent, Path("/dev"))
    with pytest.raises(OutputPathError) as info:
        check_output_dir(path, "-o")
    message = str(info.value)
    assert needle in message and message.startswith("-o: output path ")
    assert "\n" not in message and info.value.option == "-o" and info.value.path == path
    assert repr(path[:60])[:-1] in message  # the path (cut in the middle when long)
    assert len(message) < 400
    assert _listing(in_cwd, in_cwd.parent, Path("/dev")) == before
    assert not os.path.lexists(f"/sys/{TAG}") and not os.path.lexists(f"/proc/{TAG}")


def test_long_paths_are_shown_cut_with_their_length(in_cwd):
    path = "/".join(["p" * 100] * 50)
    with pytest.raises(OutputPathError) as info:
        check_output_dir(path, "-o", parents=True)
    assert f"'{path[:60]}...{path[-60:]}' ({len(path)} characters)" in str(info.value)


def test_a_symlink_into_proc_is_refused(in_cwd):
    os.symlink("/proc/self", in_cwd / "link")
    with pytest.raises(OutputPathError, match="/proc is a pseudo file system"):
        check_output_dir("link/out", "-o")
    with pytest.raises(OutputPathError, match="/proc is a pseudo file system"):
        check_output_file("link/x.urdf", "--workcell")


def test_files_refuse_folders_and_the_parent_must_exist(in_cwd):
    (in_cwd / "d").mkdir()
    with pytest.raises(OutputPathError, match="'d': is a folder, expected a file name"):
        check_output_file("d", "-o")
    with pytest.raises(OutputPathError, match="is empty; give a file name"):
        check_output_file("", "-o")
    with pytest.raises(OutputPathError, match="folder 'no' does not exist"):
        check_output_file("no/r.urdf", "-o")
    assert check_output_file("d/r.urdf", "-o") == Path("d/r.urdf")
    assert sorted(os.listdir(in_cwd)) == ["a_file", "d"] and os.listdir(in_cwd / "d") == []


def test_good_folders_pass_and_only_weld_may_create_parents(in_cwd, tmp_path):
    assert check_output_dir("out", "-o") == Path("out")
    assert check_output_dir(tmp_path / "elsewhere") == tmp_path / "elsewhere"
    assert check_output_dir("n" * 255) == Path("n" * 255)
    (in_cwd / "old").mkdir()
    assert check_output_dir("old") == Path("old")  # an earlier output, to be replaced
    with pytest.raises(OutputPathError, match="does not exist"):
        check_output_dir("new/deeper/out", "-o")
    assert check_output_dir("new/deeper/out", "-o", parents=True) == Path("new/deeper/out")
    shm = Path("/dev/shm")
    if shm.is_dir() and os.stat(shm).st_dev != os.stat("/dev").st_dev:  # a tmpfs of its own
        assert check_output_dir(shm / TAG) == shm / TAG and not (shm / TAG).exists()
    assert sorted(os.listdir(in_cwd)) == ["a_file", "old"]  # the probes are gone


def test_a_folder_the_file_system_refuses_is_caught_by_the_probe(in_cwd, monkeypatch):
    import pipeweld.outputs.location as loc

    asked = []

    def refuse(**kwargs):
        asked.append(kwargs)
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr(loc.tempfile, "mkdtemp", refuse)
    with pytest.raises(OutputPathError, match=r"cannot create anything in '\.' \(Read-only"):
        check_output_dir("out", "-o")
    with pytest.raises(OutputPathError, match=r"cannot create anything in 'new' \(Read-only"):
        (in_cwd / "new").mkdir()
        check_output_dir("new/deeper/out", "-o", parents=True)
    # The probe bears the name that will be created there, as a temporary sibling will.
    assert [(a["prefix"], a["suffix"]) for a in asked] == [(".out.", ".probe"),
                                                           (".deeper.", ".probe")]


def test_make_parents_returns_what_it_made(tmp_path):
    made = make_parents(tmp_path / "a" / "b" / "out")
    assert made == [tmp_path / "a", tmp_path / "a" / "b"] and made[1].is_dir()
    assert make_parents(tmp_path / "a" / "b" / "out") == []
    (tmp_path / "f").write_text("x")
    with pytest.raises(OutputPathError, match="cannot create folder"):
        make_parents(tmp_path / "f" / "g" / "out", "-o")


def test_an_existing_folder_with_foreign_files_is_not_replaced(tmp_path):
    """-o ~/Documents must never delete a user's files: refused, and left as it was."""
    import pytest

    from pipeweld.exceptions import OutputPathError
    from pipeweld.outputs.location import check_output_dir

    docs = tmp_path / "Documents"
    docs.mkdir()
    (docs / "thesis.tex").write_text("mine")
    (docs / "summary.json").write_text("{}")
    with pytest.raises(OutputPathError, match=r"-o: .*Documents.*'thesis.tex'.*new or empty"):
        check_output_dir(docs, "-o")
    assert sorted(p.name for p in docs.iterdir()) == ["summary.json", "thesis.tex"]
    (docs / "thesis.tex").unlink()
    assert check_output_dir(docs, "-o") == docs  # only pipeweld's names left: replaceable
    (tmp_path / "empty").mkdir()
    assert check_output_dir(tmp_path / "empty", "-o") == tmp_path / "empty"


def test_every_file_the_commands_write_is_a_replaceable_name(tmp_path):
    """PIPEWELD_OUTPUTS covers what weld, cycle, plan and regenerate_urdf.py write, so a
    second run into the same folder is never refused (the lists cannot drift apart)."""
    import fnmatch
    import subprocess
    import sys
    from pathlib import Path

    from pipeweld.cli import main
    from pipeweld.outputs.location import PIPEWELD_OUTPUTS

    root = Path(__file__).resolve().parents[2]
    weld, plan, urdf = tmp_path / "weld", tmp_path / "plan", tmp_path / "urdf"
    assert main(["weld", "--quiet", "--speed-mm-min", "3000", "-o", str(weld)]) == 0
    assert main(["plan", "--quiet", "-o", str(plan)]) == 0
    cycle = tmp_path / "cycle"
    assert main(["cycle", "--quiet", "--set", "weld.travel_speed=0.05", "-o", str(cycle)]) == 0
    assert main(["cycle", "--quiet", "--set", "weld.travel_speed=0.05", "--set",
                 "verify.enabled=false", "-o", str(cycle)]) == 0  # replaces its own folder
    subprocess.run([sys.executable, str(root / "scripts" / "regenerate_urdf.py"),
                    "--diameters", "1.0", "-o", str(urdf)], check=True, capture_output=True)
    written = {p.name for d in (weld, plan, urdf, cycle) for p in d.iterdir()}
    assert {"animation.html", "plots", "verification.csv", "path.csv", "poses.png",
            "ros"} <= written
    for name in written:
        assert any(fnmatch.fnmatchcase(name, pat) for pat in PIPEWELD_OUTPUTS), name
    assert main(["weld", "--quiet", "--speed-mm-min", "3000", "--no-verify", "-o", str(weld)]) == 0


@pytest.mark.parametrize("vanishes_in", ["is_dir", "scandir"])
def test_a_folder_a_concurrent_run_moves_aside_mid_check_is_not_refused(
        tmp_path, monkeypatch, vanishes_in):
    """The CI failure of stop 29: one look saw the folder, the next found it gone."""
    import pipeweld.outputs.location as where

    out = tmp_path / "job"
    out.mkdir()
    (out / "report.md").write_text("a run")
    moved = tmp_path / ".job.x.old"
    real = Path.is_dir if vanishes_in == "is_dir" else os.scandir
    calls = []

    def move_aside_then(*args):
        if not calls:
            out.rename(moved)  # the concurrent run's swap, between lexists and this look
        calls.append(args)
        return real(*args)

    if vanishes_in == "is_dir":
        monkeypatch.setattr(Path, "is_dir", move_aside_then)
    else:
        monkeypatch.setattr(where.os, "scandir", move_aside_then)
    assert check_output_dir(out) == out and calls and not out.exists()


def test_a_file_in_place_of_the_folder_is_still_refused_on_every_look(tmp_path):
    out = tmp_path / "job"
    out.write_text("not a folder")
    with pytest.raises(OutputPathError, match="exists and is not a folder"):
        check_output_dir(out)
