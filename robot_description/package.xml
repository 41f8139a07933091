<?xml version="1.0"?>
<!-- Laid out like a ROS description package: urdf/ holds the xacro, config/ the YAML. -->
<package format="3">
  <name>pipeweld_description</name>
  <version>0.1.0</version>
  <description>
    URDF/xacro description of the pipe-welding robot with fixed plinth
    (Emami, Khaleghian, Mahjoob): a prismatic plinth and five revolute joints in
    one vertical plane, uniform Plexiglas box links, and its workcell (pipe, seam
    frame, floor). Parameters come from config/*.yaml or xacro args.
  </description>
  <maintainer email="pipeweld@example.invalid">pipeweld developers</maintainer>
  <license>BSD-3-Clause</license>
  <exec_depend>xacro</exec_depend>
</package>
