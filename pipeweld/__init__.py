"""pipeweld: design, analyse and simulate a pipe-welding robot with a fixed plinth.

The stages, each a module of pure functions on arrays and dataclasses:

* :mod:`pipeweld.config` — the YAML configuration (SI units), validated.
* :mod:`pipeweld.description`, :mod:`pipeweld.model` — xacro → URDF → Pinocchio.
* :mod:`pipeweld.kinematics` — the closed-form FK of the paper's Eq. (4).
* :mod:`pipeweld.planner` — the collision-free 360° joint path q(phi).
* :mod:`pipeweld.timing`, :mod:`pipeweld.trajectory` — constant-speed time law, q(t).
* :mod:`pipeweld.dynamics`, :mod:`pipeweld.newton_euler` — RNEA/ABA and Eq. (17)-(18).
* :mod:`pipeweld.motors`, :mod:`pipeweld.structure`, :mod:`pipeweld.diagrams` — sizing.
* :mod:`pipeweld.simulate`, :mod:`pipeweld.verification` — the weld simulated with ABA.
* :mod:`pipeweld.animation_html`, :mod:`pipeweld.meshcat_server` — meshcat animation.
* :mod:`pipeweld.weld` — the whole job, as ``pipeweld weld`` runs it.
"""

from pipeweld.config import Config, load_config, resize_pipe
from pipeweld.description import render_robot_urdf, render_workcell_urdf
from pipeweld.dynamics import TrajectoryDynamics, forward_dynamics, trajectory_dynamics
from pipeweld.exceptions import (
    ConfigError,
    InfeasiblePath,
    ModelError,
    OutputPathError,
    PipeweldError,
)
from pipeweld.kinematics import PlanarPose, forward_kinematics, task_jacobian
from pipeweld.model import RobotModel, load_model
from pipeweld.motors import MotorSizing, size_motors
from pipeweld.newton_euler import NewtonEulerResult, newton_euler_from_model
from pipeweld.planner import WeldPath, plan_weld_path
from pipeweld.simulate import SimulationResult
from pipeweld.smoothing import JointPath, JointPathSample
from pipeweld.structure import StructureCheck, check_structure
from pipeweld.timing import TimeLaw, time_law_from_config
from pipeweld.trajectory import WeldTrajectory
from pipeweld.verification import verify_weld
from pipeweld.weld import WeldResult, run_weld, write_weld_outputs

__version__ = "0.1.0"

__all__ = [
    "Config",
    "ConfigError",
    "InfeasiblePath",
    "JointPath",
    "JointPathSample",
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
