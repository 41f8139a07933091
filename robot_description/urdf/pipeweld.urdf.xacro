<?xml version="1.0"?>
<!--
  Top-level robot file: the pipe-welding robot alone, rooted at `world` (the floor,
  on the plinth axis). Parameters: see pipeweld_params.xacro, e.g.
    xacro robot_description/urdf/pipeweld.urdf.xacro config:=my.yaml
-->
<robot name="pipeweld" xmlns:xacro="http://www.ros.org/wiki/xacro"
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
</robot>
