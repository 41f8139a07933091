"""Shared pieces of the sweep tests: SPEC files and a coarse, fast planner setting."""

from __future__ import annotations

from pathlib import Path

import yaml

#: A coarse planner (12 deg grid, 3 deg samples) and 1 s samples: about 1 s a point.
FAST = {"planner.grid_step": 0.20943951023931956, "planner.sample_spacing": 0.05235987755982989,
        "weld.dt": 1.0}
#: Two pipes at two distances: pipe.distance 0.3 puts joint 2 in the pipe (the planner
#: refuses it at once), 3.0 is feasible (the paper's placement).
SMALL_AXES = {"pipe.diameter": [0.8, 1.0], "pipe.distance": [0.3, 3.0]}


def write_spec(folder: Path, axes: dict | None = None, name: str = "spec.yaml",
               **extra) -> Path:
    """A SPEC file in ``folder`` with the fast planner and ``axes`` (default SMALL_AXES)."""
    data = {"set": dict(FAST), "axes": SMALL_AXES if axes is None else axes, **extra}
    path = folder / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def without_time(rows: list[dict]) -> list[dict]:
    """Rows less the one column allowed to differ between runs (the wall time)."""
    return [{k: v for k, v in r.items() if k != "seconds"} for r in rows]
