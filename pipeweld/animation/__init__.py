"""The meshcat animation of the weld: frames, the scene, an HTML page, a live viewer.

Layer 8 of the package (beside reports, plots and animation, which do not import each
other): it may import the base modules and every layer from geometry to simulation.
"""

__all__ = [
    "frames",
    "html_page",
    "keyframes",
    "live_server",
    "scene",
]
