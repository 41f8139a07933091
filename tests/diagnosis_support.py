"""A hand-made Diagnosis (no planning) for the report and plot tests."""

from __future__ import annotations

import math

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.planning.binding import ClosestPose
from pipeweld.planning.continuity import ContinuityFailure
from pipeweld.planning.diagnosis import Diagnosis, SeamInterval
from pipeweld.planning.fix_search import FeasibleRange, SettingFix


def made_diagnosis(cfg: Config) -> Diagnosis:
    """A refusal at phi 10..20 deg by the floor, fixed by pipe.centre_height = 2.9 m."""
    theta = np.array([0.3, -0.2, -0.9, -1.8, math.pi])
    joints = [np.array([0.0, cfg.pipe.centre_height])]
    for angle, length in zip(theta, cfg.robot.lengths, strict=True):
        joints.append(joints[-1] + length * np.array([math.cos(angle), math.sin(angle)]))
    pose = ClosestPose(0.2, "down", theta, np.array(joints), ("floor",), 0.125)
    fixes = (
        SettingFix("pipe.distance", "m", 3.0, (0.55, 8.7), (), None, False, 9, 0.5),
        SettingFix("pipe.centre_height", "m", 1.0, (2.87, 10.0),
                   (FeasibleRange(2.9, 10.0, 2.88, None),), 2.9, True, 15, 1.25),
        SettingFix("weld.start_angle", "rad", 0.0, (-math.pi, 2.4), (), None, False, 9, 0.25),
    )
    interval = SeamInterval(math.radians(10.0), math.radians(20.0), math.radians(9.5),
                            math.radians(20.5), ("floor",), {"floor": 42, "pipe": 0})
    return Diagnosis(
        reason="infeasible weld path: made up", kind="no feasible pose",
        intervals=(interval,), continuity=None, phi_shown=0.2, closest=(pose,), fixes=fixes,
        grid_step=math.radians(4.0), seconds=2.5, search_seconds=2.0,
    )


def rate_diagnosis(cfg: Config) -> Diagnosis:
    """The same, found as a joint-rate limit that needs planner.max_joint_rate 1.25."""
    d = made_diagnosis(cfg)
    cont = ContinuityFailure(0.0, math.radians(8.0), True, 1.25, None)
    interval = SeamInterval(0.0, math.radians(8.0), 0.0, None, ("joint rate",), {})
    return Diagnosis(d.reason, "no continuous path", (interval,), cont, d.phi_shown, d.closest,
                     d.fixes, d.grid_step, d.seconds, d.search_seconds)
