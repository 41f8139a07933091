"""The whole weld cycle: park, approach, touch down, weld, lift off, unwind, park (issue 16).

A procedure's passes are welded in turn with the moves between them (issue 26). A layer
between the weld job (whose planner, model and writers it uses) and the sweep.
"""

__all__ = [
    "clearance_check",
    "cycle_job",
    "cycle_report",
    "export_pool",
    "lifted",
    "motor_limits",
    "moves",
    "multipass",
    "plan",
    "samples",
    "verification",
]
