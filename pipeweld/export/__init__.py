"""Export for controllers and ROS 2: the motion resampled at a controller rate, a bag, a YAML.

A layer of its own, right below reports, plots and animation (whose Outputs sections
describe its files): it may import the base modules and every layer from geometry to
simulation.
No ROS install is needed: the bag is written with the pure-Python ``rosbags`` package.
"""

__all__ = [
    "controller_export",
    "controller_samples",
    "ros_bag",
    "trajectory_yaml",
]
