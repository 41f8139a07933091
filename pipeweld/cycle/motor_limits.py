"""The mounted motors' pull-out curves as speed-dependent effort limits of the moves.

With ``robot.actuators`` naming the motor (and gearbox) of a joint, the effort that joint
can give at joint speed ``w`` is the motor's pull-out torque at the motor speed
(:func:`pipeweld.sizing.motors.drive_train`: ratio x ``w``; q1 through its screw) carried
back through the gearing, over ``motors.safety_factor``, the margin the motor sizing asks
for. A joint without a mounted actuator has no such limit (inf). TOPP-RA holds it by
re-timing (:class:`pipeweld.motion.repositioning.JointLimits`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from pipeweld.config.job_config import Config
from pipeweld.parts.motors import StepperMotor
from pipeweld.robot.mass_properties import mounted_actuators
from pipeweld.sizing.motors import DriveTrain, drive_train

Array = NDArray[np.float64]


def pullout_effort_limit(cfg: Config) -> Callable[[Array], Array] | None:
    """``|dq| (N, 6) -> (N, 6)`` the mounted motors' joint efforts at speed, or None (none)."""
    mounted = mounted_actuators(cfg)
    trains: list[tuple[StepperMotor, DriveTrain] | None] = [
        None if act is None else (act.motor, drive_train(cfg, j + 1))
        for j, act in enumerate(mounted)
    ]
    if all(t is None for t in trains):
        return None
    factor = cfg.motors.safety_factor

    def limit(speed: Array) -> Array:
        speed = np.atleast_2d(np.asarray(speed, dtype=float))
        out = np.full(speed.shape, np.inf)
        for j, train in enumerate(trains):
            if train is not None:
                motor, dt = train
                torque = motor.pullout_torque_at(dt.speed_per_rate * speed[:, j])
                out[:, j] = torque / dt.torque_per_effort / factor
        return out

    return limit
