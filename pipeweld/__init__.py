"""pipeweld: design, analyse and simulate a pipe-welding robot with a fixed plinth.

The stages are subpackages, each a layer that imports only the layers below it
(README, "How it works"): geometry, robot, dynamics, planning, motion, sizing,
simulation, then reports, plots and animation; :mod:`pipeweld.job` runs them in
order and :mod:`pipeweld.cli` is the command line.
"""

from pipeweld.animation.live_server import LiveViewer, live_viewer
from pipeweld.config import Config, load_config, resize_pipe
from pipeweld.dynamics.newton_euler import NewtonEulerResult, newton_euler_from_model
from pipeweld.dynamics.rigid_body import TrajectoryDynamics, forward_dynamics, trajectory_dynamics
from pipeweld.exceptions import (
    ConfigError,
    InfeasiblePath,
    ModelError,
    OutputPathError,
    PipeweldError,
)
from pipeweld.geometry.kinematics import PlanarPose, forward_kinematics, task_jacobian
from pipeweld.job import WeldResult, run_weld, write_weld_outputs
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

__version__ = "0.1.0"

__all__ = [
    "Config",
    "ConfigError",
    "InfeasiblePath",
    "JointPath",
    "JointPathSample",
    "JointTrajectory",
    "LiveViewer",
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
