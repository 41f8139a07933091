"""Property tests of ``pipeweld sweep`` (issue 23): a small sweep runs, a bad SPEC is one line.

A sweep starts a Dask cluster (a few seconds), so the draws are SPECs of at most two
points on a coarse planner, and most of them carry exactly one defect: a bad top-level
key or value, an axis key that is no config field, an axis value or range out of its
field's range, ``set`` overrides that do not parse, ``points``/``seed`` with the wrong
sampling, an atlas axis that is not an axis, a base configuration that is missing or
gives a key twice, a key given twice in the SPEC itself, a bad option. A SPEC with a
defect must be exit 2 with one line naming what is at fault, and nothing written (the
output folder is made only once everything is checked). A SPEC without one must run
(exit 0): every point a row, none of them a point that raised, the table in CSV and
Parquet without NaN or infinity, the atlas and its maps written.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, Phase, event, example, given, settings
from hypothesis import strategies as st

from tests.properties.cli_support import (
    assert_finite_files,
    check_ends_well,
    entries,
    run_cli,
    workspace,
)
from tests.sweep.support import FAST

SWEEP_FILES = {"sweep.parquet", "sweep.csv", "atlas.md", "plots", "spec.yaml"}
#: Axes of one or two values each; every combination below stays within 2 points.
AXES = {
    "pipe.diameter": [[0.8], [0.8, 1.0], {"start": 0.8, "stop": 1.0, "num": 2}],
    "pipe.distance": [[0.3], [3.0], [0.3, 3.0]],
    "robot.link_lengths[4]": [[2.3]],
    "link_scale": [[1.0]],
    "weld.direction": [["cw"]],
}

#: Defects: (what is changed, what the one-line error must name).
DEFECTS: list[tuple[str, Any, str]] = [
    ("top", {"sampling": "random"}, "sampling"),
    ("top", {"sampling": 3}, "sampling"),
    ("top", {"axis": {"pipe.diameter": [1.0]}}, "axis"),
    ("top", {"axes": [1, 2]}, "axes"),
    ("top", {"axes": {}}, "axes"),
    ("top", {"axes": None}, "axes"),
    ("axis", ("pipe.diametre", [1.0]), "axes.pipe.diametre"),
    ("axis", ("robot.link_lengths[9]", [1.0]), "axes.robot.link_lengths[9]"),
    ("axis", ("nosection.x", [1.0]), "axes.nosection.x"),
    ("axis", ("pipe", [1.0]), "axes.pipe"),
    ("axis", ("pipe.diameter", []), "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", [None]), "axes.pipe.diameter[0]"),
    ("axis", ("pipe.diameter", [{"a": 1}]), "axes.pipe.diameter[0]"),
    ("axis", ("pipe.diameter", [-1.0]), "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", [math.nan]), "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", [math.inf]), "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", ["wide"]), "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", 1.0), "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", {"start": 1.0, "stop": 1.0, "num": 2}), "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", {"start": 0.5, "stop": 1.5, "num": 0}), "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", {"start": 0.5, "stop": 1.5, "num": 10**9}),
     "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", {"start": "a", "stop": 1.0, "num": 2}), "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", {"start": math.nan, "stop": 1.0, "num": 2}),
     "axes.pipe.diameter"),
    ("axis", ("pipe.diameter", {"start": 0.5, "stop": 1.5, "step": 0.5}), "axes.pipe.diameter"),
    ("axis", ("robot.link_lengths[4]", [0.1]), "axes.robot.link_lengths[4]"),
    ("axis", ("link_scale", [1e300]), "link_scale"),
    ("axis", ("weld.direction", ["up"]), "axes.weld.direction"),
    ("top", {"max_points": 0}, "max_points"),
    ("top", {"max_points": "ten"}, "max_points"),
    ("top", {"max_points": 10**7}, "max_points"),
    ("top", {"points": 2}, "points"),
    ("top", {"seed": 1}, "seed"),
    ("top", {"sampling": "lhs"}, "points"),
    ("top", {"sampling": "lhs", "points": 0, "seed": 0}, "points"),
    ("top", {"sampling": "lhs", "points": 1, "seed": -1}, "seed"),
    ("set", "weld.dt", "set"),
    ("set", {"weld": 1}, "--set"),
    ("set", {"robot.density": math.nan}, "robot.density"),
    ("set", {"weld.dt": 1e-9}, "weld.dt"),
    ("set", {"robots.density": 1.0}, "robots"),
    ("top", {"atlas": {"x": "nope"}}, "atlas.x"),
    ("top", {"atlas": "pipe.diameter"}, "atlas"),
    ("top", {"config": "missing.yaml"}, "missing.yaml"),
    ("top", {"config": 5}, "config"),
    ("base", "robot:\n  density: 1000\n  density: 1100\n",
     "base.yaml: key 'robot.density' given twice (lines 2 and 3)"),
    ("base", "robot:\n  density: .nan\n", "robot.density"),
    ("text", "twice", "SPEC spec.yaml: key 'set' given twice"),
    ("text", "empty", "SPEC"),
    ("text", "a list", "SPEC"),
    ("text", "unclosed", "SPEC spec.yaml"),
    ("option", ["--workers", "0"], "--workers"),
    ("option", ["--workers", "5000"], "--workers"),
    ("option", ["--design"], "--design"),
    ("option", ["--scheduler", "tcp://127.0.0.1:9", "--workers", "1"], "--workers"),
]


def _yaml(spec: dict[str, Any]) -> str:
    return yaml.safe_dump(spec, sort_keys=False, allow_unicode=True)


@st.composite
def sweep_cases(draw: st.DrawFn) -> tuple[str, str | None, list[str], str | None]:
    """SPEC text, a base config text (or None), options, and what a refusal must name.

    The name is None for a SPEC without a defect (it must run).
    """
    keys = draw(st.lists(st.sampled_from(sorted(AXES)), min_size=1, max_size=2, unique=True))
    axes = {}
    for key in keys:
        values = draw(st.sampled_from(AXES[key]))
        axes[key] = values if len(keys) == 1 else values[:1] if isinstance(values, list) \
            else [values["start"]]
    spec: dict[str, Any] = {"set": dict(FAST), "axes": axes}
    if draw(st.booleans()):
        spec["max_points"] = draw(st.integers(2, 100))
    base, options = None, ["--scheduler", SCHEDULER]
    if draw(st.integers(0, 99)) >= 85:  # a few without a defect: they run
        return _yaml(spec), base, options, None
    kind, change, name = draw(st.sampled_from(DEFECTS))
    if kind == "top":
        spec.update(change)
    elif kind == "axis":
        key, value = change
        spec["axes"] = {key: value}
    elif kind == "set":
        spec["set"] = change if not isinstance(change, dict) else {**FAST, **change}
    elif kind == "base":
        spec["config"], base = "base.yaml", change
    elif kind == "option":
        options = list(change)
    text = _yaml(spec)
    if kind == "text":
        text = {"twice": text + "set: {weld.dt: 0.5}\n", "empty": "", "a list": "- axes\n",
                "unclosed": text + "atlas: {x: [\n"}[change]
    return text, base, options, name


def _complete_sweep(out: Path, status: int) -> None:
    import pyarrow.parquet as pq

    assert SWEEP_FILES <= entries(out), sorted(SWEEP_FILES - entries(out))
    rows = pq.read_table(out / "sweep.parquet").to_pylist()
    assert rows and [r["index"] for r in rows] == list(range(len(rows)))
    raised = [r["error"] for r in rows if r["reason"] == "error"]
    assert not raised, raised  # a point that raised is a traceback in a row
    for r in rows:
        for k, v in r.items():
            assert not (isinstance(v, float) and not math.isfinite(v)), (k, v)
    with open(out / "sweep.csv", newline="", encoding="utf-8") as fh:
        table = list(csv.reader(fh))
    assert len(table) == 1 + len(rows) and all(len(r) == len(table[0]) for r in table)
    assert_finite_files(out)
    assert status == 0


class _Cluster:
    """One Dask cluster (a scheduler and a worker process) for the module, started when a
    SPEC first runs: the sweeps that run share it (``--scheduler``) instead of each
    starting its own (the embedded cluster is tests/sweep/test_sweep_job.py's)."""

    def __init__(self) -> None:
        self.cluster: Any = None

    def address(self) -> str:
        if self.cluster is None:
            import logging

            from distributed import LocalCluster

            self.cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                        host="127.0.0.1", dashboard_address=None,
                                        silence_logs=logging.ERROR)
        return str(self.cluster.scheduler_address)

    def close(self) -> None:
        if self.cluster is not None:
            self.cluster.close()


