"""``pipeweld design``: a fixed-point sizing loop that picks the arm's parts.

Above the weld job and below the sweep: it plans and sizes with the layers below,
and a sweep may run it at each point. Its stages: the parts a round mounts
(:mod:`~pipeweld.design.parts_choice`), one round's plan and sizing
(:mod:`~pipeweld.design.evaluation`), the loop itself
(:mod:`~pipeweld.design.fixed_point`), the link-length search
(:mod:`~pipeweld.design.length_scale`), the bill of materials
(:mod:`~pipeweld.design.bom`), the report's columns (:mod:`~pipeweld.design.columns`)
and text (:mod:`~pipeweld.design.design_report`), the keys of design.json
(:mod:`~pipeweld.design.summary_types`), the picture of both arms at their worst poses
(:mod:`~pipeweld.design.arm_picture`),
the catalogues refused up front when one offers a slot no part
(:mod:`~pipeweld.design.catalogue_check`) and the job that writes the folder
(:mod:`~pipeweld.design.design_job`). ``--optimize``:
the variables (:mod:`~pipeweld.design.search_space`), the cheap screen
(:mod:`~pipeweld.design.screen`), one candidate (:mod:`~pipeweld.design.candidate`), the
Optuna search (:mod:`~pipeweld.design.optimizer`), history.csv and history.parquet
(:mod:`~pipeweld.design.history`), a design's price and least safety margin
(:mod:`~pipeweld.design.merit`), the Pareto front over mass and price
(:mod:`~pipeweld.design.pareto`) and its job (:mod:`~pipeweld.design.optimize_job`).
"""

__all__ = [
    "arm_picture",
    "bom",
    "candidate",
    "catalogue_check",
    "columns",
    "design_job",
    "design_report",
    "evaluation",
    "fixed_point",
    "history",
    "length_scale",
    "merit",
    "optimize_job",
    "optimizer",
    "pareto",
    "parts_choice",
    "screen",
    "search_space",
    "summary_types",
]
