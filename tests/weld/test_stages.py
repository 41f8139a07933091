"""The stage runner (pipeweld.weld.stages): its progress lines, timings and quiet mode."""

from __future__ import annotations

import pytest

from pipeweld.weld.stages import Stages, quiet_stages


def test_a_stage_prints_its_name_then_its_time_and_records_it(capsys):
    stages = Stages()
    assert stages.stage("add", lambda a, b=0: a + b, 2, b=3) == 5
    out = capsys.readouterr().out
    assert out.startswith("[pipeweld] add ... ") and out.endswith(" s\n")
    assert out == f"[pipeweld] add ... {stages.timings['add']:.2f} s\n"
    stages.say("[pipeweld] done")
    assert capsys.readouterr().out == "[pipeweld] done\n"


def test_stages_are_timed_in_the_order_they_ran(capsys):
    stages = Stages()
    for name in ("b", "a", "c"):
        stages.stage(name, lambda: None)
    assert list(stages.timings) == ["b", "a", "c"]
    assert all(v >= 0.0 for v in stages.timings.values())


def test_a_failing_stage_says_failed_records_nothing_and_raises(capsys):
    stages = Stages()

    def fail() -> None:
        raise ValueError("bad")

    with pytest.raises(ValueError, match="bad"):
        stages.stage("boom", fail)
    assert capsys.readouterr().out == "[pipeweld] boom ... failed\n"
    assert stages.timings == {}


def test_quiet_prints_nothing_but_still_times(capsys):
    quiet = quiet_stages(None)
    assert quiet.quiet
    assert quiet.stage("one", lambda: 1) == 1 and quiet.long_stage("two", lambda: 2) == 2
    quiet.say("not shown")
    with pytest.raises(ValueError):
        quiet.stage("three", lambda: int("x"))
    assert capsys.readouterr().out == ""
    assert list(quiet.timings) == ["one", "two"]
    loud = Stages()
    assert quiet_stages(loud) is loud


def test_long_stage_shows_progress_then_its_time(capsys):
    import time

    progress = Stages()
    assert progress.long_stage("nap", lambda x: time.sleep(0.3) or x, 7, every=0.05) == 7
    line = capsys.readouterr().out
    assert line.startswith("[pipeweld] nap ...") and line.endswith(" s\n")
    beats = line.removeprefix("[pipeweld] nap ...").rsplit(" ", 2)[0]
    assert len(beats) >= 3 and set(beats) == {"."}  # heartbeats, then " 0.30 s"
    assert "nap" in progress.timings and progress.timings["nap"] >= 0.3
    quiet = Stages(quiet=True)
    assert quiet.long_stage("nap", lambda: 1, every=0.01) == 1
    assert capsys.readouterr().out == ""
