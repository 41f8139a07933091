"""The stage runner every job runs its stages with: progress lines, timings, quiet mode.

A job (weld, plan, cycle, design, sweep) calls :meth:`Stages.stage` for each named
stage; the runner times it [s] into :attr:`Stages.timings` (report.md's and
summary.json's Timings) and, unless quiet, prints ``[pipeweld] <name> ... 1.23 s``.
:meth:`Stages.long_stage` prints a dot every second meanwhile; :meth:`Stages.say`
prints a line of the job's own. The CLI makes one runner per command
(``Stages(args.quiet)``); a job called without one runs quietly.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any, TypeVar

T = TypeVar("T")


class Stages:
    """Runs named stages, records their wall times [s] and prints them unless quiet.

    Attributes:
        quiet: print nothing (the stages are still timed).
        timings: seconds per stage, in the order they ran.
    """

    def __init__(self, quiet: bool = False) -> None:
        self.quiet = quiet
        self.timings: dict[str, float] = {}

    def say(self, text: str) -> None:
        """Print a line (flushed) unless quiet."""
        if not self.quiet:
            print(text, flush=True)

    def stage(self, name: str, func: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        """Run ``func(*args, **kwargs)`` as a named stage, record and print its time [s]."""
        if not self.quiet:
            print(f"[pipeweld] {name} ...", end="", flush=True)
        start = time.perf_counter()
        try:
            result = func(*args, **kwargs)
        except BaseException:
            if not self.quiet:
                print(" failed", flush=True)
            raise
        elapsed = time.perf_counter() - start
        self.timings[name] = elapsed
        if not self.quiet:
            print(f" {elapsed:.2f} s", flush=True)
        return result

    def long_stage(
        self, name: str, func: Callable[..., T], *args: Any, every: float = 1.0, **kwargs: Any
    ) -> T:
        """Run a long stage like :meth:`stage`, printing a dot every ``every`` seconds [s]."""
        if self.quiet:
            return self.stage(name, func, *args, **kwargs)
        done = threading.Event()

        def beat() -> None:
            while not done.wait(every):
                print(".", end="", flush=True)

        def run() -> T:
            thread = threading.Thread(target=beat, name=f"progress: {name}", daemon=True)
            thread.start()
            try:
                return func(*args, **kwargs)
            finally:
                done.set()
                thread.join()

        return self.stage(name, run)


def quiet_stages(stages: Stages | None) -> Stages:
    """``stages``, or a quiet runner when there is none (a job called from Python)."""
    return stages if stages is not None else Stages(quiet=True)
