"""A diagnosis of a weld the planner refuses: where, what binds, and what to change.

:func:`diagnose` takes the configuration and the planner's
:class:`~pipeweld.exceptions.InfeasiblePath` and answers the user's next question with
numbers (pure: no file is touched):

* **where**: the seam intervals with no feasible arm pose on the planner's node grid
  (:mod:`pipeweld.planning.binding`), or, when every rung has poses, the interval
  between the last rung the ladder's paths reached and the rung where they died
  (:mod:`pipeweld.planning.continuity`);
* **what binds**: the constraint whose removal, all others kept, gives back the most
  poses (or restores a path), a pair when none alone does, the joint-rate limit with the
  ``planner.max_joint_rate`` that would be needed;
* **what to change**: the ranges of ``pipe.distance``, ``pipe.centre_height`` and
  ``weld.start_angle`` that work, by 1-D searches (:mod:`pipeweld.planning.fix_search`);
* **the closest poses** at the failing seam angle, for the picture.

It does not slow the planner down: it runs only after a refusal.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from pipeweld.config.job_config import Config
from pipeweld.exceptions import InfeasiblePath
from pipeweld.geometry.seam import Seam, SeamOf, seam_angles, seam_from_config
from pipeweld.planning.binding import (
    ClosestPose,
    RungCounts,
    SeamGap,
    binding_constraint,
    binding_pair,
    closest_poses,
    infeasible_intervals,
    rung_counts,
)
from pipeweld.planning.continuity import ContinuityFailure, continuity_failure
from pipeweld.planning.fix_search import SettingFix, search_fixes
from pipeweld.planning.geometry_gaps import geometry_gaps
from pipeweld.planning.path_checks import check_geometry
from pipeweld.planning.search import RUNG_STEPS, grid_count

#: What the diagnosis found, by the stage at which the weld fails.
KINDS = ("no feasible pose", "no continuous path", "smoothed path fails")

#: Words of a refusal's reason -> the constraint it names (for refusals without a grid gap).
_REASON_WORDS = (
    ("reach", "reach"), ("fold", "reach"), ("singularity", "singularity"),
    ("column", "bodies"), ("share a plane", "bodies"), ("floor", "floor"), ("pipe", "pipe"),
    ("too fast", "joint rate"), ("joint limit", "joint limit"), ("wound", "pipe"),
)  # fmt: skip


@dataclass(frozen=True)
class SeamInterval:
    """A seam interval the weld cannot follow, and what binds there.

    Attributes:
        phi_from: first failing seam angle found [rad] (weld order).
        phi_to: last failing seam angle found [rad].
        last_ok: the seam angle before it where the arm still has a way [rad], or None.
        next_ok: the seam angle after it where it has one again [rad], or None.
        binding: the binding constraint, two when only a pair gives poses back, () when
            no pair does; names of
            :data:`pipeweld.planning.requirements.requirement_set.NODE_CONSTRAINTS` or
            ``joint rate``, ``joint limit``, ``continuity``.
        given_back: poses each constraint's removal gives back in the interval (and each
            pair's, when needed).
        pair: for ``bodies``, the two bodies that bind (e.g. ``column and link6``).
    """

    phi_from: float
    phi_to: float
    last_ok: float | None
    next_ok: float | None
    binding: tuple[str, ...]
    given_back: dict[str, int]
    pair: str | None = None


@dataclass(frozen=True)
class Diagnosis:
    """Why the weld is infeasible and the nearest changes that make it feasible.

    Attributes:
        reason: the planner's refusal, one line.
        kind: one of :data:`KINDS`.
        intervals: the seam intervals that fail, in weld order.
        continuity: for ``no continuous path``, where the paths died and whether the
            joint rate binds (with the rate needed); else None.
        phi_shown: seam angle of the closest poses [rad].
        closest: the poses at ``phi_shown`` that come closest to feasible, closest first.
        fixes: the 1-D searches of ``pipe.distance``, ``pipe.centre_height``,
            ``weld.start_angle``.
        grid_step: the planner's grid step the intervals were found on [rad].
        seconds: wall time of the whole diagnosis [s].
        search_seconds: of that, the 1-D searches [s].
        seam: the seam diagnosed (the configured weld's, or one arc of a procedure).
    """

    reason: str
    kind: str
    intervals: tuple[SeamInterval, ...]
    continuity: ContinuityFailure | None
    phi_shown: float
    closest: tuple[ClosestPose, ...]
    fixes: tuple[SettingFix, ...]
    grid_step: float
    seconds: float
    search_seconds: float
    seam: Seam | None = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"diagnosis kind {self.kind!r} is not one of {KINDS}")
        if not self.intervals:
            raise ValueError("a diagnosis names at least one seam interval")
        for fix in self.fixes:
            if fix.nearest is not None and not any(
                r.low <= fix.nearest <= r.high for r in fix.ranges
            ):
                raise ValueError(f"{fix.field}: the nearest value is in no feasible range")

    @property
    def best_fix(self) -> SettingFix | None:
        """The setting whose nearest working value is the least change (of its window)."""
        found = [f for f in self.fixes if f.nearest is not None]
        return min(found, key=lambda f: f.relative_change) if found else None


def _constraint_of(reason: str) -> str:
    low = reason.lower()
    for word, name in _REASON_WORDS:
        if word in low:
            return name
    return "continuity"


def _gap_interval(cfg: Config, seam: Seam, counts: RungCounts, gap: SeamGap) -> SeamInterval:
    binding, given = binding_constraint(counts, gap.rungs)
    pair = None
    if "bodies" in binding:
        pair = binding_pair(cfg, seam, float(counts.phi[gap.rungs[len(gap.rungs) // 2]]))
    return SeamInterval(
        gap.phi_from, gap.phi_to, gap.last_feasible, gap.next_feasible, binding, given, pair
    )


def _shown_gap(gaps: list[SeamGap], counts: RungCounts, phi: float | None) -> float:
    """The middle rung of the gap holding the refusal's seam angle (else of the first)."""
    chosen = gaps[0]
    for gap in gaps:
        lo, hi = sorted((gap.phi_from, gap.phi_to))
        if phi is not None and lo - 1e-9 <= phi <= hi + 1e-9:
            chosen = gap
            break
    return float(counts.phi[chosen.rungs[len(chosen.rungs) // 2]])


def _geometry_intervals(
    cfg: Config, seam: Seam, pre: InfeasiblePath
) -> tuple[tuple[SeamInterval, ...], float]:
    """The pre-check's failing intervals, the refused condition's first; the angle shown."""
    name = _constraint_of(pre.reason)
    gaps = sorted(geometry_gaps(cfg, seam), key=lambda g: g.constraint != name)
    if not gaps:  # pragma: no cover - the pre-check refused, so a condition fails
        phi = float(pre.phi if pre.phi is not None else seam.phi_start)
        return (SeamInterval(phi, phi, None, None, (name,), {}),), phi
    intervals = tuple(
        SeamInterval(g.phi_from, g.phi_to, g.last_ok, g.next_ok, (g.constraint,), {}, g.pair)
        for g in gaps
    )
    first = gaps[0]
    shown = pre.phi if pre.phi is not None else 0.5 * (first.phi_from + first.phi_to)
    for g in gaps:
        lo, hi = sorted((g.phi_from, g.phi_to))
        if g.constraint == name and lo - 1e-9 <= shown <= hi + 1e-9:
            break
    else:
        shown = 0.5 * (first.phi_from + first.phi_to)
    return intervals, float(shown)


def _precheck(cfg: Config, seam: Seam) -> InfeasiblePath | None:
    try:
        check_geometry(cfg, seam, seam_angles(seam, cfg.planner.sample_spacing))
    except InfeasiblePath as exc:
        return exc
    return None


def _without_gap(
    cfg: Config, seam: Seam, failure: InfeasiblePath
) -> tuple[str, SeamInterval, ContinuityFailure | None, float]:
    """kind, interval, continuity and shown angle when every rung has feasible poses."""
    cont = continuity_failure(cfg, seam)
    if cont is not None:
        if cont.rate_binds:
            binding: tuple[str, ...] = ("joint rate",)
        else:
            binding = (cont.constraint or "continuity",)
        interval = SeamInterval(cont.phi_reached, cont.phi_died, cont.phi_reached, None,
                                binding, {})
        return "no continuous path", interval, cont, cont.phi_died
    phi = float(failure.phi if failure.phi is not None else seam.phi_start)
    interval = SeamInterval(phi, phi, None, None, (_constraint_of(failure.reason),), {})
    return "smoothed path fails", interval, None, phi


def diagnose(cfg: Config, failure: InfeasiblePath, seam_of: SeamOf | None = None) -> Diagnosis:
    """Diagnose the planner's refusal ``failure`` of ``cfg``.

    Args:
        cfg: the configuration the planner refused.
        failure: its refusal.
        seam_of: the refused seam as a function of the configuration, for one arc of a
            procedure; ``None`` is the configured weld's.

    Returns:
        Where the weld fails, what binds there, the nearest working values of the
        searched settings, and the closest poses at the failing seam angle.
    """
    start = time.perf_counter()
    seam = (seam_from_config if seam_of is None else seam_of)(cfg)
    n = grid_count(cfg)
    phi = seam_angles(seam, RUNG_STEPS * 2.0 * math.pi / n)
    pre = _precheck(cfg, seam)
    continuity = None
    also_failed: tuple[str, ...] = ()
    counts = rung_counts(cfg, seam, phi) if pre is None else None
    gaps = infeasible_intervals(cfg, seam, counts) if counts is not None else []
    if pre is not None:  # an analytic limit of the pre-check: pose-independent
        kind = "no feasible pose"
        intervals, shown = _geometry_intervals(cfg, seam, pre)
        also_failed = intervals[0].binding
    elif gaps and counts is not None:
        kind = "no feasible pose"
        intervals = tuple(_gap_interval(cfg, seam, counts, g) for g in gaps)
        shown = _shown_gap(gaps, counts, failure.phi)
    else:
        kind, interval, continuity, shown = _without_gap(cfg, seam, failure)
        intervals = (interval,)
    search_start = time.perf_counter()
    fixes = search_fixes(cfg, seam_of)
    search_seconds = time.perf_counter() - search_start
    closest = tuple(closest_poses(cfg, seam, shown, also_failed=also_failed))
    return Diagnosis(
        reason=str(failure),
        kind=kind,
        intervals=intervals,
        continuity=continuity,
        phi_shown=shown,
        closest=closest,
        fixes=fixes,
        grid_step=2.0 * math.pi / n,
        seconds=time.perf_counter() - start,
        search_seconds=search_seconds,
        seam=seam,
    )

