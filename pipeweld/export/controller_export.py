"""The ``ros/`` files of a job: the bag, the JointTrajectory YAML and the controller CSV.

:func:`controller_export` resamples a motion at ``export.rate`` (the JointState
messages and ``joint_states.csv``) and every ``export.waypoint_step`` (the
JointTrajectory's points) and returns the files' contents; the job writes them into
its output folder, atomically with the rest (:func:`pipeweld.outputs.atomic.atomic_output_dir`).
Joint names are the URDF's (:data:`pipeweld.robot.description.JOINT_NAMES`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from pipeweld.config.job_config import Config
from pipeweld.export.controller_samples import (
    ControllerSamples,
    TimedMotion,
    check_sample_count,
    controller_samples,
)
from pipeweld.export.ros_bag import ros_bag_files
from pipeweld.export.trajectory_yaml import joint_trajectory_yaml
from pipeweld.robot.description import JOINT_NAMES
from pipeweld.robot.model import RobotModel

if TYPE_CHECKING:
    import pinocchio as pin

#: Folder of the exported files in a job's output folder.
EXPORT_FOLDER = "ros"
#: Columns of joint_states.csv (SI: s, m, rad, m/s, rad/s): what a controller streams.
#: The efforts are in the bag's JointState messages; the CSV leaves them out because
#: writing a float in full precision costs about 1 µs (the paper weld: 0.16 M rows).
CONTROLLER_COLUMNS: tuple[str, ...] = (
    "t",
    *(f"q{i}" for i in range(1, 7)),
    *(f"dq{i}" for i in range(1, 7)),
)
#: What each exported file holds (for the reports' Outputs section).
EXPORT_NOTES = {
    "ros/bag/metadata.yaml": "ROS 2 bag (`ros2 bag play ros/bag`): /joint_trajectory, "
    "/joint_states at export.rate",
    "ros/bag/bag.db3": "the bag's messages (sqlite3)",
    "ros/joint_trajectory.yaml": "trajectory_msgs/msg/JointTrajectory for `ros2 topic pub`",
    "ros/joint_states.csv": "joint positions and velocities at export.rate",
}


@dataclass(frozen=True)
class ControllerExport:
    """The resampled motion and the export's files.

    Attributes:
        samples: the motion at ``export.rate``.
        waypoints: the motion every ``export.waypoint_step``.
        files: contents keyed by the path in the output folder (``ros/...``).
    """

    samples: ControllerSamples
    waypoints: ControllerSamples
    files: dict[str, str | bytes]


def check_export(cfg: Config, duration: float) -> None:
    """Refuse an export of more samples than ``weld.max_samples`` (before any work).

    Raises:
        ConfigError: naming ``export.rate`` or ``export.waypoint_step``.
    """
    check_sample_count(duration, cfg.export.rate, cfg.weld.max_samples, "export.rate")
    check_sample_count(duration, 1.0 / cfg.export.waypoint_step, cfg.weld.max_samples,
                       "export.waypoint_step")


def controller_table(samples: ControllerSamples) -> tuple[tuple[str, ...], list]:
    """Columns of joint_states.csv: :data:`CONTROLLER_COLUMNS` and their arrays."""
    return CONTROLLER_COLUMNS, [samples.t, *samples.q.T, *samples.dq.T]


def controller_csv(samples: ControllerSamples) -> str:
    """joint_states.csv: the text :func:`pipeweld.outputs.text_formats.csv_text` makes of the table.

    Built in one join (the samples are finite by construction); csv_text's per-row
    writer took 40 % longer on the paper weld's 0.16 M rows (benchmarks/bench_export.py).
    """
    header, columns = controller_table(samples)
    rows = np.column_stack(columns).tolist()
    return ",".join(header) + "\n" + "".join([",".join(map(repr, row)) + "\n" for row in rows])


def controller_export(
    motion: TimedMotion, model: pin.Model | RobotModel, cfg: Config
) -> ControllerExport:
    """Resample ``motion`` and make the ``ros/`` files.

    Args:
        motion: the analytic motion (e.g. :class:`pipeweld.export.controller_samples.WeldMotion`).
        model: the robot's Pinocchio model (the efforts).
        cfg: the configuration (``export`` section).

    Raises:
        ConfigError: when the rates ask for more than ``weld.max_samples`` samples.
    """
    check_export(cfg, motion.duration)
    samples, waypoints = export_samples(motion, model, cfg)
    return ControllerExport(samples=samples, waypoints=waypoints,
                            files=export_files(samples, waypoints))


def export_samples(
    motion: TimedMotion, model: pin.Model | RobotModel, cfg: Config
) -> tuple[ControllerSamples, ControllerSamples]:
    """The motion at ``export.rate`` and every ``export.waypoint_step``, with efforts."""
    return (controller_samples(motion, cfg.export.rate, model),
            controller_samples(motion, 1.0 / cfg.export.waypoint_step, model))


def export_files(
    samples: ControllerSamples, waypoints: ControllerSamples
) -> dict[str, str | bytes]:
    """The ``ros/`` files of resampled motion: the bag, the YAML and joint_states.csv.

    A function of arrays alone, so that a worker process can make them
    (:mod:`pipeweld.cycle.export_pool`).
    """
    files: dict[str, str | bytes] = {
        f"{EXPORT_FOLDER}/{name}": data
        for name, data in ros_bag_files(samples, waypoints, JOINT_NAMES, "bag").items()
    }
    files[f"{EXPORT_FOLDER}/joint_trajectory.yaml"] = joint_trajectory_yaml(waypoints, JOINT_NAMES)
    files[f"{EXPORT_FOLDER}/joint_states.csv"] = controller_csv(samples)
    return files
