"""Tests of plots.figure_pool: the same bytes as in this process, errors surface as the same
exception, no worker outlives the pool."""

from __future__ import annotations

import multiprocessing
import os

import numpy as np
import pytest

from pipeweld.exceptions import ConfigError
from pipeweld.plots.diagrams import JointSeries, clearance_figure, joint_figure, render_task
from pipeweld.plots.figure_pool import FigurePool


def failing_figure(value: float):
    """A figure maker that refuses its input (module level: a worker imports it)."""
    raise ConfigError("weld.ramp_time", value, "a positive number")


def dying_in_a_worker(series):
    """Kills its worker process; in the main process, draws the joint figure."""
    if multiprocessing.parent_process() is not None:
        os._exit(3)
    return joint_figure(series)


def _tasks(paper_cfg):
    t = np.linspace(0.0, 50.0, 501)
    s = np.sin(t / 5.0)
    series = JointSeries(4, t, s, 0.1 * s, 0.01 * s, 1e-3 * s, 2.0 + s, 30.0 * s, 2.0)
    return {
        "joint_q4": (joint_figure, (series,)),
        "clearance": (clearance_figure, (_Plain(phi=t / 8.0, clearance=0.2 + 0.05 * s), paper_cfg)),
    }


class _Plain:
    """A picklable attribute bag (SimpleNamespace pickles too; this names the fields)."""

    def __init__(self, **kw):
        self.__dict__.update(kw)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


@pytest.mark.slow
def test_workers_give_the_same_bytes_as_this_process_and_exit(paper_cfg):
    tasks = _tasks(paper_cfg)
    with FigurePool("png", workers=2) as pool:
        pool.submit_all(tasks)
        processes = list(pool._executor._processes.values())
        pids = [p.pid for p in processes]
        got = pool.results()
    assert len(pids) == 2
    assert not multiprocessing.active_children()
    assert not any(_alive(pid) for pid in pids)
    # Their fast exit (_exit_at_once, no interpreter teardown) keeps a clean status.
    assert [p.exitcode for p in processes] == [0, 0]
    expected = {f"{name}.png": render_task(task, "png") for name, task in tasks.items()}
    assert got == dict(sorted(expected.items()))
    with FigurePool("png", workers=0) as pool:  # in process: the same again
        pool.submit_all(tasks)
        assert pool.results() == got


@pytest.mark.slow
def test_a_failing_worker_raises_the_same_error_and_leaves_no_process(paper_cfg):
    with pytest.raises(ConfigError) as info:
        with FigurePool("png", workers=1) as pool:
            pool.submit_all(_tasks(paper_cfg))
            pool.submit("bad", (failing_figure, (-1.0,)))
            pids = [p.pid for p in pool._executor._processes.values()]
            pool.results()
    err = info.value
    assert (err.field, err.value, err.expected) == ("weld.ramp_time", -1.0, "a positive number")
    assert str(err) == str(ConfigError("weld.ramp_time", -1.0, "a positive number"))
    assert any("figure worker" in note for note in err.__notes__)
    assert not multiprocessing.active_children()
    assert not any(_alive(pid) for pid in pids)


@pytest.mark.slow
def test_an_error_in_the_job_cancels_the_queue_and_joins_the_workers(paper_cfg):
    with pytest.raises(RuntimeError, match="planner failed"):
        with FigurePool("png", workers=1) as pool:
            pool.submit_all(_tasks(paper_cfg))
            pids = [p.pid for p in pool._executor._processes.values()]
            raise RuntimeError("planner failed")
    assert not multiprocessing.active_children()
    assert not any(_alive(pid) for pid in pids)


@pytest.mark.slow
def test_a_killed_worker_falls_back_to_this_process_with_the_same_bytes(paper_cfg):
    tasks = _tasks(paper_cfg)
    with FigurePool("png", workers=1) as pool:
        pool.submit("dies", (dying_in_a_worker, tasks["joint_q4"][1]))
        pool.submit_all(tasks)
        got = pool.results()
    assert not multiprocessing.active_children()
    assert got["dies.png"] == got["joint_q4.png"] == render_task(tasks["joint_q4"], "png")
    assert got["clearance.png"] == render_task(tasks["clearance"], "png")


def test_a_bad_format_fails_before_any_process_starts():
    with pytest.raises(ConfigError, match="--format"):
        FigurePool("jpeg")
    assert not multiprocessing.active_children()