#: Stands for the shared cluster's address in the drawn options.
SCHEDULER = "{scheduler}"


@pytest.fixture(scope="module")
def cluster():
    shared = _Cluster()
    yield shared
    shared.close()


def _sweep_ends_well(cluster: _Cluster, text: str, base: str | None, options: list[str],
                     name: str | None) -> str:
    with workspace() as ws:
        folder = ws.parent.parent  # the SPEC beside the workspace: an input
        (folder / "spec.yaml").write_text(text, encoding="utf-8")
        if base is not None:
            (folder / "base.yaml").write_text(base, encoding="utf-8")
        options = [cluster.address() if o == SCHEDULER else o for o in options]
        run = run_cli(["sweep", str(folder / "spec.yaml"), "-o", str(ws.out), "--quiet",
                       *options])
        outcome = check_ends_well(run, "sweep", ws, ws.out, _complete_sweep,
                                  [] if name is None else [name])
        if name is not None:
            assert run.status == 2, f"a SPEC with a defect ({name}) ran: exit {run.status}"
        else:
            assert run.status == 0, run.stderr
        return outcome


@pytest.mark.slow
@settings(max_examples=14, deadline=None, phases=[Phase.explicit, Phase.generate],
          suppress_health_check=[HealthCheck.too_slow])
@example(case=(_yaml({"set": dict(FAST), "axes": {"pipe.distance": [0.3, 3.0]}}), None,
               ["--scheduler", SCHEDULER], None))  # a point the planner refuses, one it plans
@example(case=(_yaml({"set": dict(FAST), "axes": {"pipe.distance": [3.0]}}) + "axes: {}\n",
               None, [], "SPEC spec.yaml: key 'axes' given twice (lines 5 and 8)"))
@given(case=sweep_cases())
def test_every_sweep_spec_runs_or_is_refused_in_one_line(cluster, case):
    event(_sweep_ends_well(cluster, *case))
