"""One point of a sweep: the weld job without its files, reduced to one table row.

:func:`run_point` builds the point's configuration, runs
:func:`pipeweld.weld.weld_job.run_weld` on it (plan, time law, dynamics, motor sizing, structural
check; no verification, no diagrams, no animation) with the robot model from a
:class:`ModelCache`, and returns the row (:data:`RESULT_COLUMNS`) with the robot URDF
when asked. It never raises for a point: a configuration the checks refuse, a seam the
planner cannot follow, and any other exception each become a row that says so.
"""

from __future__ import annotations

import hashlib
import threading
import time
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, cast

from pipeweld.config.job_config import Config, config_from_dict
from pipeweld.exceptions import ConfigError, InfeasiblePath
from pipeweld.outputs.json_value import JsonObject, finite_or_none
from pipeweld.parallel.dask_client import error_text
from pipeweld.reports.weld_report import joint_entries
from pipeweld.robot.description import TIP_FRAME, render_robot_urdf
from pipeweld.robot.model import RobotModel, build_model
from pipeweld.weld.weld_job import run_weld
from pipeweld.weld.weld_result import WeldResult

if TYPE_CHECKING:
    import pinocchio as pin

    from pipeweld.planning.planner import WeldPath

#: One table cell of sweep.csv / sweep.parquet: a column's value at a point (None: missing).
Cell = str | int | float | bool | None
#: One row of the sweep's table, keyed by column name.
Row = dict[str, Cell]

#: Reasons a point is not feasible besides summary.json's checks (``pipe_clearance``,
#: ``effort_limit``, ...): the configuration refuses the combination, the planner
#: finds no path, or the point raised.
REASON_CONFIG = "config"
REASON_PLANNER = "planner"
REASON_ERROR = "error"
#: Most Pinocchio models one worker keeps (least recently used dropped first).
CACHE_SIZE = 64

#: The result columns of a row after the point's index, digest and axis inputs, with
#: their kind (``bool``, ``int``, ``float``, ``str``); a missing value is None (null).
#: ``torque_bound_q2`` is the least peak |tau2| of any continuous path on the planner's
#: grid (:mod:`pipeweld.planning.torque_bound`) and ``torque_ratio`` the peak |tau2| of
#: the timed trajectory over it.
RESULT_COLUMNS: tuple[tuple[str, str], ...] = (
    ("feasible", "bool"),
    ("reason", "str"),
    ("reason_text", "str"),
    ("min_clearance", "float"),
    ("min_floor_clearance", "float"),
    ("min_plinth_clearance", "float"),
    ("path_min_clearance", "float"),
    *((f"peak_effort_q{j}", "float") for j in range(1, 7)),
    ("torque_bound_q2", "float"),
    ("torque_ratio", "float"),
    ("branch", "str"),
    ("plinth_height", "float"),
    *((f"motor_q{j}", "str") for j in range(1, 7)),
    ("motors_fit", "bool"),
    ("min_safety_factor", "float"),
    ("peak_tip_deflection", "float"),
    ("structure_ok", "bool"),
    ("structure_verdict", "str"),
    ("error", "str"),
    ("seconds", "float"),
)


class ModelCache:
    """The robot models one worker has built, keyed by the digest of their URDF text.

    Rendering a URDF (xacro) is cheap next to a plan; building its Pinocchio model is
    done once per distinct robot. xacro keeps global state, so a worker runs one point
    at a time: :attr:`lock` is held around each point.
    """

    def __init__(self, size: int = CACHE_SIZE) -> None:
        self.size = size
        self.lock = threading.Lock()
        self.hits = 0
        self.misses = 0
        self._models: OrderedDict[str, pin.Model] = OrderedDict()

    def robot(self, cfg: Config) -> RobotModel:
        """The robot model of ``cfg``, its Pinocchio model reused when already built."""
        urdf = render_robot_urdf(cfg)
        key = hashlib.sha256(urdf.encode("utf-8")).hexdigest()
        model = self._models.get(key)
        if model is None:
            self.misses += 1
            model = build_model(urdf)
            self._models[key] = model
            while len(self._models) > self.size:
                self._models.popitem(last=False)
        else:
            self.hits += 1
            self._models.move_to_end(key)
        return RobotModel(cfg=cfg, urdf=urdf, model=model, tip_frame_id=model.getFrameId(TIP_FRAME))


