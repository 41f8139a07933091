"""The "Motor sizing" section of report.md, from a MotorSizing."""

from __future__ import annotations

from pipeweld.sizing.motors import MotorSizing
from pipeweld.sizing.mounted_motors import MountedMotors


def motor_report_markdown(sizing: MotorSizing) -> str:
    """The "Motor sizing" section of report.md (a level-2 heading, then the body)."""
    lines = [
        "## Motor sizing",
        "",
        f"Stepper motors from the packaged catalogue, safety factor "
        f"{sizing.safety_factor:g} on the pull-out torque at speed and on the holding torque. "
        "Holding effort: the largest static (gravity) effort over the poses of the weld. "
        "q1 is a lead screw: motor torque = F lead / (2 pi G eta eta_screw).",
        "",
        "| joint | peak effort | RMS effort | holding | peak speed | peak power "
        "| ratio, eff. | motor torque peak / hold [N·m] | motor speed [rpm] | motor |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for j in sizing.joints:
        e, v = ("N", "m/s") if j.prismatic else ("N·m", "rad/s")
        lines.append(
            f"| q{j.joint} | {j.peak_effort:.4g} {e} | {j.rms_effort:.4g} {e} "
            f"| {j.holding_effort:.4g} {e} | {j.peak_speed:.3g} {v} "
            f"({j.peak_speed_rpm:.3g} rpm) | {j.peak_power:.3g} W "
            f"| {j.gear_ratio:g}, {j.efficiency:.3g} "
            f"| {j.motor_peak_torque:.3g} / {j.motor_holding_torque:.3g} "
            f"| {j.motor_peak_speed_rpm:.3g} | {j.verdict} |"
        )
    lines += ["", "Catalogue:", ""]
    for m in sizing.catalogue:
        lines.append(f"- {m.name}: {m.manufacturer} {m.part_number}, holding "
                     f"{m.holding_torque:g} N·m, pull-out curve at {m.driver_voltage:g} V "
                     f"({m.pullout_source}); {m.datasheet}")
    lines += ["", "Pull-out curves marked 'estimate' are a typical shape anchored at the "
              "holding torque, not the vendor's curve (see pipeweld/data/motors.yaml): check "
              "the vendor curve before buying a choice that depends on one.", ""]
    return "\n".join(lines)


def mounted_report_markdown(mounted: MountedMotors) -> str:
    """The "Motors with their masses mounted" section of report.md."""
    sf = mounted.safety_factor
    lines = [
        "## Motors with their masses mounted",
        "",
        f"The motors chosen above, mounted on the arm ({mounted.mounted_mass:.3g} kg: each "
        "on the link that carries it, with its rotor inertia G² J through the configured "
        "ratio; gearbox masses not included), on the same path: the dynamics recomputed "
        f"and the chosen motors' safety factors measured again (required {sf:g}). "
        "`motors.include_masses: false` skips this.",
        "",
        "| joint | motor | peak effort without / with | factor without | factor with "
        "| holds | chosen with the masses |",
        "|---|---|---|---|---|---|---|",
    ]
    for j, again in zip(mounted.joints, mounted.resized.joints, strict=True):
        unit = "N" if j.joint == 1 else "N·m"
        without = "-" if j.factor_without is None else f"{j.factor_without:.3g}"
        with_ = "-" if j.factor_with is None else f"{j.factor_with:.3g}"
        holds = "-" if j.factor_with is None else ("yes" if j.factor_with >= sf else "**no**")
        lines.append(
            f"| q{j.joint} | {j.motor or 'none fits'} | {j.peak_effort_without:.4g} / "
            f"{j.peak_effort_with:.4g} {unit} | {without} | {with_} | {holds} "
            f"| {again.verdict} |"
        )
    lines.append("")
    if mounted.messages:
        lines += [f"- {m}" for m in mounted.messages]
    elif mounted.consistent:
        lines.append("Consistent: every chosen motor holds its factor with the masses mounted.")
    else:
        lines.append("Not all joints have a motor, so the choice cannot be checked in full.")
    links = mounted.links_with
    if links is not None:
        lines += ["", "The links with the motors mounted (the same path): least von Mises "
                  f"safety factor {links['min_von_mises_safety_factor']:.3g}, least buckling "
                  f"factor {links['min_buckling_factor']:.3g}, varying tip deflection normal "
                  f"to the pipe {links['varying_tip_deflection'] * 1000.0:.3g} mm (limit "
                  f"{links['varying_deflection_limit'] * 1000.0:.3g} mm). `pipeweld design` "
                  "picks the parts with their masses in the loop."]
    return "\n".join(lines)
