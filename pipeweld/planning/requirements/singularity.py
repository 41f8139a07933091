"""The elbow singularity: |sin theta5| of the 3R wrist kept away from 0.

One config key, ``planner.min_elbow_sine``, and four thresholds, each a named multiple
of it: a node of the search is feasible from :attr:`ElbowSingularity.SEARCH` times it;
the search's smoothness pass penalises nodes below :attr:`ElbowSingularity.PENALTY`
times it; the smoother's hinge acts below :attr:`ElbowSingularity.SMOOTHING` times it;
the path check refuses a path below :attr:`ElbowSingularity.CHECK` times it (the smooth
path may dip between the nodes the search kept).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.planning.requirements.requirement import (
    SINGULAR,
    Check,
    Hinge,
    HingeSample,
    Mask,
    NodeMeasures,
    PathSample,
    Requirement,
)

#: The config key.
KEY = "planner.min_elbow_sine"


@dataclass(frozen=True)
class ElbowSingularity(Requirement):
    """|sin theta5| at least a multiple of ``planner.min_elbow_sine``, stage by stage.

    Attributes:
        min_sine: ``planner.min_elbow_sine``.
    """

    name: ClassVar[str] = "singularity"
    keys: ClassVar[tuple[str, ...]] = (KEY,)
    explanation: ClassVar[str | None] = f"elbow singularity: |sin theta5| below {KEY}"
    decides_nodes: ClassVar[bool] = True
    #: The search's nodes are feasible from this multiple of min_sine.
    SEARCH: ClassVar[float] = 1.0
    #: The search's smoothness pass penalises nodes below this multiple.
    PENALTY: ClassVar[float] = 2.0
    #: The smoother's hinge acts below this multiple.
    SMOOTHING: ClassVar[float] = 2.0
    #: The path check refuses a path below this multiple.
    CHECK: ClassVar[float] = 0.5

    min_sine: float

    @classmethod
    def from_config(cls, cfg: Config) -> ElbowSingularity:
        """The threshold of ``cfg.planner``."""
        return cls(cfg.planner.min_elbow_sine)

    @property
    def search_sine(self) -> float:
        """Smallest |sin theta5| of a feasible node."""
        return self.SEARCH * self.min_sine

    @property
    def penalty_sine(self) -> float:
        """|sin theta5| below which the search's smoothness pass penalises a node."""
        return self.PENALTY * self.min_sine

    @property
    def smoothing_sine(self) -> float:
        """|sin theta5| below which the smoother's hinge acts."""
        return self.SMOOTHING * self.min_sine

    @property
    def check_sine(self) -> float:
        """Smallest |sin theta5| of a path that passes the check."""
        return self.CHECK * self.min_sine

    def node_pass(self, m: NodeMeasures) -> Mask:
        """Nodes whose |sin theta5| reaches :attr:`search_sine`."""
        return np.abs(m.elbow_sine) >= self.search_sine

    def hinges(self, h: HingeSample) -> list[Hinge]:
        """(N, 1) stiffness times the sine's shortfall; the stiffness where out of reach."""
        w = h.stiffness
        sine = np.maximum(self.smoothing_sine - np.abs(h.elbow_sine), 0.0) * w
        return [Hinge(SINGULAR, np.where(h.reach, sine, w)[:, None])]

    def path_checks(self, p: PathSample) -> list[Check]:
        """|sin theta5| at least :attr:`check_sine`."""
        sine = np.abs(p.elbow_sine)
        return [Check("3R elbow too close to its singularity", sine, sine >= self.check_sine,
                      f"|sin theta5| >= {self.check_sine:g}")]
