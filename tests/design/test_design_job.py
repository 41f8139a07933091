"""pipeweld design end to end: convergence on three pipes, design.yaml through the weld job."""

import csv
import io
import json

import numpy as np
import pytest

from pipeweld.cli import main
from pipeweld.config.loading import load_config
from pipeweld.design.design_job import run_design
from pipeweld.design.length_scale import scaled_config
from pipeweld.design.summary_types import DesignSummary
from pipeweld.parts.actuators import parse_actuator
from pipeweld.robot.description import render_robot_urdf
from pipeweld.weld.output_folder import write_output_folder
from pipeweld.weld.weld_job import run_weld
from tests.typed_keys_support import mismatches

pytestmark = pytest.mark.slow

#: Pipes of 0.2 m and 0.3 m near the plinth, the paper's link ratios at a factor that welds.
SMALL_PIPES = {
    "D0.2": ({"pipe.diameter": 0.2, "pipe.distance": 0.7}, 0.1439),
    "D0.3": ({"pipe.diameter": 0.3, "pipe.distance": 1.0}, 0.1585),
}


@pytest.fixture(scope="module")
def paper_design(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper") / "design"
    status = main(["design", "--quiet", "-o", str(out)])
    return status, out


def test_paper_pipe_converges_and_names_what_binds(paper_design, capsys):
    status, out = paper_design
    assert status == 1  # the paper's 13.8 m of arm: no catalogue combination works
    summary = json.loads((out / "design.json").read_text())
    assert summary["converged"] and not summary["feasible"]
    last = summary["rounds"][-1]
    assert last["mounted"] == last["picked"] and 2 <= len(summary["rounds"]) <= 10
    binding = summary["binding"]
    assert binding["shortfall"] > 1.0
    assert binding["message"] in (out / "design_report.md").read_text()
    # only the report when it fails: no design.yaml to run
    assert sorted(p.name for p in out.iterdir()) == ["design.json", "design_report.md", "plots"]
    assert sorted(p.name for p in (out / "plots").iterdir()) == ["best_arm.png"]


@pytest.fixture(scope="module")
def small_designs():
    """``run_design`` of each small pipe, run once per module (and xdist worker) on first use."""
    done = {}

    def design(pipe):
        if pipe not in done:
            overrides, scale = SMALL_PIPES[pipe]
            done[pipe] = run_design(scaled_config(load_config(None, overrides), scale))
        return done[pipe]

    return design


@pytest.mark.parametrize("pipe", sorted(SMALL_PIPES))
def test_small_pipes_converge_to_a_working_design(pipe, small_designs):
    outcome = small_designs(pipe).outcome
    assert outcome.converged and outcome.feasible, outcome.binding
    final = outcome.final
    assert final.mounted == final.evaluation.picked
    masses = [r.evaluation.moving_mass for r in outcome.rounds]
    assert masses[-1] > masses[0]  # the parts' own weight is in the last round's model


@pytest.fixture(scope="module")
def small_design(small_designs, tmp_path_factory):
    result = small_designs("D0.2")
    out = write_output_folder(result.files, tmp_path_factory.mktemp("small") / "design")
    return result, out


def test_design_yaml_round_trips_through_the_weld(small_design):
    result, out = small_design
    assert result.feasible
    cfg = load_config(out / "design.yaml")
    assert (out / "robot.urdf").read_text() == render_robot_urdf(cfg)
    weld = run_weld(cfg)
    s = weld.summary
    assert s["feasible"], s["reasons"]
    st = s["structure"]
    assert not (st["fails_strength"] or st["fails_deflection"] or st["fails_stability"]
                or st["fails_varying_deflection"])
    motors = s["motors"]
    assert motors["all_fit"]
    design_motors = [parse_actuator(n).motor.name for n in cfg.robot.actuators]
    for j, name in enumerate(design_motors):
        joint = motors["joints"][f"q{j + 1}"]
        assert joint["margin"] >= cfg.motors.safety_factor
        assert joint["motor"] == name  # the weld's own sizing picks the motor the design mounts
    # the weld's dynamics carry the design's parts: same peak efforts as its last round
    np.testing.assert_allclose(weld.trajectory.dynamics.peak_effort,
                               result.summary["design"]["peak_efforts"], rtol=1e-6)


def test_every_design_output_is_among_pipeweld_outputs(small_design):
    import fnmatch

    from pipeweld.outputs.location import PIPEWELD_OUTPUTS

    _, out = small_design
    names = sorted(p.name for p in out.iterdir())
    assert names == ["bom.csv", "bom.md", "design.json", "design.yaml", "design_report.md",
                     "plots", "robot.urdf"]
    assert sorted(p.name for p in (out / "plots").iterdir()) == ["best_arm.png"]
    assert "](plots/best_arm.png)" in (out / "design_report.md").read_text()
    assert all(any(fnmatch.fnmatchcase(n, pat) for pat in PIPEWELD_OUTPUTS) for n in names)


def test_bom_lists_the_mounted_parts(small_design):
    result, out = small_design
    cfg = load_config(out / "design.yaml")
    rows = list(csv.DictReader(io.StringIO((out / "bom.csv").read_text())))
    body, total = rows[:-1], rows[-1]
    motors = sum(int(r["count"]) for r in body if r["kind"] == "motor")
    assert motors == sum(1 for n in cfg.robot.actuators if n)
    expected = sum(parse_actuator(n).mass for n in cfg.robot.actuators if n) + sum(
        float(r["total_mass_kg"]) for r in body if r["kind"] == "profile")
    assert float(total["total_mass_kg"]) == pytest.approx(expected, rel=1e-6)
    assert all(r["datasheet"] for r in body)


def test_length_search_finds_a_working_factor(tmp_path):
    overrides, _ = SMALL_PIPES["D0.2"]
    out = tmp_path / "d"
    status = main(["design", "--quiet", "--scale-lengths", "--set", "pipe.diameter=0.2",
                   "--set", "pipe.distance=0.7", "--set", "design.length_scale_range=[0.13,0.16]",
                   "--set", "design.scale_tolerance=0.02", "-o", str(out)])
    summary = json.loads((out / "design.json").read_text())
    assert status == 0 and summary["feasible"]
    trials = summary["length_search"]
    works = [t["scale"] for t in trials if t["feasible"]]
    fails = [t["scale"] for t in trials if not t["feasible"]]
    assert summary["length_scale"] == min(works)
    below = [f for f in fails if f < min(works)]
    assert not below or max(below) >= min(works) - 0.02


def test_bad_design_setting_is_one_line_and_exit_2(tmp_path, capsys):
    status = main(["design", "--set", "design.max_rounds=0", "-o", str(tmp_path / "x")])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1 and "design.max_rounds" in err[0] and "0" in err[0]
    assert not (tmp_path / "x").exists()


def test_design_json_has_the_keys_and_types_design_summary_names(paper_design, small_design):
    """The paper's (no working design) and a small pipe's (a working one)."""
    for out in (paper_design[1], small_design[1]):
        written = json.loads((out / "design.json").read_text())
        assert mismatches(DesignSummary, written) == []
    broken = {**written, "rounds": [{**written["rounds"][0], "ok": "yes"}]}
    assert mismatches(DesignSummary, broken) == ["$.rounds[0].ok: 'yes' is not <class 'bool'>"]
