"""Figures: the work cell drawn with arm poses, and the paper's diagrams per joint.

Layer 8 of the package (beside reports, plots and animation, which do not import each
other): it may import the base modules and every layer from geometry to simulation.
"""

__all__ = [
    "axes",
    "best_arm",
    "closest_poses",
    "convergence",
    "diagrams",
    "figure_pool",
    "groove_outline",
    "pareto",
    "phase_timeline",
    "procedure_plots",
    "rendering",
    "sweep_maps",
    "verification_plot",
    "workcell",
]
