"""Worker processes for the weld job: figures and long stages, while the job goes on.

:class:`WorkerPool` is a context manager around a ``ProcessPoolExecutor`` started with
the ``spawn`` method (safe with the threads of the progress display, and on every
platform). On entry it starts its workers, which import matplotlib (and the modules
named in ``preload``) while the parent process plans the weld. Two kinds of work:

- figures: :meth:`WorkerPool.submit` queues a figure task (``(make, args)``, see
  :func:`pipeweld.plots.diagrams.diagram_tasks`) and :meth:`WorkerPool.results` waits
  for the file contents, sorted by name;
- calls: :meth:`WorkerPool.call` queues ``func(*args)`` (a stage of the job: the robot
  model, the verification) and :meth:`WorkerPool.value` waits for its value.

The queue is first in, first out: the job queues its longest call before the figures.
Failures: an exception raised in a worker is raised again in the parent as the same
type with the same message and attributes (pipeweld's errors do not unpickle by
themselves), with the worker's traceback as a note. On exit the pool always shuts down
and joins its workers (queued work is cancelled when the block raised), so no process
outlives the job. Nothing here writes files.

With ``workers=0`` everything runs in this process instead (a figure when submitted, a
call when its value is asked for), and so does the remaining work when the pool breaks
(a worker killed, or a ``spawn`` that cannot re-import the caller's ``__main__``
because a script lacks its ``if __name__ == "__main__":`` guard): the job then gives
the results, or raises the error, of the code without a pool.
"""

from __future__ import annotations

import importlib
import traceback
from collections.abc import Callable, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from types import TracebackType
from typing import Any

from pipeweld.plots.diagrams import FigureTask, check_format, render_task

#: Worker processes of the weld job's pool. The project targets 2 cores: the job's own
#: process (planner, sizing, animation) keeps one busy; two workers share the other
#: with it, one running the verification while the other renders figures, then both
#: rendering (measured, benchmarks/bench_weld.py).
DEFAULT_WORKERS = 2


@dataclass(frozen=True)
class _Failure:
    """An exception of a worker in a form that always unpickles (class, args, attributes)."""

    cls: type[BaseException]
    args: tuple[Any, ...]
    state: dict[str, Any]
    trace: str

    def rebuild(self) -> BaseException:
        """The exception again: same class, message (args) and attributes."""
        exc = self.cls.__new__(self.cls)
        exc.args = self.args
        exc.__dict__.update(self.state)
        exc.add_note(f"raised in a worker process of the weld job:\n{self.trace.rstrip()}")
        return exc


def _call_portably(func: Callable[..., Any], args: tuple[Any, ...]) -> Any:
    """Worker side of :meth:`WorkerPool.call`: the value, or the exception as a _Failure."""
    try:
        return func(*args)
    except Exception as exc:  # every error goes back to the parent, rebuilt there
        return _Failure(type(exc), exc.args, dict(vars(exc)), traceback.format_exc())


def _warm_up(preload: tuple[str, ...]) -> None:
    """Import matplotlib, load the font and import ``preload`` in a fresh worker."""
    from pipeweld.plots.rendering import figure_bytes, new_figure

    fig = new_figure((1.0, 1.0))
    fig.text(0.5, 0.5, "pipeweld")
    figure_bytes(fig, "png")
    for module in preload:
        importlib.import_module(module)


def _unwrap(result: Any) -> Any:
    if isinstance(result, _Failure):
        raise result.rebuild()
    return result


class WorkerPool:
    """Figures and calls run by ``workers`` spawned processes (0: in this process).

    Args:
        fmt: file format of every figure (``png``, ``pdf``, ``svg``).
        workers: number of worker processes; 0 runs everything in the calling process.
        preload: modules each worker imports on start (those of the calls to come).

    Raises:
        ConfigError: on an unknown format (before any process starts).
    """

    def __init__(self, fmt: str, workers: int = DEFAULT_WORKERS,
                 preload: Sequence[str] = ()) -> None:
        check_format(fmt)
        self.fmt = fmt
        self.workers = max(int(workers), 0)
        self.preload = tuple(preload)
        self._executor: ProcessPoolExecutor | None = None
        self._futures: dict[str, Future[Any]] = {}
        self._tasks: dict[str, FigureTask] = {}
        self._done: dict[str, bytes] = {}
        self._calls: dict[str, tuple[Callable[..., Any], tuple[Any, ...]]] = {}
        self._call_futures: dict[str, Future[Any]] = {}

    def __enter__(self) -> WorkerPool:
        if self.workers > 0:
            import multiprocessing

            self._executor = ProcessPoolExecutor(
                max_workers=self.workers, mp_context=multiprocessing.get_context("spawn")
            )
            for _ in range(self.workers):  # each submit starts one more worker
                self._executor.submit(_warm_up, self.preload)
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=kind is not None)
            self._executor = None

    def _submit(self, func: Callable[..., Any], args: tuple[Any, ...]) -> Future[Any] | None:
        """Queue ``func(*args)`` in a worker; None without workers or with a broken pool."""
        if self._executor is None:
            return None
        try:
            return self._executor.submit(_call_portably, func, args)
        except BrokenProcessPool:  # run here when the value is asked for
            return None

    def call(self, name: str, func: Callable[..., Any], *args: Any) -> None:
        """Queue ``func(*args)`` as ``name`` (a module-level function, picklable arguments)."""
        self._calls[name] = (func, args)
        future = self._submit(func, args)
        if future is not None:
            self._call_futures[name] = future

    def value(self, name: str) -> Any:
        """Wait for the call ``name`` and return its value (run here without workers).

        Raises:
            KeyError: when no call ``name`` was queued.
            Exception: the call's own exception.
        """
        func, args = self._calls[name]
        future = self._call_futures.get(name)
        if future is not None:
            try:
                return _unwrap(future.result())
            except BrokenProcessPool:
                pass
        return func(*args)

    def submit(self, name: str, task: FigureTask) -> None:
        """Queue the figure ``name`` (its file is ``<name>.<fmt>``)."""
        if self._executor is None:
            self._done[name] = render_task(task, self.fmt)
            return
        self._tasks[name] = task
        future = self._submit(render_task, (task, self.fmt))
        if future is not None:
            self._futures[name] = future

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
