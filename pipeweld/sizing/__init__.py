"""Sizing of the arm: stepper motors, link section loads, beams and the structural check.

Layer 6 of the package: it may import the base modules and every layer from geometry
to motion.
"""

__all__ = [
    "actuator_selection",
    "beams",
    "link_loads",
    "motors",
    "mounted_motors",
    "out_of_plane",
    "profile_selection",
    "section_sizing",
    "structural_limits",
    "structure",
]
