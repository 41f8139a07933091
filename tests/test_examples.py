"""The examples/ scripts run end to end, and agree with the weld job they spell out."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin

from pipeweld.motion.time_law import time_law_from_config
from pipeweld.motion.trajectory import joint_trajectory

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _load(name: str):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_step_by_step_example_equals_rnea_on_the_planned_weld(paper_cfg, paper_plan, paper_robot):
    """The notebook chain's peak efforts equal pin.rnea, sample by sample, on the same weld."""
    peaks = _load("weld_step_by_step").main(show_viewer=False)
    law = time_law_from_config(paper_cfg)
    joints = joint_trajectory(paper_plan.joint_path, law, law.sample_times(paper_cfg.weld.dt))
    model = paper_robot.model
    data = model.createData()
    rnea = np.array([pin.rnea(model, data, q, v, a)
                     for q, v, a in zip(joints.q, joints.dq, joints.ddq, strict=True)])
    np.testing.assert_allclose([peaks[f"q{k + 1}"] for k in range(6)],
                               np.max(np.abs(rnea), axis=0), rtol=1e-12)
    # The least-torque weld: within 10 % of the best continuous grid path's 32.8 N·m (the
    # clearance planner before issue 13 needed 89.25 N·m).
    assert 31.0 < peaks["q2"] < 1.10 * 32.8


def test_step_by_step_example_runs_as_a_script(tmp_path):
    out = subprocess.run([sys.executable, str(EXAMPLES / "weld_step_by_step.py")],
                         capture_output=True, text=True, cwd=tmp_path, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "peak |q2 effort|" in out.stdout
