"""Tests of plots.diagrams: every figure renders to a non-empty image of the expected size."""

from __future__ import annotations

import os
import struct
import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pytest

from pipeweld.exceptions import ConfigError, OutputPathError
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.plots.diagrams import (
    JOINT_FIGSIZE,
    OVERVIEW_FIGSIZE,
    render_diagrams,
    write_diagrams,
)
from pipeweld.plots.rendering import DPI

NAMES = [f"joint_q{k}" for k in range(1, 7)] + ["overview_poses", "clearance", "tip_path"]


def _trajectory(cfg, robot, n=120):
    """A smooth synthetic motion with its Pinocchio dynamics (force through each joint, world)."""
    import pinocchio as pin

    t = np.linspace(0.0, 20.0, n)
    w = 2 * np.pi / 20.0
    base = np.array([cfg.pipe.centre_height, 0.3, -1.2, -1.4, -1.3, -1.1])
    amp = np.array([0.0, 0.2, 0.1, 0.15, 0.1, 0.2])
    q = base + amp * np.sin(w * t)[:, None]
    dq = amp * w * np.cos(w * t)[:, None]
    ddq = -amp * w**2 * np.sin(w * t)[:, None]
    model, data = robot.model, robot.model.createData()
    effort = np.zeros((n, 6))
    force = np.zeros((n, 6, 3))
    for i in range(n):
        effort[i] = pin.rnea(model, data, q[i], dq[i], ddq[i])
        pin.forwardKinematics(model, data, q[i])
        for k in range(1, 7):
            force[i, k - 1] = data.oMi[k].rotation @ data.f[k].linear
    pose = forward_kinematics(q, cfg.robot.lengths)
    tip = pose.tip_position_in_world
    rel = tip - [cfg.pipe.distance, cfg.pipe.centre_height]
    phi = np.unwrap(np.arctan2(rel[:, 1], rel[:, 0]))
    return SimpleNamespace(
        t=t, phi=phi, q=q, dq=dq, ddq=ddq, tip_position_in_world=tip,
        tool_angle=pose.tool_angle, tool_angle_error=1e-6 * np.sin(3 * w * t),
        clearance=0.1 + 0.05 * np.cos(w * t),
        dynamics=SimpleNamespace(effort=effort, force_in_world=force),
    )


@pytest.fixture(scope="module")
def traj(paper_cfg, paper_robot):
    return _trajectory(paper_cfg, paper_robot)


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_every_png_has_the_expected_size(traj, paper_cfg, tmp_path):
    from matplotlib.image import imread

    from pipeweld.motion.loaded_motion import LoadedMotion
    from pipeweld.sizing.structure import check_structure

    check = check_structure(LoadedMotion(t=traj.t, q=traj.q, dq=traj.dq, ddq=traj.ddq,
                                         effort=traj.dynamics.effort), paper_cfg)
    files = write_diagrams(traj, paper_cfg, tmp_path / "plots", structure=check)
    assert sorted(p.name for p in files) == sorted(f"{n}.png" for n in NAMES + ["structure"])
    for path in files:
        data = path.read_bytes()
        size = JOINT_FIGSIZE if path.name.startswith("joint_") else OVERVIEW_FIGSIZE
        expected = (round(size[0] * DPI), round(size[1] * DPI))
        assert _png_size(data) == expected, path.name
        img = imread(path)
        assert img.shape[:2] == (expected[1], expected[0])
        assert float(np.std(img[..., :3])) > 0.01  # something is drawn, not a blank canvas


@pytest.mark.parametrize("fmt, magic", [("pdf", b"%PDF"), ("svg", b"<svg")])
def test_vector_formats(traj, paper_cfg, fmt, magic):
    from pipeweld.plots.diagrams import joint_figure, joint_series, tip_path_figure
    from pipeweld.plots.rendering import figure_bytes

    for make in (lambda: joint_figure(joint_series(traj, 6, 2.0)),
                 lambda: tip_path_figure(traj, paper_cfg)):
        data = figure_bytes(make(), fmt)
        assert len(data) > 1000 and magic in data[:400]
        assert figure_bytes(make(), fmt) == data  # no creation date, fixed SVG ids


def test_bad_format_and_bad_folder(traj, paper_cfg, tmp_path):
    with pytest.raises(ConfigError, match="--format"):
        render_diagrams(traj, paper_cfg, fmt="jpeg")
    with pytest.raises(OutputPathError):
        write_diagrams(traj, paper_cfg, tmp_path / "missing" / "plots")


def test_renders_without_display_or_pyplot(tmp_path):
    """In a fresh interpreter with no DISPLAY: pyplot is never imported."""
    code = (
        "import sys, numpy as np\n"
        "from types import SimpleNamespace\n"
        "from pipeweld.config.loading import load_config\n"
        "from pipeweld.plots.diagrams import clearance_figure\n"
        "from pipeweld.plots.rendering import figure_bytes\n"
        "cfg = load_config()\n"
        "tr = SimpleNamespace(phi=np.linspace(0, 6, 50), clearance=np.linspace(0.1, 0.2, 50))\n"
        "assert figure_bytes(clearance_figure(tr, cfg))[:4] == b'\\x89PNG'\n"
        "assert 'matplotlib.pyplot' not in sys.modules\n"
    )
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "MPLBACKEND")}
    subprocess.run([sys.executable, "-c", code], check=True, env=env, timeout=120)


def test_weld_job_writes_plots_motors_and_structure(tmp_path):
    """run_weld with plot_format: DIR/plots/, summary.json keys and report.md sections."""
    import json

    from pipeweld.config.loading import load_config
    from pipeweld.weld.weld_job import run_weld
    from pipeweld.weld.weld_outputs import write_weld_outputs

    cfg = load_config(None, {"weld.travel_speed": 0.05, "weld.ramp_time": 3.0})
    result = run_weld(cfg, plot_format="png")
    out = write_weld_outputs(result, tmp_path / "job")
    plots = {p.name for p in (out / "plots").iterdir()}  # other stages may add theirs
    assert plots >= {f"{n}.png" for n in NAMES + ["structure"]}
    assert _png_size((out / "plots" / "joint_q6.png").read_bytes()) == (1200, 900)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["motors"]["joints"]["q2"]["peak_effort"] == pytest.approx(
        summary["q2"]["peak_abs_effort"])
    assert summary["structure"]["outstretched_root_stress_Pa"] == pytest.approx(222e6, rel=0.01)
    assert summary["structure"]["fails_strength"] is True
    assert summary["structure"]["effort_mismatch"] < 1e-6
    report = (out / "report.md").read_text()
    assert "## Motor sizing" in report and "## Structural check of the links" in report
    assert "would break" in report
    # the report's Outputs section lists exactly the files in the folder
    section = report[report.index("## Outputs"):report.index("## Timings")]
    listed = {line.split("`")[1] for line in section.splitlines() if line.startswith("- `")}
    written = {str(p.relative_to(out)) for p in out.rglob("*") if p.is_file()}
    assert listed == written
