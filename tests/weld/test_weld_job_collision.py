"""The weld job's 3-D collision check (issue 17): the target on the written outputs, and a
colliding arm that makes the job fail.

The independent check reads workcell.urdf, trajectory.csv and config.yaml back from the
output folder and asks coal for every pair at every sample (``pin.computeDistances``),
without the job's bounded search.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from pipeweld.config.loading import load_config
from pipeweld.outputs.text_formats import read_csv_columns
from pipeweld.planning.requirements.requirement_set import workcell_pairs
from pipeweld.reports.collision_report import HEADING
from pipeweld.robot.collision import MARGIN_TOLERANCE, collision_scene, distance_table
from pipeweld.weld.weld_job import run_weld
from pipeweld.weld.weld_outputs import write_weld_outputs


@pytest.fixture(scope="module")
def paper_outputs(paper_plan, tmp_path_factory):
    """The paper's weld, written to a folder (the real planner's path, planned once)."""
    cfg = load_config(None, {"verify.enabled": False})
    out = tmp_path_factory.mktemp("paper") / "out"
    write_weld_outputs(run_weld(cfg, plan=lambda _: paper_plan), out)
    return out


def test_paper_weld_has_no_contact_and_keeps_every_margin_in_3d(paper_outputs):
    """The target of issue 17, on the files: 0 contacts over every sample of trajectory.csv
    and every distance >= its configured margin, every body of the workcell checked."""
    out = paper_outputs
    cfg = load_config(out / "config.yaml")
    scene = collision_scene((out / "workcell.urdf").read_text(), workcell_pairs(cfg))
    cols = read_csv_columns(out / "trajectory.csv")
    q = np.column_stack([cols[f"q{j}"] for j in range(1, 7)])
    table = distance_table(scene, q)
    margins = np.array([p.margin for p in scene.pairs])
    worst = {f"{p.a}-{p.b}": (float(table[:, k].min()), p.margin)
             for k, p in enumerate(scene.pairs) if table[:, k].min() < p.margin}
    assert scene.missing == ()
    assert len(q) == 6368 and np.all(table > 0.0), worst
    assert np.all(table >= margins - MARGIN_TOLERANCE), worst
    s = json.loads((out / "summary.json").read_text())
    c = s["collision_3d"]
    assert c["ok"] is True and c["contacts"] == 0 and c["samples"] == len(q)
    for k, p in enumerate(c["pairs"]):
        assert (p["a"], p["b"]) == (scene.pairs[k].a, scene.pairs[k].b)
        assert p["min_distance"] == pytest.approx(table[:, k].min(), abs=1e-8)
        assert p["time"] == cols["t"][p["sample"]] and p["phi"] == cols["phi"][p["sample"]]
    assert HEADING in (out / "report.md").read_text()


def test_coplanar_links_on_the_stacked_path_are_contacts_and_exit_1(paper_plan, tmp_path,
                                                                    capsys, monkeypatch):
    """The paper's (stacked) path with every link in one plane: the links cross, coal
    reports the contacts, the outputs are written and the CLI exits 1."""
    from pipeweld.cli import main
    from pipeweld.weld import weld_job as job

    monkeypatch.setattr(job, "plan_weld_path", lambda _: paper_plan)
    out = tmp_path / "coplanar"
    status = main(["weld", "--quiet", "--set", "construction.kind=coplanar",
                   "--set", "verify.enabled=false", "--format", "svg", "-o", str(out)])
    assert status == 1
    assert "the weld is not feasible" in capsys.readouterr().err
    s = json.loads((out / "summary.json").read_text())
    assert s["feasible"] is False and s["collision_free"] is False
    c = s["collision_3d"]
    assert c["ok"] is False and c["contacts"] > 0
    hits = {(p["a"], p["b"]) for p in c["pairs"] if p["contacts"]}
    assert ("link2", "link4") in hits
    contacts = [r for r in s["reasons"] if r["check"] == "collision_3d"]
    assert {r["subject"] for r in contacts} == {f"{a}-{b}" for a, b in hits}
    for r in contacts:
        (p,) = [p for p in c["pairs"] if f"{p['a']}-{p['b']}" == r["subject"]]
        assert r["value"] == p["min_distance"] < 0.0 and r["limit"] == 0.0
        assert r["time"] == p["time"]
    report = (out / "report.md").read_text()
    assert "The weld is **NOT feasible**" in report
    assert "- **coal: link2 and link4 in contact at " in report
    assert f"## {HEADING}" in report and "| link2 – link4 | " in report
