<?xml version="1.0"?>
<!--
  The workcell: the robot, the pipe as a fixed cylinder body at its placement,
  a `seam` frame at the pipe centre in the weld plane (axes parallel to the world
  frame; the seam angle phi is measured in it from +x toward +z, like the joint
  angles), and the floor (its top face at z = 0).
-->
<robot name="pipeweld_workcell" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="pipeweld_params.xacro"/>
  <xacro:include filename="pipeweld_macro.xacro"/>
  <!-- MuJoCo reads this element from a URDF (other parsers ignore it): keep the bodies of
       fixed joints (base_link, electrode_tip) instead of fusing them into their parents, so
       the tool frame is a MuJoCo body, and keep the visual geoms (group 1, no contacts). -->
  <mujoco>
    <compiler fusestatic="false" discardvisual="false"/>
  </mujoco>
  <link name="world"/>
  <xacro:pipeweld_arm parent="world"/>

  <!-- The pipe: axis along world y (normal to the arm plane), centre at (d, 0, L1). -->
  <joint name="pipe_joint" type="fixed">
    <parent link="world"/>
    <child link="pipe"/>
    <origin xyz="${pipe_distance} 0 ${L1}" rpy="${pi/2} 0 0"/>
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
    <origin xyz="${pipe_distance} 0 ${L1}" rpy="0 0 0"/>
  </joint>
  <link name="seam">
    <xacro:pipeweld_point_mass mass="0.0"/>
  </link>

  <joint name="floor_joint" type="fixed">
    <parent link="world"/>
    <child link="floor"/>
    <origin xyz="${0.5 * pipe_distance} 0 -0.01" rpy="0 0 0"/>
  </joint>
  <link name="floor">
    <xacro:pipeweld_point_mass mass="0.0"/>
    <visual>
      <geometry><box size="${pipe_distance + 2 * (L2 + L3 + L4 + L5 + L6)} 4.0 0.02"/></geometry>
      <material name="floor_grey"><color rgba="0.80 0.80 0.78 1"/></material>
    </visual>
    <collision>
      <geometry><box size="${pipe_distance + 2 * (L2 + L3 + L4 + L5 + L6)} 4.0 0.02"/></geometry>
    </collision>
  </link>
</robot>
