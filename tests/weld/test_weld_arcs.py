"""The weld job on a procedure: every pass planned at its radius, timed at its sector speeds.

The example procedure (5 passes, double-up: 10 arcs) is welded once without the
verification (module fixture); trajectory.csv is read back and checked against the
procedure's own setpoints and procedure.csv: the tip speed, the radius of each pass, the
arc time by integration of ds / V along the tip's path, and the pass and sector columns.
"""

from __future__ import annotations

import csv
import io
import math

import numpy as np
import pytest

from pipeweld.cli import main
from pipeweld.procedure.wps_table import procedure_timings, schedule
from pipeweld.weld.weld_arcs import verify_arcs
from pipeweld.weld.weld_job import run_weld
from pipeweld.weld.weld_outputs import output_files
from tests.procedure_support import EXAMPLE_PATH, example_config

#: Samples this far from a ramp or a blend are "away from the blends" [s].
EDGE = 1.0


@pytest.fixture(scope="module")
def cfg():
    return example_config().replace(**{"verify.enabled": False})


@pytest.fixture(scope="module")
def result(cfg):
    return run_weld(cfg)


@pytest.fixture(scope="module")
def columns(result):
    text = output_files(result)["trajectory.csv"]
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    return {name: [row[k] for row in body] for k, name in enumerate(header)}


def _floats(columns, name):
    return np.array([float(v) for v in columns[name]])


def _arc_slices(result):
    start = 0
    for arc in result.arcs:
        n = arc.trajectory.t.size
        yield slice(start, start + n)
        start += n


def test_every_arc_is_welded_in_order_and_the_joined_clock_rises(result, cfg):
    assert len(result.arcs) == len(result.passes) == 10
    assert [p.arc.pass_index for p in result.passes] == [0, 0, 1, 1, 2, 2, 3, 3, 4, 4]
    t = result.trajectory.t
    assert np.all(np.diff(t) > 0.0)
    for sl, nxt in zip(list(_arc_slices(result))[:-1], list(_arc_slices(result))[1:],
                       strict=True):
        assert t[nxt.start] - t[sl.stop - 1] == pytest.approx(cfg.weld.dt, abs=1e-9)
    s = result.summary
    assert s["feasible"] is True and len(s["arcs"]) == 10
    assert s["duration"] == pytest.approx(sum(a.law.duration for a in result.arcs), rel=1e-12)


def test_the_tip_radius_is_constant_in_each_pass_and_rises_from_pass_to_pass(columns, result,
                                                                            cfg):
    tip = np.column_stack([_floats(columns, "tip_x"), _floats(columns, "tip_z")])
    r = np.hypot(*(tip - [cfg.pipe.distance, cfg.pipe.centre_height]).T)
    passes = np.array([int(v) for v in columns["pass"]])
    radii = []
    for k in range(1, 6):
        mine = r[passes == k]
        assert np.ptp(mine) < 1e-9  # constant within the pass (FK of the written q)
        radii.append(float(np.mean(mine)))
        expected = result.passes[2 * (k - 1)].arc.radius
        assert radii[-1] == pytest.approx(expected, abs=1e-9)
    assert np.all(np.diff(radii) > 0.0)


def test_the_tip_speed_is_each_sectors_setpoint_away_from_the_blends(columns, result, cfg):
    """Finite differences of trajectory.csv's tip columns against the sector setpoints."""
    t = _floats(columns, "t")
    tip = np.column_stack([_floats(columns, "tip_x"), _floats(columns, "tip_z")])
    proc = cfg.procedure
    checked = 0
    for sl, plan, arc in zip(_arc_slices(result), result.passes, result.arcs, strict=True):
        tt, xy = t[sl] - t[sl.start], tip[sl]
        mid = 0.5 * (tt[1:] + tt[:-1])
        speed = np.linalg.norm(np.diff(xy, axis=0), axis=1) / np.diff(tt)
        u = np.abs(arc.law.evaluate(mid).phi - plan.arc.phi_start)
        # away from the ramps and from every blend (the sector boundaries +- the blend)
        edges = np.array([abs(s.phi_start - plan.arc.phi_start) for s in plan.arc.sectors[1:]])
        far = (mid > arc.law.ramp_time + EDGE) & (mid < arc.law.duration - arc.law.ramp_time
                                                  - EDGE)
        if edges.size:
            far &= np.min(np.abs(u[:, None] - edges[None, :]), axis=1) > proc.blend_angle
        setpoint = np.array([s.travel_speed for s in plan.arc.sectors])[
            np.searchsorted([abs(s.phi_end - plan.arc.phi_start)
                             for s in plan.arc.sectors[:-1]], u, side="right")]
        assert np.all(np.abs(speed[far] / setpoint[far] - 1.0) <= 0.01)
        checked += int(far.sum())
    assert checked > 0.8 * t.size  # most of the weld is away from the blends (87 %)


