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

import importlib
import types
from typing import TYPE_CHECKING

from pipeweld.exceptions import (
    ConfigError,
    InfeasiblePath,
    ModelError,
    OutputPathError,
    PipeweldError,
)

if TYPE_CHECKING:  # the names below load on first use (PEP 562): `import pipeweld` stays light
    from pipeweld.config import Config, load_config, resize_pipe
    from pipeweld.description import render_robot_urdf, render_workcell_urdf
    from pipeweld.dynamics import TrajectoryDynamics, forward_dynamics, trajectory_dynamics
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

#: Public name -> the module that defines it, imported on first access.
_LAZY = types.MappingProxyType(
    {
        "Config": "pipeweld.config",
        "load_config": "pipeweld.config",
        "resize_pipe": "pipeweld.config",
        "render_robot_urdf": "pipeweld.description",
        "render_workcell_urdf": "pipeweld.description",
        "TrajectoryDynamics": "pipeweld.dynamics",
        "forward_dynamics": "pipeweld.dynamics",
        "trajectory_dynamics": "pipeweld.dynamics",
        "PlanarPose": "pipeweld.kinematics",
        "forward_kinematics": "pipeweld.kinematics",
        "task_jacobian": "pipeweld.kinematics",
        "RobotModel": "pipeweld.model",
        "load_model": "pipeweld.model",
        "MotorSizing": "pipeweld.motors",
        "size_motors": "pipeweld.motors",
        "NewtonEulerResult": "pipeweld.newton_euler",
        "newton_euler_from_model": "pipeweld.newton_euler",
        "WeldPath": "pipeweld.planner",
        "plan_weld_path": "pipeweld.planner",
        "SimulationResult": "pipeweld.simulate",
        "JointPath": "pipeweld.smoothing",
        "JointPathSample": "pipeweld.smoothing",
        "StructureCheck": "pipeweld.structure",
        "check_structure": "pipeweld.structure",
        "TimeLaw": "pipeweld.timing",
        "time_law_from_config": "pipeweld.timing",
        "WeldTrajectory": "pipeweld.trajectory",
        "verify_weld": "pipeweld.verification",
        "WeldResult": "pipeweld.weld",
        "run_weld": "pipeweld.weld",
        "write_weld_outputs": "pipeweld.weld",
    }
)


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


def __getattr__(name: str) -> object:
    """Import a public name's module on first use (PEP 562)."""
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'pipeweld' has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
