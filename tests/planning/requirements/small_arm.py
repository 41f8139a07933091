"""A small arm for the requirement tests, and brute-force references on it."""

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.geometry.clearance import ChainClearance, chain_clearance
from pipeweld.geometry.kinematics import forward_kinematics
from pipeweld.planning.requirements.requirement import (
    CycleSample,
    HingeSample,
    NodeMeasures,
    PathSample,
)
from pipeweld.planning.requirements.requirement_set import requirement_set

#: Links of 1 m (link 6: 0.6 m), 0.1 m wide; a 0.6 m pipe 1.5 m from the plinth, 1.2 m up.
SMALL = {
    "robot.link_lengths": (1.0, 1.0, 1.0, 1.0, 0.6),
    "robot.width": 0.1,
    "pipe.diameter": 0.6,
    "pipe.distance": 1.5,
    "pipe.centre_height": 1.2,
    "torch.length": 0.2,
}


def small_cfg(**overrides) -> Config:
    """The small arm, with ``overrides`` (dotted keys)."""
    return Config().replace(**{**SMALL, **overrides})


def random_q(cfg: Config, n: int, seed: int) -> np.ndarray:
    """(n, 6) seeded poses: q1 at the pipe centre's height, q2..q6 uniform in (-pi, pi)."""
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, (n, 6))
    q[:, 0] = cfg.pipe.centre_height
    return q


def joints(cfg: Config, q: np.ndarray) -> np.ndarray:
    """(n, 6, 2) joints 2..6 and the tip by forward kinematics."""
    return forward_kinematics(q, cfg.robot.lengths).joint_positions_in_world


def clearance(cfg: Config, pts: np.ndarray, column_height: float | None = None) -> ChainClearance:
    """The chain clearances of joints ``pts`` with the requirements' obstacles."""
    h = cfg.pipe.centre_height if column_height is None else column_height
    return chain_clearance(pts, requirement_set(cfg).obstacles, h)


def dense(a: np.ndarray, b: np.ndarray, count: int = 4001) -> np.ndarray:
    """(..., count, 2) points along segments a-b (each (..., 2))."""
    t = np.linspace(0.0, 1.0, count)[:, None]
    return a[..., None, :] + t * (b - a)[..., None, :]


def min_distance(p: np.ndarray, r: np.ndarray) -> np.ndarray:
    """(...) least distance between two dense point sets (..., N, 2), (..., M, 2)."""
    d = np.hypot(p[..., :, None, 0] - r[..., None, :, 0], p[..., :, None, 1] - r[..., None, :, 1])
    return d.min(axis=(-1, -2))


def node_measures(n: int = 5, **fields) -> NodeMeasures:
    """Node measures, every requirement met, with ``fields`` replaced."""
    base = {
        "reach": np.ones(n, dtype=bool),
        "elbow_sine": np.full(n, 0.9),
        "pipe": np.full(n, 1.0),
        "floor": np.full(n, 1.0),
        "pair_slack": np.full(n, 1.0),
    }
    return NodeMeasures(**{**base, **fields})


def hinge_sample(clear: ChainClearance, n: int, **fields) -> HingeSample:
    """A smoother sample on ``clear``, every other requirement met, ``fields`` replaced."""
    base = {
        "joint_rate": np.zeros((n, 5)),
        "elbow_sine": np.full(n, 0.9),
        "reach": np.ones(n, dtype=bool),
        "clearance": clear,
        "winding_error": np.zeros(n),
        "stiffness": 100.0,
        "headroom": 0.1,
        "clearance_target": None,
    }
    return HingeSample(**{**base, **fields})


def path_sample(clear: ChainClearance, q: np.ndarray, **fields) -> PathSample:
    """A path sample on ``clear`` and ``q``, every other requirement met, ``fields`` replaced."""
    n = len(q)
    base = {
        "q": q,
        "tip_error": np.zeros(n),
        "tool_error": np.zeros(n),
        "elbow_sine": np.full(n, 0.9),
        "clearance": clear,
        "winding_error": np.zeros(n),
        "joint_rate": np.zeros(n),
    }
    return PathSample(**{**base, **fields})


def cycle_sample(clear: ChainClearance, q: np.ndarray, torch: np.ndarray) -> CycleSample:
    """A cycle sample."""
    return CycleSample(q, clear, torch)
