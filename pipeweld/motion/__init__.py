"""Motion in time: the seam time law and the timed joint trajectories with their dynamics.

Layer 5 of the package: it may import the base modules and geometry, robot, dynamics, planning.
"""

__all__ = [
    "arc_clock",
    "blended_steps",
    "loaded_motion",
    "repositioning",
    "sector_time_law",
    "time_law",
    "time_series",
    "timed_arcs",
    "trajectory",
]
