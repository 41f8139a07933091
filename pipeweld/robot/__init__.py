"""The robot description: xacro -> URDF -> Pinocchio model, visual geometry, reference arms.

Layer 2 of the package: it may import the base modules and geometry.
"""

__all__ = [
    "description",
    "model",
    "reference_arms",
    "visual_geometry",
]
