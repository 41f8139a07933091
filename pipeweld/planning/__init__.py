"""The weld-path planner: ladder search over the free angles, C2 smoothing, path checks.

Layer 4 of the package: it may import the base modules and geometry, robot, dynamics.
"""

__all__ = [
    "binding",
    "continuity",
    "diagnosis",
    "fix_search",
    "geometry_gaps",
    "grouped_difference",
    "ladder",
    "ladder_kernels",
    "node_kernels",
    "nodes",
    "path_checks",
    "planner",
    "pose_free",
    "requirements",
    "search",
    "smoothing",
    "torque_bound",
    "window",
]
