"""Render figures in worker processes while the weld job goes on.

:class:`FigurePool` is a context manager around a ``ProcessPoolExecutor`` started
with the ``spawn`` method (safe with the threads of the progress display, and on
every platform). On entry it starts its workers, which import matplotlib while the
parent process plans the weld; :meth:`FigurePool.submit` queues a figure task
(``(make, args)``, see :func:`pipeweld.plots.diagrams.diagram_tasks`) and
:meth:`FigurePool.results` waits for the file contents, in submission order.

Failures: an exception raised by a figure maker in a worker is raised again in the
parent as the same type with the same message and attributes (pipeweld's errors do
not unpickle by themselves), with the worker's traceback as a note. On exit the
pool always shuts down and joins its workers (queued tasks are cancelled when the
block raised), so no process outlives the job. Nothing here writes files.
With ``workers=0`` every task is rendered in this process instead, and so are the
remaining ones when the pool breaks (a worker killed, or a ``spawn`` that cannot
re-import the caller's ``__main__`` because a script lacks its
``if __name__ == "__main__":`` guard): the job then gives the results, or raises
the error, of the code without a pool.
"""

from __future__ import annotations

import atexit
import multiprocessing
import os
import sys
import traceback
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from types import TracebackType

from pipeweld.plots.diagrams import FigureTask, check_format, render_task
from pipeweld.plots.rendering import figure_bytes, new_figure

#: Worker processes of the weld job's pool. The project targets 2 cores: the job's own
#: process (planner, verification, animation) keeps one busy, one worker the other; a
#: second worker only adds its ~1 s of imports (measured, benchmarks/bench_weld.py).
DEFAULT_WORKERS = 1


@dataclass(frozen=True)
class _Failure:
    """An exception of a worker in a form that always unpickles (class, args, attributes)."""

    cls: type[BaseException]
    args: tuple[object, ...]
    state: dict[str, object]
    trace: str

    def rebuild(self) -> BaseException:
        """The exception again: same class, message (args) and attributes."""
        exc = self.cls.__new__(self.cls)
        exc.args = self.args
        exc.__dict__.update(self.state)
        exc.add_note(f"raised in a figure worker process:\n{self.trace.rstrip()}")
        return exc


def _render_portably(task: FigureTask, fmt: str) -> bytes | _Failure:
    """Worker side of :meth:`FigurePool.submit`: the bytes, or the exception as a _Failure."""
    try:
        return render_task(task, fmt)
    except Exception as exc:  # every error goes back to the parent, rebuilt there
        return _Failure(type(exc), exc.args, dict(vars(exc)), traceback.format_exc())


def _warm_up() -> None:
    """Import matplotlib and load the font in a fresh worker (while the parent plans)."""
    fig = new_figure((1.0, 1.0))
    fig.text(0.5, 0.5, "pipeweld")
    figure_bytes(fig, "png")


def _exit_at_once() -> None:
    """A worker's last act: leave without tearing its interpreter down.

    Registered by :func:`_start_worker`, so it runs when the worker's main loop has
    returned (every result sent, the pool shutting down). Freeing matplotlib's modules
    and objects one by one took 0.2-0.6 s that the job waited for in ``__exit__``.
    """
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


def _start_worker() -> None:
    """Initializer of each worker process: exit at once when it is done."""
    atexit.register(_exit_at_once)


def _unwrap(result: bytes | _Failure) -> bytes:
    if isinstance(result, _Failure):
        raise result.rebuild()
    return result


class FigurePool:
    """Figures rendered by ``workers`` spawned processes (0: in this process).

    Args:
        fmt: file format of every figure (``png``, ``pdf``, ``svg``).
        workers: number of worker processes; 0 renders in the calling process.

    Raises:
        ConfigError: on an unknown format (before any process starts).
    """

    def __init__(self, fmt: str, workers: int = DEFAULT_WORKERS) -> None:
        check_format(fmt)
        self.fmt = fmt
        self.workers = max(int(workers), 0)
        self._executor: ProcessPoolExecutor | None = None
        self._futures: dict[str, Future[bytes | _Failure]] = {}
        self._tasks: dict[str, FigureTask] = {}
        self._done: dict[str, bytes] = {}

    def __enter__(self) -> FigurePool:
        if self.workers > 0:
            self._executor = ProcessPoolExecutor(
                max_workers=self.workers, mp_context=multiprocessing.get_context("spawn"),
                initializer=_start_worker,
            )
            for _ in range(self.workers):  # each submit starts one more worker
                self._executor.submit(_warm_up)
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=kind is not None)
            self._executor = None

    def submit(self, name: str, task: FigureTask) -> None:
        """Queue the figure ``name`` (its file is ``<name>.<fmt>``)."""
        if self._executor is None:
            self._done[name] = render_task(task, self.fmt)
            return
        self._tasks[name] = task
        try:
            self._futures[name] = self._executor.submit(_render_portably, task, self.fmt)
        except BrokenProcessPool:  # rendered here by results()
            pass

    def submit_all(self, tasks: dict[str, FigureTask]) -> None:
        """Queue every task of ``tasks``, in its order."""
        for name, task in tasks.items():
            self.submit(name, task)

    def results(self) -> dict[str, bytes]:
        """Wait for every figure; file contents keyed ``<name>.<fmt>``, sorted by name.

        Raises:
            Exception: the first failing figure's exception (in submission order).
        """
        done = dict(self._done)
        for name, task in self._tasks.items():
            future = self._futures.get(name)
            try:
                if future is None:
                    raise BrokenProcessPool("not submitted")
                done[name] = _unwrap(future.result())
            except BrokenProcessPool:
                done[name] = render_task(task, self.fmt)
        return {f"{name}.{self.fmt}": done[name] for name in sorted(done)}
