"""The weld procedure (WPS): clock positions, the groove, the passes' paths and their checks.

Beside :mod:`pipeweld.sizing` in the layers: it may import the base modules and every
layer from geometry to motion. Pure maths on a
:class:`~pipeweld.config.procedure_sections.ProcedureConfig`: :mod:`~pipeweld.procedure.clock`
the clock convention, :mod:`~pipeweld.procedure.groove` the single-V groove and the layer
heights, :mod:`~pipeweld.procedure.pass_paths` each pass's halves and sectors in seam
angle, :mod:`~pipeweld.procedure.procedure_checks` the refusals that need the groove,
:mod:`~pipeweld.procedure.heat_input` the standards' formulas,
:mod:`~pipeweld.procedure.wps_table` every sector timed and
:mod:`~pipeweld.procedure.procedure_summary` the totals.
"""

__all__ = [
    "arc_plans",
    "clock",
    "groove",
    "heat_input",
    "pass_paths",
    "procedure_checks",
    "procedure_summary",
    "wps_table",
]
