"""summary.json and report.md sections of the weld job, from the stages' results.

Layer 8 of the package (beside reports, plots and animation, which do not import each
other): it may import the base modules and every layer from geometry to simulation.
"""

__all__ = [
    "collision_report",
    "diagnosis_report",
    "effort_report",
    "feasibility",
    "markdown",
    "motor_report",
    "pass_report",
    "procedure_csv",
    "procedure_report",
    "structure_report",
    "summary_types",
    "verification_report",
    "weld_report",
]
