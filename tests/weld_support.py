"""Test support for the weld job: an exact analytic stand-in for the planner's joint path.

:class:`StandInPath` puts joint 4 on a circle of radius ``a`` about the pipe
centre and joint 6 on the wrist circle; links 2-3 and 4-5 are 2R chains
solved in closed form, their phi-derivatives by implicit differentiation.
The tip is exactly on the seam and the electrode radial, so the weld job's
chain rule can be tested without the planner.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.motion.time_law import time_law_from_config


def unit(a):
    """(cos a, sin a)."""
    return np.stack([np.cos(a), np.sin(a)], axis=-1)


def normal(a):
    """(-sin a, cos a), d unit / d a."""
    return np.stack([-np.sin(a), np.cos(a)], axis=-1)


def _two_link(d, d1, d2, la, lb, ref, sign):
    """Absolute angles (A, B) with la u(A) + lb u(B) = d, and their phi-derivatives.

    ``ref`` is a continuous reference for the direction of d (to unwrap atan2).
    """
    r = np.linalg.norm(d, axis=-1)
    alpha = np.arctan2(d[..., 1], d[..., 0])
    alpha = ref + (alpha - ref + np.pi) % (2 * np.pi) - np.pi
    beta = np.arccos(np.clip((la**2 + r**2 - lb**2) / (2 * la * r), -1, 1))
    gamma = np.arccos(np.clip((lb**2 + r**2 - la**2) / (2 * lb * r), -1, 1))
    a, b = alpha + sign * beta, alpha - sign * gamma
    # Implicit derivatives of la u(A) + lb u(B) = d(phi): M [A', B'] = d', with
    # M = [la n(A), lb n(B)];  M [A'', B''] = d'' + la u(A) A'^2 + lb u(B) B'^2.
    m = np.stack([la * normal(a), lb * normal(b)], axis=-1)  # (N, 2, 2)
    first = np.linalg.solve(m, d1[..., None])[..., 0]
    rhs = d2 + la * unit(a) * first[:, :1] ** 2 + lb * unit(b) * first[:, 1:] ** 2
    second = np.linalg.solve(m, rhs[..., None])[..., 0]
    return np.stack([a, b], -1), first, second


@dataclass(frozen=True)
class StandInSample:
    q: np.ndarray
    dq_dphi: np.ndarray
    d2q_dphi2: np.ndarray


@dataclass(frozen=True)
class StandInPath:
    """Exact seam path: joint 4 circles the pipe centre at radius ``a``, joint 6 on the wrist
    circle; links 2-3 and 4-5 are 2R chains solved in closed form."""

    cfg: Config
    a: float = 1.5  # radius of joint 4's circle about the pipe centre [m]

    @property
    def phi_start(self):
        return time_law_from_config(self.cfg).phi_start

    @property
    def phi_end(self):
        return time_law_from_config(self.cfg).phi_end

    def evaluate(self, phi):
        cfg = self.cfg
        phi = np.asarray(phi, dtype=float)
        l2, l3, l4, l5, l6 = cfg.robot.lengths
        c = np.array([cfg.pipe.distance, cfg.pipe.centre_height])
        base = np.array([0.0, cfg.pipe.centre_height])
        rw = cfg.seam_radius + l6
        p4 = c + self.a * unit(phi)
        ang23, d23, dd23 = _two_link(p4 - base, self.a * normal(phi), -self.a * unit(phi), l2, l3,
                                     np.zeros_like(phi), 1.0)
        ang45, d45, dd45 = _two_link((rw - self.a) * unit(phi), (rw - self.a) * normal(phi),
                                     -(rw - self.a) * unit(phi), l4, l5, phi, -1.0)
        n = len(phi)
        abs_ = np.column_stack([ang23, ang45, phi + np.pi])
        dabs = np.column_stack([d23, d45, np.ones(n)])
        ddabs = np.column_stack([dd23, dd45, np.zeros(n)])

        def rel(x, q1):
            out = np.empty((n, 6))
            out[:, 0] = q1
            out[:, 1] = x[:, 0]
            out[:, 2:] = np.diff(x, axis=1)
            return out

        return StandInSample(rel(abs_, cfg.pipe.centre_height), rel(dabs, 0.0), rel(ddabs, 0.0))


@dataclass(frozen=True)
class StandInWeldPath:
    joint_path: StandInPath
    feasible: bool = True
    max_tip_error: float = 0.0
    max_tool_angle_error: float = 0.0
    branch: str = "stand-in"
    winding: int = 0
    ladder: None = None  # not from pipeweld's search: the job reports no torque bound
