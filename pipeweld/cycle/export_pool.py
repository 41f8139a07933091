"""The cycle's ``ros/`` files made in a worker process while the job goes on.

Writing the bag and the 250 Hz CSV of a whole cycle (about 0.17 M ticks for the paper's)
is the job's longest stage, and a function of the resampled arrays alone
(:func:`pipeweld.export.controller_export.export_files`). :class:`ExportPool` starts one
``spawn`` worker on entry (it imports rosbags while the parent plans the weld);
:meth:`ExportPool.submit` hands it the samples, :meth:`ExportPool.files` waits for the
files. The worker runs while this process simulates the cycle and builds the animation.
If the pool breaks (a worker killed, a ``spawn`` that cannot start) the files are made
here instead; an exception of the export itself is raised again here. On exit the
pool shuts down and joins its worker.
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from types import TracebackType

from pipeweld.export.controller_export import export_files
from pipeweld.export.controller_samples import ControllerSamples


def _warm() -> None:
    """Import the export's libraries in the worker."""
    # The worker's warm-up is these imports (in the parent rosbags stays unimported).
    import rosbags.rosbag2  # noqa: F401
    import rosbags.typesys  # noqa: F401


class ExportPool:
    """One worker process making the ``ros/`` files (``workers=0``: in this process)."""

    def __init__(self, workers: int = 1) -> None:
        self.workers = workers
        self._executor: ProcessPoolExecutor | None = None
        self._future: Future | None = None
        self._args: tuple[ControllerSamples, ControllerSamples] | None = None

    def __enter__(self) -> ExportPool:
        if self.workers > 0:
            try:
                self._executor = ProcessPoolExecutor(
                    max_workers=1, mp_context=multiprocessing.get_context("spawn"))
                self._executor.submit(_warm)
            except (OSError, BrokenProcessPool):
                self._executor = None
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 trace: TracebackType | None) -> None:
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=True)

    def submit(self, samples: ControllerSamples, waypoints: ControllerSamples) -> None:
        """Start making the files of ``samples`` (ticks) and ``waypoints``."""
        self._args = (samples, waypoints)
        if self._executor is not None:
            try:
                self._future = self._executor.submit(export_files, samples, waypoints)
            except BrokenProcessPool:
                self._future = None

    def files(self) -> dict[str, str | bytes]:
        """Wait for the files (made here when there is no working pool)."""
        if self._args is None:
            raise RuntimeError("nothing submitted")
        if self._future is not None:
            try:
                return self._future.result()
            except BrokenProcessPool:
                pass
        return export_files(*self._args)
