"""The paper's weld from Python, one stage at a time (what ``pipeweld weld`` chains).

Run it from anywhere after ``pip install pipeweld``::

    python examples/weld_step_by_step.py            # prints the peaks, opens no viewer
    python examples/weld_step_by_step.py --viewer   # also plays the weld in meshcat

In a notebook, paste the body of :func:`main` cell by cell; ``viewer.jupyter_cell()``
shows the meshcat scene inline.
"""

from __future__ import annotations

import argparse

import numpy as np

import pipeweld as pw


def main(show_viewer: bool = False) -> dict[str, float]:
    """Plan, time and analyse the paper's weld; return the peak joint efforts [N, N·m]."""
    cfg = pw.load_config()  # robot_description/config/paper.yaml, shipped in the wheel
    robot = pw.load_model(cfg)  # xacro -> URDF -> Pinocchio (pw.RobotModel)
    path = pw.plan_weld_path(cfg)  # collision-free joint path q(phi) around the pipe
    law = pw.time_law_from_config(cfg)  # constant tip speed with smooth ramps
    t = law.sample_times(cfg.weld.dt)  # [s]
    joints = pw.joint_trajectory(path.joint_path, law, t)  # q(t), dq(t), ddq(t)
    dyn = pw.trajectory_dynamics(robot, joints.q, joints.dq, joints.ddq)  # RNEA efforts
    peaks = {f"q{k + 1}": float(np.max(np.abs(dyn.effort[:, k]))) for k in range(6)}
    print(f"{cfg.name}: {len(t)} samples over {t[-1]:.1f} s, winding {path.winding}")
    for name, value in peaks.items():
        unit = "N" if name == "q1" else "N·m"
        print(f"  peak |{name} effort| = {value:10.4f} {unit}")
    if show_viewer:
        # In a notebook: viewer = pw.live_viewer(...); viewer.jupyter_cell()
        with pw.live_viewer(cfg, joints.t, joints.q, robot.urdf, speed=60.0) as viewer:
            input(f"open {viewer.url} (Open Controls > Animations); Enter stops the server")
    return peaks


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--viewer", action="store_true", help="play the weld in meshcat")
    main(show_viewer=parser.parse_args().viewer)
