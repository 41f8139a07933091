"""The sweep through --scheduler: a real `dask scheduler` and two `dask worker` processes."""

from __future__ import annotations

import operator
import socket
import subprocess
import sys
import time

import pyarrow.parquet as pq
import pytest

from pipeweld.cli import main
from pipeweld.exceptions import ConfigError
from pipeweld.sweep.execution import run_on_dask
from pipeweld.sweep.runner import PointTask
from pipeweld.sweep.table import TABLE_PARQUET
from tests.sweep.support import write_spec

pytestmark = pytest.mark.slow
START_TIMEOUT = 90.0  # [s] for the scheduler and its workers to come up
STOP_TIMEOUT = 10.0  # [s] for all of them to stop on SIGTERM before they are killed


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_for_workers(address: str, count: int) -> None:
    from distributed import Client

    deadline = time.monotonic() + START_TIMEOUT
    while True:
        try:
            with Client(address, timeout=10) as client:
                client.wait_for_workers(count, timeout=max(1.0, deadline - time.monotonic()))
                return
        except OSError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.5)


@pytest.fixture(scope="module")
def scheduler(tmp_path_factory):
    """`dask scheduler` and two `dask worker` on 127.0.0.1 (free ports), stopped at the end."""
    logs = tmp_path_factory.mktemp("dask")
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    dask = [sys.executable, "-m", "dask"]
    commands = [[*dask, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                 "--no-dashboard"]]
    commands += [[*dask, "worker", address, "--host", "127.0.0.1", "--nthreads", "1",
                  "--no-nanny", "--no-dashboard", "--name", f"w{i}"] for i in range(2)]
    procs: list[subprocess.Popen] = []
    try:
        for i, command in enumerate(commands):
            log = open(logs / f"{i}.log", "wb")  # noqa: SIM115 (closed with the process)
            procs.append(subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT,
                                          stdin=subprocess.DEVNULL))
            log.close()
        _wait_for_workers(address, 2)
        yield address
    finally:
        # All at once, so that their graceful shutdowns overlap; a straggler is killed.
        for proc in reversed(procs):
            proc.terminate()
        deadline = time.monotonic() + STOP_TIMEOUT
        for proc in procs:
            try:
                proc.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()


def test_sweep_through_an_existing_scheduler(scheduler, tmp_path, capsys):
    spec = write_spec(tmp_path, {"pipe.diameter": [0.8], "pipe.distance": [0.3, 3.0, 0.4]})
    out = tmp_path / "out"
    assert main(["sweep", str(spec), "-o", str(out), "--scheduler", scheduler]) == 0
    captured = capsys.readouterr()
    assert "[pipeweld] sweep: 3 points (3 run, 0 resumed), 1 feasible, 0 failed" in captured.out
    assert "3/3 points, 1 feasible, 0 failed" in captured.err  # the progress bar
    rows = pq.read_table(out / TABLE_PARQUET).to_pylist()
    assert [(r["index"], r["feasible"], r["reason"]) for r in rows] == [
        (0, False, "planner"), (1, True, ""), (2, False, "planner")]
    assert "computed on 2 workers" in (out / "atlas.md").read_text()


def test_a_task_dask_cannot_run_is_an_error_row(scheduler):
    class Unpicklable:
        """Unpickling this raises ZeroDivisionError: Dask fails the task before it runs."""

        def __reduce__(self):
            return (operator.truediv, (1, 0))

    task = PointTask(0, "d", {}, {"pipe": Unpicklable()}, "x")
    rows = []
    run_on_dask([task], lambda row, urdf: rows.append((row, urdf)), scheduler=scheduler)
    (row, urdf), = rows
    assert (row["index"], row["feasible"], row["reason"], urdf) == (0, False, "error", None)
    assert row["error"] == row["reason_text"] and "Error" in row["error"]
    assert "\n" not in row["error"] and row["seconds"] is None


def test_unreachable_scheduler_is_one_line(monkeypatch):
    monkeypatch.setattr("pipeweld.sweep.execution.CONNECT_TIMEOUT", 2.0)
    with pytest.raises(ConfigError, match="--scheduler"):
        run_on_dask([], lambda row, urdf: None, scheduler=f"tcp://127.0.0.1:{_free_port()}")
