#!/usr/bin/env python3
"""Run every ``benchmarks/bench_*.py`` in turn (``make bench``); each prints its own table.

Benchmarks are not tests: they measure, print the ratio to their baseline, and
exit 0 unless they crash. Run one alone with ``.venv/bin/python benchmarks/bench_x.py``.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path


def main() -> int:
    """Run the benchmarks one after the other; return non-zero if any crashed."""
    here = Path(__file__).resolve().parent
    failed = []
    for bench in sorted(here.glob("bench_*.py")):
        print(f"\n=== {bench.name} ===", flush=True)
        start = time.perf_counter()
        rc = subprocess.call([sys.executable, str(bench)], cwd=here.parent)
        print(f"({bench.name}: {time.perf_counter() - start:.1f} s, exit {rc})", flush=True)
        if rc != 0:
            failed.append(bench.name)
    if failed:
        print("crashed: " + ", ".join(failed), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
