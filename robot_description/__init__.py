"""Resource marker: the wheel carries this ROS package as ``pipeweld.robot_description``.

ROS tools ignore this file; it holds no code. See :mod:`pipeweld.resources`.
"""
