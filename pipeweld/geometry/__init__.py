"""Geometry of the weld cell: planar kinematics, closed-form IK, clearances, the seam.

Layer 1 of the package: it may import the base modules.
"""

__all__ = [
    "clearance",
    "construction",
    "ik",
    "kinematics",
    "seam",
]
