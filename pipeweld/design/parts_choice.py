"""The parts one design round mounts: an actuator per joint and a profile per link.

A choice is what the sizing of a round picks, and what the next round's model
carries. :func:`grow` breaks a cycle of the loop: per slot, the heavier part (see
:mod:`pipeweld.design.fixed_point`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from pipeweld.config.job_config import Config


@dataclass(frozen=True)
class PartsChoice:
    """One actuator per joint and one profile per link.

    Attributes:
        actuators: (6,) actuator names for q1..q6, as ``robot.actuators`` takes them
            (``""``: none mounted at that joint).
        profiles: (5,) profile names for links 2..6, as ``robot.profiles`` takes them.
    """

    actuators: tuple[str, ...]
    profiles: tuple[str, ...]

    def overrides(self) -> dict[str, list[str]]:
        """The config overrides that mount this choice (dotted keys, as ``--set`` takes).

        No profile named (all ``""``) keeps the configured solid section (``[]``).
        """
        profiles = list(self.profiles) if any(self.profiles) else []
        return {"robot.actuators": list(self.actuators), "robot.profiles": profiles}

    def differences(self, other: PartsChoice) -> list[str]:
        """The slots in which ``other`` differs, e.g. ``["q3 actuator", "link 2 profile"]``."""
        out = [f"q{j + 1} actuator" for j, (a, b) in
               enumerate(zip(self.actuators, other.actuators, strict=True)) if a != b]
        out += [f"link {k + 2} profile" for k, (a, b) in
                enumerate(zip(self.profiles, other.profiles, strict=True)) if a != b]
        return out


def mounted_choice(cfg: Config) -> PartsChoice | None:
    """The choice ``cfg`` already mounts, or None when it names no parts at all."""
    r = cfg.robot
    if not r.actuators and not r.profiles:
        return None
    actuators = tuple(r.actuators) if r.actuators else ("",) * 6
    profiles = tuple(r.profiles) if r.profiles else ("",) * 5
    return PartsChoice(actuators=actuators, profiles=profiles)


def grow(
    mounted: PartsChoice,
    picked: PartsChoice,
    actuator_mass: Callable[[str], float],
    profile_mass: Callable[[str], float],
) -> PartsChoice:
    """Per slot, the heavier of the mounted and the picked part (the picked on a tie).

    An empty slot (``""``) weighs nothing, so any part replaces it.

    Args:
        mounted: the parts of this round's model.
        picked: the parts this round's sizing picked.
        actuator_mass: an actuator's mass [kg] by name.
        profile_mass: a profile's mass per metre [kg/m] by name.
    """

    def heavier(a: str, b: str, mass: Callable[[str], float]) -> str:
        if not b:
            return a
        if not a:
            return b
        return a if mass(a) > mass(b) else b

    return PartsChoice(
        actuators=tuple(heavier(a, b, actuator_mass)
                        for a, b in zip(mounted.actuators, picked.actuators, strict=True)),
        profiles=tuple(heavier(a, b, profile_mass)
                       for a, b in zip(mounted.profiles, picked.profiles, strict=True)),
    )
