<?xml version="1.0"?>
<!--
  The workcell: the robot, the pipe as a fixed cylinder body at its placement,
  a `seam` frame at the pipe centre in the weld plane (axes parallel to the world
  frame; the seam angle phi is measured in it from +x toward +z, like the joint
  angles), and the floor (its top face at z = 0). The weld plane is the plane of
  link 6 (y = seam_y, see pipeweld_params.xacro), and the pipe is centred on it.
-->
<robot name="pipeweld_workcell" xmlns:xacro="http://www.ros.org/wiki/xacro"
       xmlns:drake="http://drake.mit.edu">
  <xacro:include filename="pipeweld_params.xacro"/>
  <xacro:include filename="pipeweld_macro.xacro"/>
  <!-- MuJoCo reads this element from a URDF (other parsers ignore it): keep the bodies of
       fixed joints (base_link, electrode_tip, torch) instead of fusing them into their parents, so
       the tool frame is a MuJoCo body, and keep the visual geoms (group 1, no contacts). -->
  <mujoco>
    <compiler fusestatic="false" discardvisual="false"/>
  </mujoco>
  <link name="world"/>
  <xacro:pipeweld_arm parent="world"/>

  <!-- The pipe: axis along world y (normal to the arm plane), centre at (d, seam_y, L1). -->
  <joint name="pipe_joint" type="fixed">
    <parent link="world"/>
    <child link="pipe"/>
    <origin xyz="${pipe_distance} ${seam_y} ${L1}" rpy="${pi/2} 0 0"/>
  </joint>
  <link name="pipe">
    <xacro:pipeweld_point_mass mass="0.0"/>  <!-- fixed to the world: its mass is not needed -->
    <visual>
      <geometry><cylinder radius="${pipe_radius}" length="${pipe_length}"/></geometry>
      <material name="pipe_steel"><color rgba="0.20 0.35 0.75 1"/></material>
    </visual>
    <collision>
      <geometry><cylinder radius="${pipe_radius}" length="${pipe_length}"/></geometry>
    </collision>
  </link>

  <joint name="seam_joint" type="fixed">
    <parent link="world"/>
    <child link="seam"/>
    <origin xyz="${pipe_distance} ${seam_y} ${L1}" rpy="0 0 0"/>
  </joint>
  <link name="seam">
    <xacro:pipeweld_point_mass mass="0.0"/>
  </link>

  <!-- The floor under all of it: along x past the arm's reach both ways, along y over the
       pipe and every layer (the column's too) with 1 m to spare, at least 4 m. -->
  <xacro:property name="_floor_y_lo" lazy_eval="false"
    value="${min(seam_y - 0.5 * pipe_length, column_y - 0.5 * column_depth, min(0.0, seam_y) - 0.5 * thickness)}"/>
  <xacro:property name="_floor_y_hi" lazy_eval="false"
    value="${max(seam_y + 0.5 * pipe_length, column_y + 0.5 * column_depth, max(0.0, seam_y) + 0.5 * thickness)}"/>
  <xacro:property name="_floor_depth" value="${max(4.0, _floor_y_hi - _floor_y_lo + 2.0)}" lazy_eval="false"/>
  <xacro:property name="_floor_y" value="${0.5 * (_floor_y_lo + _floor_y_hi)}" lazy_eval="false"/>
  <joint name="floor_joint" type="fixed">
    <parent link="world"/>
    <child link="floor"/>
    <origin xyz="${0.5 * pipe_distance} ${_floor_y} -0.01" rpy="0 0 0"/>
  </joint>
  <link name="floor">
    <xacro:pipeweld_point_mass mass="0.0"/>
    <visual>
      <geometry><box size="${pipe_distance + 2 * (L2 + L3 + L4 + L5 + L6)} ${_floor_depth} 0.02"/></geometry>
      <material name="floor_grey"><color rgba="0.80 0.80 0.78 1"/></material>
    </visual>
    <collision>
      <geometry><box size="${pipe_distance + 2 * (L2 + L3 + L4 + L5 + L6)} ${_floor_depth} 0.02"/></geometry>
    </collision>
  </link>
</robot>
