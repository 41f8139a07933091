"""Tests of pipeweld.worker_pool: the same bytes as in this process, errors surface as the same
exception, no worker outlives the pool."""

from __future__ import annotations

import multiprocessing
import os

import numpy as np
import pytest

from pipeweld.exceptions import ConfigError
from pipeweld.plots.diagrams import JointSeries, clearance_figure, joint_figure, render_task
from pipeweld.worker_pool import WorkerPool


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
    with WorkerPool("png", workers=2) as pool:
        pool.submit_all(tasks)
        pids = [p.pid for p in pool._executor._processes.values()]
        got = pool.results()
    assert len(pids) == 2
    assert not multiprocessing.active_children()
    assert not any(_alive(pid) for pid in pids)
    expected = {f"{name}.png": render_task(task, "png") for name, task in tasks.items()}
    assert got == dict(sorted(expected.items()))
    with WorkerPool("png", workers=0) as pool:  # in process: the same again
        pool.submit_all(tasks)
        assert pool.results() == got


@pytest.mark.slow
def test_a_failing_worker_raises_the_same_error_and_leaves_no_process(paper_cfg):
    with pytest.raises(ConfigError) as info:
        with WorkerPool("png", workers=1) as pool:
            pool.submit_all(_tasks(paper_cfg))
            pool.submit("bad", (failing_figure, (-1.0,)))
            pids = [p.pid for p in pool._executor._processes.values()]
            pool.results()
    err = info.value
    assert (err.field, err.value, err.expected) == ("weld.ramp_time", -1.0, "a positive number")
    assert str(err) == str(ConfigError("weld.ramp_time", -1.0, "a positive number"))
    assert any("worker process" in note for note in err.__notes__)
    assert not multiprocessing.active_children()
    assert not any(_alive(pid) for pid in pids)


@pytest.mark.slow
def test_an_error_in_the_job_cancels_the_queue_and_joins_the_workers(paper_cfg):
    with pytest.raises(RuntimeError, match="planner failed"):
        with WorkerPool("png", workers=1) as pool:
            pool.submit_all(_tasks(paper_cfg))
            pids = [p.pid for p in pool._executor._processes.values()]
            raise RuntimeError("planner failed")
    assert not multiprocessing.active_children()
    assert not any(_alive(pid) for pid in pids)


@pytest.mark.slow
def test_a_killed_worker_falls_back_to_this_process_with_the_same_bytes(paper_cfg):
    tasks = _tasks(paper_cfg)
    with WorkerPool("png", workers=1) as pool:
        pool.submit("dies", (dying_in_a_worker, tasks["joint_q4"][1]))
        pool.submit_all(tasks)
        got = pool.results()
    assert not multiprocessing.active_children()
    assert got["dies.png"] == got["joint_q4.png"] == render_task(tasks["joint_q4"], "png")
    assert got["clearance.png"] == render_task(tasks["clearance"], "png")


def test_a_bad_format_fails_before_any_process_starts():
    with pytest.raises(ConfigError, match="--format"):
        WorkerPool("jpeg")
    assert not multiprocessing.active_children()


def _square_and_pid(x: float):
    """A call for the pool: its value, and the process that computed it."""
    return x * x, os.getpid()


def _refusing_call(value: float):
    raise ConfigError("verify.dt", value, "a positive number")


def _dying_call(x: float):
    """Kills its worker process; in the main process, returns x + 1."""
    if multiprocessing.parent_process() is not None:
        os._exit(3)
    return x + 1.0


@pytest.mark.slow
def test_calls_run_in_workers_and_give_their_values():
    with WorkerPool("png", workers=2) as pool:
        pool.call("a", _square_and_pid, 3.0)
        pool.call("b", _square_and_pid, -0.5)
        (a, pid_a), (b, pid_b) = pool.value("b"), pool.value("a")
    assert (a, b) == (0.25, 9.0)
    assert os.getpid() not in (pid_a, pid_b)
    assert not multiprocessing.active_children()


def test_without_workers_a_call_runs_here_when_its_value_is_asked_for():
    calls = []
    with WorkerPool("png", workers=0) as pool:
        pool.call("late", lambda x: calls.append(x) or 2 * x, 21)
        assert calls == []  # not yet: the job times the stage at value()
        assert pool.value("late") == 42 and calls == [21]
        with pytest.raises(KeyError):
            pool.value("never queued")


@pytest.mark.slow
def test_a_failing_call_raises_its_error_in_the_parent():
    with WorkerPool("png", workers=1) as pool:
        pool.call("bad", _refusing_call, -0.01)
        with pytest.raises(ConfigError) as info:
            pool.value("bad")
    err = info.value
    assert (err.field, err.value, err.expected) == ("verify.dt", -0.01, "a positive number")
    assert any("worker process" in note for note in err.__notes__)
    assert not multiprocessing.active_children()


@pytest.mark.slow
def test_a_killed_worker_runs_the_call_here_instead():
    with WorkerPool("png", workers=1) as pool:
        pool.call("dies", _dying_call, 1.5)
        assert pool.value("dies") == 2.5
    assert not multiprocessing.active_children()
