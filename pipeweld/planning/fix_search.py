"""The nearest change that makes a weld feasible: 1-D searches over one setting each.

For ``pipe.distance``, ``pipe.centre_height`` (within ``robot.plinth_travel``) and
``weld.start_angle``, the setting is scanned over a window bounded by the analytic limits
of :func:`pipeweld.planning.path_checks.check_geometry`, all else kept. A value works when
the planner's geometric pre-check passes and its ladder search finds a grid path
(:func:`search_feasible`); the scan uses a coarse grid (:data:`COARSE_GRID`, bounded
time), the edges of the feasible ranges are then bisected on it, and the edge nearest the
current value is bisected again on the planner's own grid, so that it is where the
planner's search draws it. The recommended value is the last one found to work at that
edge (the search's feasible set may have holes near an edge: grid effects; the smoothing
stage may still refuse a value at the very edge).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.exceptions import ConfigError, InfeasiblePath
from pipeweld.geometry.seam import SeamOf, seam_angles, seam_from_config
from pipeweld.planning.ladder import bottleneck
from pipeweld.planning.path_checks import check_geometry
from pipeweld.planning.pose_free import PoseFreeLimits
from pipeweld.planning.search import build_ladder

#: Grid step of the scan's searches [rad] (the planner's own when that is coarser).
COARSE_GRID = math.radians(8.0)
#: Values scanned per setting, window ends included.
SCAN_POINTS = 9
#: Bisection steps on the nearest edge on the coarse grid; then on the planner's grid down
#: to :data:`TOLERANCE` of the window, in at most MAX_FINE_STEPS (the other edges are given
#: to the scan's resolution).
COARSE_STEPS, MAX_FINE_STEPS = 4, 8
TOLERANCE = 1e-3

#: The window's ends lie this much (relative) inside the pre-check's analytic limits.
NUDGE = 1e-9

#: The settings searched: field, unit.
SETTINGS = (("pipe.distance", "m"), ("pipe.centre_height", "m"), ("weld.start_angle", "rad"))
#: The settings searched for one arc of a procedure: its start is the procedure's, not
#: ``weld.start_angle``.
ARC_SETTINGS = SETTINGS[:2]


def search_feasible(cfg: Config, seam_of: SeamOf = seam_from_config) -> bool:
    """True when the planner's pre-check passes and its ladder search finds a grid path.

    Args:
        cfg: the configuration.
        seam_of: the seam of a configuration (the configured weld's by default).
    """
    seam = seam_of(cfg)
    try:
        check_geometry(cfg, seam, seam_angles(seam, cfg.planner.sample_spacing))
    except InfeasiblePath:
        return False
    ladder = build_ladder(cfg, seam, complete=False)  # only the feasible nodes count
    for grid in ladder.branches:
        for k in ladder.windings:
            allowed = grid.allowed(k)
            if not allowed.any(axis=1).all():
                continue
            cost = np.where(allowed, np.float32(0.0), np.float32(np.inf))
            if np.isfinite(bottleneck(cost, ladder.edges.gather, grid.routes).value):
                return True
    return False


@dataclass(frozen=True)
class FeasibleRange:
    """A range of a setting in which the planner's search finds a path.

    Attributes:
        low: lowest value found to work.
        high: highest value found to work.
        below: the value just below ``low`` found not to work (None: the window's end).
        above: the value just above ``high`` found not to work (None: the window's end).
    """

    low: float
    high: float
    below: float | None
    above: float | None


@dataclass(frozen=True)
class SettingFix:
    """The 1-D search over one setting.

    Attributes:
        field: the configuration key, e.g. ``pipe.distance``.
        unit: its unit (m, rad).
        current: its value now.
        window: (low, high) searched.
        ranges: the feasible ranges found, in increasing order.
        nearest: the recommended value nearest ``current`` (None: none found).
        fine_edge: True when the nearest edge was bisected on the planner's own grid.
        evaluations: searches run.
        seconds: wall time of the search [s].
    """

    field: str
    unit: str
    current: float
    window: tuple[float, float]
    ranges: tuple[FeasibleRange, ...]
    nearest: float | None
    fine_edge: bool
    evaluations: int
    seconds: float

    @property
    def relative_change(self) -> float:
        """|nearest - current| / window width (inf when nothing works)."""
        if self.nearest is None:
            return math.inf
        return abs(self.nearest - self.current) / max(self.window[1] - self.window[0], 1e-12)


def search_window(cfg: Config, field: str,
                  seam_of: SeamOf = seam_from_config) -> tuple[float, float] | None:
    """The window scanned for ``field``: the analytic limits of the planner's pre-check.

    Those are :class:`pipeweld.planning.pose_free.PoseFreeLimits` solved for the field,
    at the wrist radius of the seam ``seam_of(cfg)``.
    """
    wrist = seam_of(cfg).wrist_radius
    limits = PoseFreeLimits.of(cfg)
    if field == "pipe.distance":
        lo = cfg.pipe.radius + limits.pipe_gap
        if limits.column_x is not None:
            lo = max(lo, wrist + limits.column_x)
        hi = min(limits.reach - wrist, 1e3)
        lo = max(lo, 0.01)
    elif field == "pipe.centre_height":
        travel_lo, travel_hi = cfg.robot.plinth_travel
        floor = wrist + limits.floor_z
        lo, hi = max(travel_lo, floor, cfg.pipe.radius * (1.0 + 1e-9)), travel_hi
    else:
        now = cfg.weld.start_angle
        lo, hi = now - math.pi, now + math.pi * (1.0 - 2.0 / SCAN_POINTS)
    if field != "weld.start_angle":  # a hair inside the limits, which float rounding may miss
        lo, hi = lo + NUDGE * max(abs(lo), 1.0), hi - NUDGE * max(abs(hi), 1.0)
    return (lo, hi) if hi > lo else None


class _Oracle:
    """``search_feasible`` of ``cfg`` with one setting changed; counts its calls."""

    def __init__(self, cfg: Config, field: str, grid_step: float,
                 seam_of: SeamOf = seam_from_config) -> None:
        self.cfg = cfg.replace(**{"planner.grid_step": grid_step})
        self.field = field
        self.seam_of = seam_of
        self.calls = 0

    def __call__(self, value: float) -> bool:
        self.calls += 1
        try:
            cfg = self.cfg.replace(**{self.field: float(value)})
        except ConfigError:
            return False
        return search_feasible(cfg, self.seam_of)


def _bisect(works: Callable[[float], bool], inside: float, outside: float,
            steps: int) -> tuple[float, float]:
    for _ in range(steps):
        mid = 0.5 * (inside + outside)
        inside, outside = (mid, outside) if works(mid) else (inside, mid)
    return inside, outside


def _scan_ranges(works: _Oracle, values: np.ndarray) -> list[FeasibleRange]:
    """The runs of scanned values that work; each edge bracketed by its scan neighbour."""
    ok = [works(v) for v in values]
    ranges = []
    for i, good in enumerate(ok):
        if not good or (i > 0 and ok[i - 1]):
            continue
        j = i
        while j + 1 < len(values) and ok[j + 1]:
            j += 1
        below = float(values[i - 1]) if i > 0 else None
        above = float(values[j + 1]) if j < len(values) - 1 else None
        ranges.append(FeasibleRange(float(values[i]), float(values[j]), below, above))
    return ranges


def _nearest_edge(ranges: list[FeasibleRange], current: float) -> tuple[int, str] | None:
    """(range index, 'low' or 'high') of the edge nearest ``current``."""
    best = None
    for i, r in enumerate(ranges):
        for side, value in (("low", r.low), ("high", r.high)):
            d = abs(value - current)
            if best is None or d < best[0]:
                best = (d, i, side)
    return None if best is None else (best[1], best[2])


def _bisect_edge(works: _Oracle, r: FeasibleRange, side: str, steps: int) -> FeasibleRange:
    """``r`` with its edge ``side`` bisected ``steps`` times between inside and outside."""
    if side == "low":
        if r.below is None:  # the window's end, an analytic limit
            return r
        low, below = _bisect(works, r.low, r.below, steps)
        return FeasibleRange(low, r.high, below, r.above)
    if r.above is None:
        return r
    high, above = _bisect(works, r.high, r.above, steps)
    return FeasibleRange(r.low, high, r.below, above)


def _refine(fine: _Oracle, r: FeasibleRange, side: str, current: float,
            window: tuple[float, float]) -> FeasibleRange:
    """Bisect the edge ``side`` of ``r`` again on the planner's grid, toward ``current``.

    When the planner's grid works at the coarse search's outside value, the edge lies
    between that value and ``current`` (which the planner refused; or the window's end, an
    analytic limit, when nearer). Bisection stops at a bracket of :data:`TOLERANCE` of the
    window (or after :data:`MAX_FINE_STEPS`).
    """
    outside = r.below if side == "low" else r.above
    if outside is None:  # the window's end, an analytic limit
        return r
    inside = r.low if side == "low" else r.high
    if fine(outside):
        inside, outside = outside, float(np.clip(current, *window))
    tolerance = TOLERANCE * (window[1] - window[0])
    steps = min(MAX_FINE_STEPS, max(1, math.ceil(math.log2(abs(outside - inside) / tolerance))))
    inside, outside = _bisect(fine, inside, outside, steps)
    if side == "low":
        return FeasibleRange(inside, r.high, outside, r.above)
    return FeasibleRange(r.low, inside, r.below, outside)


def _recommend(r: FeasibleRange, side: str) -> float:
    """The value at edge ``side`` of ``r``: the last one the search found to work."""
    return r.low if side == "low" else r.high


def current_value(cfg: Config, field: str) -> float:
    """The value of a searched setting in ``cfg``."""
    section, name = field.split(".")
    return float(getattr(getattr(cfg, section), name))


def search_setting(cfg: Config, field: str, unit: str,
                   seam_of: SeamOf = seam_from_config) -> SettingFix:
    """Scan one setting on the coarse grid and bisect the feasible ranges' edges."""
    start = time.perf_counter()
    current = current_value(cfg, field)
    window = search_window(cfg, field, seam_of)
    coarse = _Oracle(cfg, field, max(COARSE_GRID, cfg.planner.grid_step), seam_of)
    ranges: list[FeasibleRange] = []
    nearest = None
    if window is not None:
        ranges = _scan_ranges(coarse, np.linspace(window[0], window[1], SCAN_POINTS))
        inside = any(r.low <= current <= r.high for r in ranges)
        edge = None if inside else _nearest_edge(ranges, current)
        if edge is not None:
            i, side = edge
            ranges[i] = _bisect_edge(coarse, ranges[i], side, COARSE_STEPS)
            nearest = _recommend(ranges[i], side)
    return SettingFix(
        field=field,
        unit=unit,
        current=current,
        window=window if window is not None else (current, current),
        ranges=tuple(ranges),
        nearest=nearest,
        fine_edge=False,
        evaluations=coarse.calls,
        seconds=time.perf_counter() - start,
    )


def search_fixes(cfg: Config, seam_of: SeamOf | None = None) -> tuple[SettingFix, ...]:
    """The 1-D searches of :data:`SETTINGS`, or of :data:`ARC_SETTINGS` for an arc.

    The one needing the least relative change has its nearest edge bisected again on the
    planner's own grid.

    Args:
        cfg: the refused configuration.
        seam_of: the refused arc's seam as a function of the configuration (one pass
            of a procedure); ``None`` is the configured weld's.
    """
    settings = SETTINGS if seam_of is None else ARC_SETTINGS
    seam_of = seam_from_config if seam_of is None else seam_of
    first = [search_setting(cfg, f, u, seam_of) for f, u in settings]
    best = min(range(len(first)), key=lambda i: first[i].relative_change)
    if first[best].nearest is None:
        return tuple(first)
    again = refine_nearest(cfg, first[best], seam_of)
    return tuple(again if i == best else f for i, f in enumerate(first))


def refine_nearest(cfg: Config, fix: SettingFix,
                   seam_of: SeamOf = seam_from_config) -> SettingFix:
    """``fix`` with its nearest edge bisected again on the planner's own grid."""
    start = time.perf_counter()
    fine = _Oracle(cfg, fix.field, cfg.planner.grid_step, seam_of)
    ranges = list(fix.ranges)
    edge = _nearest_edge(ranges, fix.current)
    if edge is None:
        return fix
    i, side = edge
    ranges[i] = _refine(fine, ranges[i], side, fix.current, fix.window)
    return SettingFix(
        field=fix.field, unit=fix.unit, current=fix.current, window=fix.window,
        ranges=tuple(ranges), nearest=_recommend(ranges[i], side), fine_edge=True,
        evaluations=fix.evaluations + fine.calls, seconds=fix.seconds + time.perf_counter() - start,
    )
