"""Rigid-body dynamics: Pinocchio RNEA/ABA/CRBA and the hand-coded Newton-Euler recursion.

Layer 3 of the package: it may import the base modules and geometry, robot.
"""

__all__ = [
    "chain",
    "newton_euler",
    "planar_effort",
    "rigid_body",
]