def test_the_arc_time_is_the_integral_of_ds_over_v_along_the_tip(columns, result, cfg):
    """sum ds / V(phi) from the tip columns, plus a ramp time (each ramp's V T_r / 2 of arc
    takes T_r: T_r / 2 more than at V), against procedure.csv's arc time per arc."""
    timings = procedure_timings(cfg)
    tip = np.column_stack([_floats(columns, "tip_x"), _floats(columns, "tip_z")])
    phi = _floats(columns, "phi")
    for sl, plan, timing in zip(_arc_slices(result), result.passes, timings, strict=True):
        ds = np.linalg.norm(np.diff(tip[sl], axis=0), axis=1)
        u = np.abs(0.5 * (phi[sl][1:] + phi[sl][:-1]) - plan.arc.phi_start)
        speed = schedule(plan.arc, [s.travel_speed for s in plan.arc.sectors],
                         cfg.procedure.blend_angle).value(u)
        integral = float(np.sum(ds / speed)) + cfg.weld.ramp_time
        arc_time = math.fsum(row.arc_time for row in timing.rows)
        assert integral == pytest.approx(arc_time, rel=1e-3)


def test_the_pass_and_sector_columns_are_procedure_csv_rows(columns, result, cfg):
    timings = procedure_timings(cfg)
    phi = _floats(columns, "phi")
    passes = np.array([int(v) for v in columns["pass"]])
    sectors = np.array([int(v) for v in columns["sector"]])
    rows = {(r.pass_number, r.sector_number): r for t in timings for r in t.rows}
    assert set(zip(passes.tolist(), sectors.tolist(), strict=True)) == set(rows)
    for k in range(0, phi.size, 97):
        row = rows[(int(passes[k]), int(sectors[k]))]
        lo, hi = sorted((row.path.phi_start, row.path.phi_end))
        assert lo - 1e-12 <= phi[k] <= hi + 1e-12


def test_the_report_carries_the_wps_and_the_arcs(result):
    report = result.report
    assert "## Weld procedure" in report and "## Arcs welded" in report
    assert "### Process and joint" in report and "EN 1011-1" not in report.split(
        "## Arcs welded")[1].split("##")[0]
    assert report.count("| 1 root |") == 2  # both halves of the root


def test_each_arc_is_verified_against_its_own_radius(result, cfg):
    """The root's first half simulated: on its own circle (R - 2.5 mm + standoff) the
    standoff error is tiny; against the configured seam (R + standoff) it would be 7.5 mm."""
    on = cfg.replace(**{"verify.enabled": True, "verify.open_loop": False})
    (run,) = verify_arcs(on, _model(on), result.arcs[:1], result.passes[:1])
    assert run.closed_loop.peak_standoff_error < 1e-4
    offset = result.passes[0].arc.radius - cfg.seam_radius
    assert abs(offset) > 5e-3  # the test could tell the two circles apart


def _model(cfg):
    from pipeweld.robot.model import load_model

    return load_model(cfg)


def test_weld_export_of_a_procedure_is_exit_2_before_any_work(tmp_path, capsys):
    out = tmp_path / "w"
    code = main(["weld", "--config", str(EXAMPLE_PATH), "-o", str(out), "--export"])
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "procedure" in err and "--export" in err
    assert not out.exists()


def test_summary_json_matches_its_types(result):
    import json

    from pipeweld.reports.summary_types import WeldSummary
    from tests.typed_keys_support import mismatches

    summary = json.loads(output_files(result)["summary.json"])
    assert mismatches(WeldSummary, summary) == []
    assert [a["pass_number"] for a in summary["arcs"]] == [1, 1, 2, 2, 3, 3, 4, 4, 5, 5]


def test_an_arc_the_arm_cannot_follow_is_exit_1_with_that_arcs_diagnosis(tmp_path, capsys):
    """Joints held to 0.5 rad per rad of seam cannot follow the root's first half: the
    diagnosis is of that arc (its radius, its fixes), not of the configured seam."""
    import json

    from pipeweld.exceptions import ArcInfeasible
    from pipeweld.planning.diagnosis import diagnose
    from pipeweld.procedure.arc_plans import arc_seam_of, plan_arcs

    out = tmp_path / "refused"
    code = main(["weld", "--config", str(EXAMPLE_PATH), "-o", str(out), "--quiet",
                 "--set", "planner.max_joint_rate=0.5"])
    assert code == 1
    err = capsys.readouterr().err
    assert "procedure.passes[0] (root, half A)" in err
    assert (out / "diagnosis.md").is_file() and (out / "plots" / "closest_poses.png").is_file()
    fixes = {f["field"] for f in json.loads((out / "diagnosis.json").read_text())["fixes"]}
    assert fixes == {"pipe.distance", "pipe.centre_height"}  # an arc's start is the WPS's
    cfg = example_config().replace(**{"planner.max_joint_rate": 0.5})
    with pytest.raises(ArcInfeasible) as caught:
        plan_arcs(cfg)
    assert caught.value.arc_index == 0 and caught.value.field == "procedure.passes[0]"
    diagnosis = diagnose(cfg, caught.value, arc_seam_of(0))
    assert diagnosis.seam.radius == pytest.approx(cfg.pipe.radius - 0.00249, abs=1e-5)
