"""The weld's requirements, one class per module, and their set (:mod:`.requirement_set`).

Layer 4 with the planner (:mod:`pipeweld.planning`): the search, the smoother, the
checks, the diagnosis, the feasibility reasons, the cycle's check and the 3-D pairs all
iterate over the set.
"""

__all__ = [
    "body_pairs",
    "column_clearance",
    "floor_clearance",
    "joint_limits",
    "joint_rate",
    "pipe_clearance",
    "reach",
    "requirement",
    "requirement_set",
    "singularity",
    "torch_clearance",
    "winding",
]
