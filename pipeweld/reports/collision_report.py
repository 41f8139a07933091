"""The 3-D collision check's report.md section, from the ``collision_3d`` key of summary.json.

The key itself is :meth:`pipeweld.robot.collision.CollisionCheck.to_dict`; why a failed
check makes the weld infeasible is :func:`pipeweld.reports.feasibility.collision_reasons`.
"""

from __future__ import annotations

import math
from typing import Any

#: The report.md heading of the section.
HEADING = "3-D collision check (coal)"


def collision_report(collision: dict[str, Any]) -> str:
    """The section's markdown body: the verdict, then one table row per pair.

    Args:
        collision: the ``collision_3d`` key of summary.json.
    """
    c = collision
    failing = sum(1 for p in c["pairs"] if not p["ok"])
    verdict = (
        "**0 contacts**, and every pair keeps its margin"
        if c["ok"]
        else f"**{c['contacts']} contacts** (pair-samples) and **{failing} of "
        f"{len(c['pairs'])} pairs** in contact or below their margin"
    )
    lines = [
        f"coal's exact distances between the workcell.urdf collision bodies at every one of the "
        f"{c['samples']} samples of trajectory.csv: {verdict}. Distances are between body "
        "surfaces (negative: penetration depth); the time and seam angle are those of the "
        "closest sample.",
    ]
    if c["missing_bodies"]:
        lines += ["", f"Not in the URDF, so not checked: {', '.join(c['missing_bodies'])}."]
    lines += [
        "",
        "| pair | min distance | margin | margin from | at t | at seam angle "
        "| contacts | below margin | ok |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for p in c["pairs"]:
        ok = "yes" if p["ok"] else "**no**"
        lines.append(
            f"| {p['a']} – {p['b']} | {p['min_distance'] * 1000.0:.2f} mm "
            f"| {p['margin'] * 1000.0:.3g} mm | {p['margin_source']} | {p['time']:.1f} s "
            f"| {math.degrees(p['phi']):.1f} deg | {p['contacts']} | {p['below_margin']} "
            f"| {ok} |"
        )
    return "\n".join(lines)
