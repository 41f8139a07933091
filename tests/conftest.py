"""Shared pytest fixtures: the paper's configuration and model, and seeded random states."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import settings

from pipeweld.config.job_config import Config
from pipeweld.config.loading import load_config
from pipeweld.robot.model import RobotModel, load_model

# Property tests draw the same examples on every run (seeded), and keep no example database.
settings.register_profile("pipeweld", derandomize=True, database=None)
settings.load_profile("pipeweld")


@pytest.fixture(scope="session")
def paper_cfg() -> Config:
    """The paper's configuration, robot_description/config/paper.yaml."""
    return load_config()


@pytest.fixture(scope="session")
def paper_robot(paper_cfg: Config) -> RobotModel:
    """The paper's robot: URDF and Pinocchio model."""
    return load_model(paper_cfg)


@pytest.fixture(scope="session")
def paper_plan(paper_cfg: Config):
    """The paper's weld path, planned once per session (a few seconds)."""
    from pipeweld.planning.planner import plan_weld_path

    return plan_weld_path(paper_cfg)


@pytest.fixture(scope="session")
def paper_run(paper_cfg: Config, paper_robot: RobotModel, paper_plan):
    """The weld job's verification of the paper weld: closed loop and open loop."""
    from pipeweld.motion.time_law import time_law_from_config
    from pipeweld.simulation.verification import run_verification

    law = time_law_from_config(paper_cfg)
    return run_verification(paper_cfg, paper_robot.model, paper_plan.joint_path, law)


@pytest.fixture(scope="session")
def paper_urdf(paper_cfg: Config) -> str:
    """The paper robot's URDF text, rendered from the configuration."""
    from pipeweld.robot.description import render_robot_urdf

    return render_robot_urdf(paper_cfg)


@pytest.fixture(scope="session")
def paper_weld(paper_cfg: Config):
    """The paper's weld, planned and timed (no dynamics): t [s], phi [rad], q."""
    from tests.viewer_support import planned_weld

    return planned_weld(paper_cfg)


@pytest.fixture(scope="session")
def paper_html(paper_cfg: Config, paper_weld, paper_urdf: str) -> str:
    """The paper weld's self-contained animation page."""
    from pipeweld.animation.html_page import animation_html

    t, _, q = paper_weld
    return animation_html(paper_cfg, t, q, paper_urdf)


@pytest.fixture(scope="session")
def other_cfg(paper_cfg: Config) -> Config:
    """A different configuration: other lengths, density, section and a torch payload."""
    return paper_cfg.replace(
        **{
            "robot.link_lengths": [1.1, 0.9, 0.8, 0.7, 0.45],
            "robot.density": 2700.0,
            "robot.width": 0.05,
            "robot.thickness": 0.01,
            "robot.torch_mass": 1.5,
            "pipe.centre_height": 1.2,
            "pipe.diameter": 0.4,
            "pipe.distance": 1.0,
        }
    )


def random_q(rng: np.random.Generator, n: int, height: float = 3.45) -> np.ndarray:
    """Seeded random configurations (n, 6): plinth near ``height`` [m], angles in [-pi, pi]."""
    q = rng.uniform(-np.pi, np.pi, size=(n, 6))
    q[:, 0] = height + rng.uniform(-0.5, 0.5, size=n)
    return q


@pytest.fixture(scope="session")
def example_plans():
    """The example procedure's arcs (robot_description/config/pipe_5g_multipass.yaml),
    planned once per session (about 7 s): its Config and its ArcPlans."""
    from pipeweld.procedure.arc_plans import plan_arcs
    from tests.procedure_support import example_config

    cfg = example_config()
    return cfg, plan_arcs(cfg)
