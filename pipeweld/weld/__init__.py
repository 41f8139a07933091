"""The weld job, a sibling of the cycle, design and sweep jobs, and what every job shares.

:mod:`~pipeweld.weld.weld_job` plans the path, times it, computes the joint
trajectories, the dynamics, the motor sizing, the structure check and the
verification (:mod:`~pipeweld.weld.weld_arcs`: the single weld's arc or a procedure's),
into a :mod:`~pipeweld.weld.weld_result`, whose folder :mod:`~pipeweld.weld.weld_outputs`
makes and writes; :mod:`~pipeweld.weld.plan_job` plans the
path alone (``pipeweld plan``), :mod:`~pipeweld.weld.diagnosis_job` writes a refused
weld's diagnosis, :mod:`~pipeweld.weld.weld_folder` reads a weld folder back and
:mod:`~pipeweld.weld.animate_job` plays it (``pipeweld animate``),
:mod:`~pipeweld.weld.urdf_job` writes the URDFs (``pipeweld urdf``).
Every job runs its stages with :mod:`~pipeweld.weld.stages`, declares its output folder
as a :mod:`~pipeweld.weld.manifest` and writes it with :mod:`~pipeweld.weld.output_folder`.
"""

__all__ = [
    "animate_job",
    "diagnosis_job",
    "manifest",
    "output_folder",
    "plan_job",
    "procedure_job",
    "stages",
    "urdf_job",
    "weld_arcs",
    "weld_folder",
    "weld_job",
    "weld_outputs",
    "weld_result",
]
