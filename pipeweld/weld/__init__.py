"""The weld job, a sibling of the cycle, design and sweep jobs.

:mod:`~pipeweld.weld.weld_job` plans the path, times it, computes the joint
trajectories, the dynamics, the motor sizing, the structure check and the
verification, and writes the output folder.
"""

__all__ = [
    "weld_job",
]
