"""The robot description: xacro -> URDF -> Pinocchio model, and its 3-D collision check.

Also the visual geometry and the reference arms; the collision check (coal, through
Pinocchio) measures the workcell URDF's bodies over a trajectory.

Layer 2 of the package: it may import the base modules and geometry.
"""

__all__ = [
    "batch_placements",
    "collision",
    "collision_bounds",
    "collision_pairs",
    "description",
    "link_sections",
    "mass_properties",
    "model",
    "reference_arms",
    "visual_geometry",
]
