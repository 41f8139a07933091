"""The "Structural check of the links" section of report.md, from a StructureCheck."""

from __future__ import annotations

import math

import numpy as np

from pipeweld.sizing.link_loads import LOADED_LINK_NAMES
from pipeweld.sizing.structure import SMALL_DEFLECTION_RATIO, StructureCheck


def structure_report_markdown(check: StructureCheck) -> str:
    """The "Structural check" section of report.md (a level-2 heading, then the body).

    Args:
        check: the result of :func:`pipeweld.sizing.structure.check_structure`.

    Returns:
        Markdown text: the material and section, a table per link (peak moment, where
        and when, stress, safety factor, deflection, buckling factors), the whole-arm
        deflection, the verdicts and the widths the searches found.
    """
    m = check.material
    lines = [
        "## Structural check of the links",
        "",
        f"Links 2..6: {m.label}, {check.width * 1e3:.1f} x {check.thickness * 1e3:.1f} mm "
        f"(w in the arm plane x t); E = {m.youngs_modulus / 1e9:.3g} GPa, "
        f"{m.strength_kind} {m.strength / 1e6:.4g} MPa. Each link is a beam clamped at "
        "its inner joint, loaded by its own weight and inertia and by the wrench of the "
        "outer links; bending in the arm plane, sigma = |M| c/I + |N|/A, "
        "c = w/2, I = t w^3/12.",
        "",
        "| link | peak M [N·m] | at s [m] | at t [s] | peak stress [MPa] "
        "| safety factor | end deflection [mm] | lateral buckling factor "
        "| Euler buckling factor |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for j, name in enumerate(LOADED_LINK_NAMES):
        lines.append(
            f"| {name} | {check.peak_moment[j]:.4g} | {check.peak_moment_station[j]:.3f} "
            f"| {check.peak_moment_time[j]:.1f} | {check.peak_stress[j] / 1e6:.4g} "
            f"| {check.safety_factor[j]:.3g} | {check.peak_link_deflection[j] * 1e3:.4g} "
            f"| {check.lateral_buckling_factor[j]:.3g} | {check.euler_buckling_factor[j]:.3g} |"
        )
    lines += [
        "",
        f"Whole arm: peak tip deflection {check.peak_tip_deflection * 1e3:.4g} mm "
        f"(at t = {check.peak_tip_deflection_time:.1f} s); it varies by up to "
        f"{check.tip_deflection_range * 1e3:.4g} mm between two moments of the weld (the "
        "part a static calibration cannot remove); "
        f"tool-angle error up to {math.degrees(check.peak_tool_angle_error):.3g} deg. "
        f"Limit: {check.deflection_limit * 1e3:.4g} mm.",
        f"Arm straight out (static, the paper's prototype case): link 2 root stress "
        f"{check.outstretched_root_stress / 1e6:.4g} MPa, tip deflection "
        f"{check.outstretched_tip_deflection * 1e3:.4g} mm. Each link alone, horizontal, "
        "under its own weight (q L^4 / 8EI): "
        + ", ".join(f"{v * 1e3:.0f}" for v in check.self_weight_deflection) + " mm.",
        "",
    ]
    worst = int(np.argmin(check.safety_factor))
    if check.fails_strength:
        broken = [n for n, f in zip(LOADED_LINK_NAMES, check.safety_factor, strict=True) if f < 1.0]
        lines.append(
            f"**FAILS: {', '.join(broken)} would break** (lowest safety factor "
            f"{check.safety_factor[worst]:.3g} on {LOADED_LINK_NAMES[worst]})."
        )
    else:
        lines.append(f"Strength OK: lowest safety factor {check.safety_factor[worst]:.3g} "
                     f"on {LOADED_LINK_NAMES[worst]}.")
    if check.fails_deflection:
        lines.append(
            f"**FAILS: the tip deflection {check.peak_tip_deflection * 1e3:.4g} mm exceeds "
            f"the limit {check.deflection_limit * 1e3:.4g} mm** (the electrode would touch "
            "the pipe or lose the standoff)."
        )
    else:
        lines.append("Deflection OK: within the limit.")
    if check.fails_stability:
        lb = float(np.min(check.lateral_buckling_factor))
        eb = float(np.min(check.euler_buckling_factor))
        lines.append(
            f"**FAILS: the links buckle sideways** (out of the arm plane; lowest "
            f"lateral-torsional factor {lb:.3g}, lowest Euler factor {eb:.3g}): the "
            f"{check.thickness * 1e3:.1f} mm thickness along the joint axes is the weak "
            f"direction. Smallest section of the same aspect for a buckling factor of "
            f"{check.target_factor:g}: {_section(check.section_scale_for_stability, check)}."
        )
    else:
        lines.append("Stability OK: no lateral-torsional or Euler buckling.")
    if not check.linear_theory_valid:
        lines.append(
            "Small-deflection beam theory is outside its range here (a link deflects more "
            f"than {SMALL_DEFLECTION_RATIO * 100:g} % of its length): read these deflections "
            "as 'cannot be built like this', not as a prediction of the sagged shape."
        )
    lines.append(
        f"Smallest width (same thickness, loads recomputed with the heavier links) for a "
        f"safety factor of {check.target_factor:g}: "
        f"{_mm(check.width_for_target_factor)}; for the deflection limit: "
        f"{_mm(check.width_for_deflection_limit)}."
    )
    if check.effort_mismatch is not None:
        lines.append(
            f"Self-check: the joint efforts of this beam model differ from the trajectory "
            f"dynamics by at most {check.effort_mismatch:.3g} (N or N·m)."
        )
    lines += ["", f"Material data: {m.source}", ""]
    return "\n".join(lines)


def _section(k: float, check: StructureCheck) -> str:
    if not math.isfinite(k):
        return "none up to 1000 times the section"
    return f"{k * check.width * 1e3:.4g} x {k * check.thickness * 1e3:.4g} mm (x {k:.3g})"


def _mm(w: float) -> str:
    return f"{w * 1e3:.4g} mm" if math.isfinite(w) else "none up to 1000 times the width"
