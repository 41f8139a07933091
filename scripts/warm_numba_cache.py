"""Compile the verification loop and the planner's kernels once, after an install.

So that the first weld after an install is not slow.

The compiled RK4 loop (:mod:`pipeweld.simulation.compiled_loop`) is compiled by numba on
its first call and cached on disk (next to the modules, or numba's user cache when that
folder is read-only). ``make demo`` and ``make test`` run this script after installing, so
the compile (several seconds, once per install) happens here, and neither the demo's
stage timings nor the parallel test workers, which would each compile it, pay for it.
The planner's ladder and node kernels (:mod:`pipeweld.planning.ladder_kernels`,
:mod:`pipeweld.planning.node_kernels`) compile on the paper's plan.

Usage: ``python scripts/warm_numba_cache.py`` (prints the seconds it took).
"""

from __future__ import annotations

import time

import numpy as np

from pipeweld.config.loading import load_config
from pipeweld.planning.planner import plan_weld_path
from pipeweld.robot.model import load_model
from pipeweld.simulation.simulator import simulate


def main() -> None:
    """Simulate the paper's arm holding a pose for 20 steps, with and without noise."""
    start = time.perf_counter()
    robot = load_model(load_config())
    q = np.zeros(6)
    q[0] = 3.45  # [m] the plinth at the paper's pipe-centre height

    def hold(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        zeros = np.zeros((len(t), 6))
        return np.tile(q, (len(t), 1)), zeros, zeros

    for noise in (0.0, 1e-6):  # both specialisations the verification uses
        simulate(robot, hold, 0.0, 0.2, dt=0.01, noise_std=noise)
    middle = time.perf_counter()
    plan_weld_path(load_config())  # the planner's kernels
    print(f"compiled the verification loop in {middle - start:.1f} s and the planner's "
          f"kernels in {time.perf_counter() - middle:.1f} s")


if __name__ == "__main__":
    main()
