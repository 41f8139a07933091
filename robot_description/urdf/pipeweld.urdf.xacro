<?xml version="1.0"?>
<!--
  Top-level robot file: the pipe-welding robot alone, rooted at `world` (the floor,
  on the plinth axis). Parameters: see pipeweld_params.xacro, e.g.
    xacro robot_description/urdf/pipeweld.urdf.xacro config:=my.yaml
-->
<robot name="pipeweld" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="pipeweld_params.xacro"/>
  <xacro:include filename="pipeweld_macro.xacro"/>
  <link name="world"/>
  <xacro:pipeweld_arm parent="world"/>
</robot>