@dataclass(frozen=True)
class PointTask:
    """What a worker needs to run one point.

    Attributes:
        index: the point's number.
        digest: the digest of ``data`` (:func:`pipeweld.sweep.points.data_digest`).
        inputs: the point's axis values as table cells, keyed by column name.
        data: the configuration data.
        name: the configuration's name.
        urdf: whether to return the robot URDF of a feasible point.
    """

    index: int
    digest: str
    inputs: Row
    data: JsonObject
    name: str
    urdf: bool = False


def row_index(row: Row) -> int:
    """A row's point number (every row has one: :func:`empty_row` sets it)."""
    return int(cast(int, row["index"]))


def empty_row(task: PointTask) -> Row:
    """The row of ``task`` with every result column missing."""
    row: Row = {"index": task.index, "digest": task.digest, **task.inputs}
    row.update({name: None for name, _ in RESULT_COLUMNS})
    return row


def failed_row(task: PointTask, reason: str, text: str, error: str = "") -> Row:
    """The row of a point that did not reach the dynamics: why, in a word and a line."""
    row = empty_row(task)
    row.update(feasible=False, reason=reason, reason_text=text, error=error)
    return row


def _result_row(task: PointTask, result: WeldResult) -> Row:
    """The row of a point the weld job ran through."""
    s = result.summary
    reasons = s["reasons"]
    structure = result.structure
    fails = [w for w, bad in (("strength", structure.fails_strength),
                               ("deflection", structure.fails_deflection),
                               ("stability", structure.fails_stability)) if bad]
    row = empty_row(task)
    row.update(
        feasible=bool(s["feasible"]),
        reason="" if s["feasible"] else (reasons[0]["check"] if reasons else "not_feasible"),
        reason_text="; ".join(r["message"] for r in reasons),
        min_clearance=finite_or_none(s["min_clearance"]),
        min_floor_clearance=finite_or_none(s["min_floor_clearance"]),
        min_plinth_clearance=finite_or_none(s["min_plinth_clearance"]),
        path_min_clearance=finite_or_none(result.path.min_fine_clearance),
        branch=str(s["branch"]),
        plinth_height=finite_or_none(s["plinth_height"]),
        motors_fit=bool(result.motors.all_fit),
        min_safety_factor=finite_or_none(min(float(v) for v in structure.safety_factor)),
        peak_tip_deflection=finite_or_none(structure.peak_tip_deflection),
        structure_ok=not fails,
        structure_verdict="ok" if not fails else "fails " + ", ".join(fails),
        error="",
    )
    bound = s.get("torque_bound")  # None: a path without a search ladder has no bounds
    row["torque_bound_q2"] = None if bound is None else finite_or_none(bound["continuous"][0])
    row["torque_ratio"] = None if bound is None else finite_or_none(bound["ratio_to_continuous"][0])
    for j, joint in enumerate(joint_entries(s), start=1):
        row[f"peak_effort_q{j}"] = finite_or_none(joint["peak_abs_effort"])
        row[f"motor_q{j}"] = result.motors.joints[j - 1].motor or ""
    return row


def run_point(
    task: PointTask, cache: ModelCache, plan: Callable[[Config], WeldPath] | None = None
) -> tuple[Row, str | None]:
    """Run one point; return its row and, when asked and feasible, its robot URDF.

    Args:
        task: the point.
        cache: the worker's models.
        plan: the planner (``None``: :func:`pipeweld.planning.planner.plan_weld_path`).

    Returns:
        (row, urdf): the row has every column of :data:`RESULT_COLUMNS`; ``seconds``
        is the wall time of the point [s].
    """
    start = time.perf_counter()
    urdf = None
    with cache.lock:
        try:
            cfg = config_from_dict(task.data, name=task.name)
            result = run_weld(cfg, plan=plan, load_robot=cache.robot)
            row = _result_row(task, result)
            if task.urdf and row["feasible"]:
                urdf = result.robot_urdf
        except ConfigError as exc:
            row = failed_row(task, REASON_CONFIG, str(exc))
        except InfeasiblePath as exc:
            row = failed_row(task, REASON_PLANNER, str(exc))
        except Exception as exc:  # a point that raises is a row, never a crashed sweep
            row = failed_row(task, REASON_ERROR, error_text(exc), error_text(exc))
    row["seconds"] = time.perf_counter() - start
    return row, urdf
