"""The 3-D collision check's report.md section, from the check itself.

The ``collision_3d`` key of summary.json is
:meth:`pipeweld.robot.collision.CollisionCheck.to_dict`; why a failed check makes the
weld infeasible is :func:`pipeweld.reports.feasibility.collision_reasons`.
"""

from __future__ import annotations

import math

from pipeweld.robot.collision import CollisionCheck

#: The report.md heading of the section.
HEADING = "3-D collision check (coal)"


def collision_report(check: CollisionCheck) -> str:
    """The section's markdown body: the verdict, then one table row per pair.

    Args:
        check: the 3-D collision check of the weld's samples.
    """
    failing = sum(1 for p in check.pairs if not p.ok)
    verdict = (
        "**0 contacts**, and every pair keeps its margin"
        if check.ok
        else f"**{check.contacts} contacts** (pair-samples) and **{failing} of "
        f"{len(check.pairs)} pairs** in contact or below their margin"
    )
    lines = [
        f"coal's exact distances between the workcell.urdf collision bodies at every one of the "
        f"{check.samples} samples of trajectory.csv: {verdict}. Distances are between body "
        "surfaces (negative: penetration depth); the time and seam angle are those of the "
        "closest sample.",
    ]
    if check.missing:
        lines += ["", f"Not in the URDF, so not checked: {', '.join(check.missing)}."]
    lines += [
        "",
        "| pair | min distance | margin | margin from | at t | at seam angle "
        "| contacts | below margin | ok |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for p in check.pairs:
        ok = "yes" if p.ok else "**no**"
        lines.append(
            f"| {p.a} – {p.b} | {p.min_distance * 1000.0:.2f} mm "
            f"| {p.margin * 1000.0:.3g} mm | {p.margin_source} | {p.time:.1f} s "
            f"| {math.degrees(p.phi):.1f} deg | {p.contacts} | {p.below_margin} "
            f"| {ok} |"
        )
    return "\n".join(lines)
