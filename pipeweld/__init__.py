"""pipeweld: design, analyse and simulate a pipe-welding robot with a fixed plinth.

The stages are subpackages, each a layer that imports only the layers below it
(docs/architecture.md, "Layers"): geometry, robot, dynamics, planning, motion, sizing,
simulation, then reports, plots and animation; :mod:`pipeweld.weld.weld_job` runs them in
order and :mod:`pipeweld.cli` is the command line.

The public names below are loaded on first use (PEP 562), so that ``import pipeweld``
and the command line's worker processes import only the stages they use.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from pipeweld.animation.live_server import LiveViewer, live_viewer
    from pipeweld.config.job_config import Config, resize_pipe
    from pipeweld.config.loading import load_config
    from pipeweld.dynamics.newton_euler import NewtonEulerResult, newton_euler_from_model
    from pipeweld.dynamics.rigid_body import (
        TrajectoryDynamics,
        forward_dynamics,
        trajectory_dynamics,
    )
    from pipeweld.exceptions import (
        ConfigError,
        InfeasiblePath,
        ModelError,
        OutputPathError,
        PipeweldError,
    )
    from pipeweld.geometry.kinematics import PlanarPose, forward_kinematics, task_jacobian
    from pipeweld.motion.loaded_motion import LoadedMotion
    from pipeweld.motion.time_law import TimeLaw, time_law_from_config
    from pipeweld.motion.trajectory import JointTrajectory, WeldTrajectory, joint_trajectory
    from pipeweld.planning.planner import WeldPath, plan_weld_path
    from pipeweld.planning.smoothing import JointPath, JointPathSample
    from pipeweld.robot.description import render_robot_urdf, render_workcell_urdf
    from pipeweld.robot.model import RobotModel, load_model
    from pipeweld.simulation.simulator import SimulationResult
    from pipeweld.simulation.verification import verify_weld
    from pipeweld.sizing.motors import MotorSizing, size_motors
    from pipeweld.sizing.structure import StructureCheck, check_structure
    from pipeweld.weld.weld_job import run_weld
    from pipeweld.weld.weld_outputs import write_weld_outputs
    from pipeweld.weld.weld_result import WeldResult

__version__ = "0.1.0"

__all__ = [
    "Config",
    "ConfigError",
    "InfeasiblePath",
    "JointPath",
    "JointPathSample",
    "JointTrajectory",
    "LiveViewer",
    "LoadedMotion",
    "ModelError",
    "MotorSizing",
    "NewtonEulerResult",
    "OutputPathError",
    "PipeweldError",
    "PlanarPose",
    "RobotModel",
    "SimulationResult",
    "StructureCheck",
    "TimeLaw",
    "TrajectoryDynamics",
    "WeldPath",
    "WeldResult",
    "WeldTrajectory",
    "__version__",
    "check_structure",
    "forward_dynamics",
    "forward_kinematics",
    "joint_trajectory",
    "live_viewer",
    "load_config",
    "load_model",
    "newton_euler_from_model",
    "plan_weld_path",
    "render_robot_urdf",
    "render_workcell_urdf",
    "resize_pipe",
    "run_weld",
    "size_motors",
    "task_jacobian",
    "time_law_from_config",
    "trajectory_dynamics",
    "verify_weld",
    "write_weld_outputs",
]

#: Where each public name is defined: ``pipeweld.<name>`` imports it from there on first use.
_DEFINED_IN = {
    "Config": "pipeweld.config.job_config",
    "ConfigError": "pipeweld.exceptions",
    "InfeasiblePath": "pipeweld.exceptions",
    "JointPath": "pipeweld.planning.smoothing",
    "JointPathSample": "pipeweld.planning.smoothing",
    "JointTrajectory": "pipeweld.motion.trajectory",
    "LiveViewer": "pipeweld.animation.live_server",
    "LoadedMotion": "pipeweld.motion.loaded_motion",
    "ModelError": "pipeweld.exceptions",
    "MotorSizing": "pipeweld.sizing.motors",
    "NewtonEulerResult": "pipeweld.dynamics.newton_euler",
    "OutputPathError": "pipeweld.exceptions",
    "PipeweldError": "pipeweld.exceptions",
    "PlanarPose": "pipeweld.geometry.kinematics",
    "RobotModel": "pipeweld.robot.model",
    "SimulationResult": "pipeweld.simulation.simulator",
    "StructureCheck": "pipeweld.sizing.structure",
    "TimeLaw": "pipeweld.motion.time_law",
    "TrajectoryDynamics": "pipeweld.dynamics.rigid_body",
    "WeldPath": "pipeweld.planning.planner",
    "WeldResult": "pipeweld.weld.weld_result",
    "WeldTrajectory": "pipeweld.motion.trajectory",
    "check_structure": "pipeweld.sizing.structure",
    "forward_dynamics": "pipeweld.dynamics.rigid_body",
    "forward_kinematics": "pipeweld.geometry.kinematics",
    "joint_trajectory": "pipeweld.motion.trajectory",
    "live_viewer": "pipeweld.animation.live_server",
    "load_config": "pipeweld.config.loading",
    "load_model": "pipeweld.robot.model",
    "newton_euler_from_model": "pipeweld.dynamics.newton_euler",
    "plan_weld_path": "pipeweld.planning.planner",
    "render_robot_urdf": "pipeweld.robot.description",
    "render_workcell_urdf": "pipeweld.robot.description",
    "resize_pipe": "pipeweld.config.job_config",
    "run_weld": "pipeweld.weld.weld_job",
    "size_motors": "pipeweld.sizing.motors",
    "task_jacobian": "pipeweld.geometry.kinematics",
    "time_law_from_config": "pipeweld.motion.time_law",
    "trajectory_dynamics": "pipeweld.dynamics.rigid_body",
    "verify_weld": "pipeweld.simulation.verification",
    "write_weld_outputs": "pipeweld.weld.weld_outputs",
}


def __getattr__(name: str) -> Any:
    """The public ``name``, imported from the module that defines it (PEP 562)."""
    module = _DEFINED_IN.get(name)
    if module is None:
        raise AttributeError(f"module 'pipeweld' has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)


def __dir__() -> list[str]:
    return sorted(__all__)
