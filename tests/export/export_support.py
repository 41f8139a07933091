"""A fast weld for the export tests: the closed-form stand-in path at 0.5 m/s (8.4 s)."""

from __future__ import annotations

from pipeweld.config.job_config import Config
from pipeweld.export.controller_samples import WeldMotion
from pipeweld.motion.time_law import time_law_from_config
from tests.weld_support import StandInPath


def fast_weld(cfg: Config) -> tuple[Config, WeldMotion]:
    """The paper's cell welded at 0.5 m/s along the exact stand-in path."""
    fast = cfg.replace(**{"weld.travel_speed": 0.5, "weld.ramp_time": 1.0, "weld.dt": 0.02})
    return fast, WeldMotion(StandInPath(fast), time_law_from_config(fast))
