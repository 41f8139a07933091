<?xml version="1.0"?>
<!--
  Parameters of the pipe-welding robot, read from a pipeweld YAML configuration
  (xacro load_yaml) and individually overridable as xacro args, e.g.
    xacro robot_description/urdf/pipeweld.urdf.xacro config:=my.yaml L2:=3.0 density:=1180
  A relative config path is taken relative to the current directory ($PWD).
  Without config:=, the paper configuration ../config/paper.yaml is used. SI units.
-->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="config" default=""/>
  <xacro:arg name="L1" default=""/>  <!-- joint-2 height = pipe centre height = carriage length [m]; empty: from the YAML -->
  <xacro:arg name="L2" default=""/>  <!-- link 2 length [m]; empty: from the YAML -->
  <xacro:arg name="L3" default=""/>  <!-- link 3 length [m]; empty: from the YAML -->
  <xacro:arg name="L4" default=""/>  <!-- link 4 length [m]; empty: from the YAML -->
  <xacro:arg name="L5" default=""/>  <!-- link 5 length [m]; empty: from the YAML -->
  <xacro:arg name="L6" default=""/>  <!-- link 6 length, joint 6 to electrode tip [m]; empty: from the YAML -->
  <xacro:arg name="width" default=""/>  <!-- link section in the arm plane [m]; empty: from the YAML -->
  <xacro:arg name="thickness" default=""/>  <!-- link section along the joint axes [m]; empty: from the YAML -->
  <xacro:arg name="density" default=""/>  <!-- link material density [kg/m^3]; empty: from the YAML -->
  <xacro:arg name="torch_mass" default=""/>  <!-- payload at the electrode tip [kg]; empty: from the YAML -->
  <xacro:arg name="joint_limit" default=""/>  <!-- revolute joints move in [-joint_limit, joint_limit] [rad]; empty: from the YAML -->
  <xacro:arg name="velocity_limit" default=""/>  <!-- revolute speed limit [rad/s]; empty: from the YAML -->
  <xacro:arg name="effort_limit" default=""/>  <!-- revolute torque limit [N m]; empty: from the YAML -->
  <xacro:arg name="plinth_min" default=""/>  <!-- plinth joint lower limit [m]; empty: from the YAML -->
  <xacro:arg name="plinth_max" default=""/>  <!-- plinth joint upper limit [m]; empty: from the YAML -->
  <xacro:arg name="plinth_velocity_limit" default=""/>  <!-- plinth speed limit [m/s]; empty: from the YAML -->
  <xacro:arg name="plinth_effort_limit" default=""/>  <!-- plinth force limit [N]; empty: from the YAML -->
  <xacro:arg name="pipe_diameter" default=""/>  <!-- pipe outer diameter [m]; empty: from the YAML -->
  <xacro:arg name="pipe_distance" default=""/>  <!-- plinth axis to pipe axis, horizontal [m]; empty: from the YAML -->
  <xacro:arg name="pipe_length" default=""/>  <!-- pipe body length along its axis [m]; empty: from the YAML -->
  <xacro:property name="_cwd" value="$(optenv PWD .)" lazy_eval="false"/>
  <xacro:property name="_config_arg" value="${xacro.arg('config')}" lazy_eval="false"/>
  <xacro:property name="config_path" lazy_eval="false"
    value="${_config_arg if _config_arg.startswith('/') else (_cwd + '/' + _config_arg if _config_arg else '../config/paper.yaml')}"/>
  <xacro:property name="cfg" value="${xacro.load_yaml(config_path)}" lazy_eval="false"/>
  <xacro:property name="L1" lazy_eval="false"
    value="${float(xacro.arg('L1')) if xacro.arg('L1') != '' else float(cfg['pipe']['centre_height'])}"/>
  <xacro:property name="L2" lazy_eval="false"
    value="${float(xacro.arg('L2')) if xacro.arg('L2') != '' else float(cfg['robot']['link_lengths'][0])}"/>
  <xacro:property name="L3" lazy_eval="false"
    value="${float(xacro.arg('L3')) if xacro.arg('L3') != '' else float(cfg['robot']['link_lengths'][1])}"/>
  <xacro:property name="L4" lazy_eval="false"
    value="${float(xacro.arg('L4')) if xacro.arg('L4') != '' else float(cfg['robot']['link_lengths'][2])}"/>
  <xacro:property name="L5" lazy_eval="false"
    value="${float(xacro.arg('L5')) if xacro.arg('L5') != '' else float(cfg['robot']['link_lengths'][3])}"/>
  <xacro:property name="L6" lazy_eval="false"
    value="${float(xacro.arg('L6')) if xacro.arg('L6') != '' else float(cfg['robot']['link_lengths'][4])}"/>
  <xacro:property name="width" lazy_eval="false"
    value="${float(xacro.arg('width')) if xacro.arg('width') != '' else float(cfg['robot']['width'])}"/>
  <xacro:property name="thickness" lazy_eval="false"
    value="${float(xacro.arg('thickness')) if xacro.arg('thickness') != '' else float(cfg['robot']['thickness'])}"/>
  <xacro:property name="density" lazy_eval="false"
    value="${float(xacro.arg('density')) if xacro.arg('density') != '' else float(cfg['robot']['density'])}"/>
  <xacro:property name="torch_mass" lazy_eval="false"
    value="${float(xacro.arg('torch_mass')) if xacro.arg('torch_mass') != '' else float(cfg['robot']['torch_mass'])}"/>
  <xacro:property name="joint_limit" lazy_eval="false"
    value="${float(xacro.arg('joint_limit')) if xacro.arg('joint_limit') != '' else float(cfg['robot']['joint_limit'])}"/>
  <xacro:property name="velocity_limit" lazy_eval="false"
    value="${float(xacro.arg('velocity_limit')) if xacro.arg('velocity_limit') != '' else float(cfg['robot']['velocity_limit'])}"/>
  <xacro:property name="effort_limit" lazy_eval="false"
    value="${float(xacro.arg('effort_limit')) if xacro.arg('effort_limit') != '' else float(cfg['robot']['effort_limit'])}"/>
  <xacro:property name="plinth_min" lazy_eval="false"
    value="${float(xacro.arg('plinth_min')) if xacro.arg('plinth_min') != '' else float(cfg['robot']['plinth_travel'][0])}"/>
  <xacro:property name="plinth_max" lazy_eval="false"
    value="${float(xacro.arg('plinth_max')) if xacro.arg('plinth_max') != '' else float(cfg['robot']['plinth_travel'][1])}"/>
  <xacro:property name="plinth_velocity_limit" lazy_eval="false"
    value="${float(xacro.arg('plinth_velocity_limit')) if xacro.arg('plinth_velocity_limit') != '' else float(cfg['robot']['plinth_velocity_limit'])}"/>
  <xacro:property name="plinth_effort_limit" lazy_eval="false"
    value="${float(xacro.arg('plinth_effort_limit')) if xacro.arg('plinth_effort_limit') != '' else float(cfg['robot']['plinth_effort_limit'])}"/>
  <xacro:property name="pipe_diameter" lazy_eval="false"
    value="${float(xacro.arg('pipe_diameter')) if xacro.arg('pipe_diameter') != '' else float(cfg['pipe']['diameter'])}"/>
  <xacro:property name="pipe_distance" lazy_eval="false"
    value="${float(xacro.arg('pipe_distance')) if xacro.arg('pipe_distance') != '' else float(cfg['pipe']['distance'])}"/>
  <xacro:property name="pipe_length" lazy_eval="false"
    value="${float(xacro.arg('pipe_length')) if xacro.arg('pipe_length') != '' else float(cfg['pipe']['length'])}"/>
  <!-- Derived values -->
  <xacro:property name="pipe_radius" value="${0.5 * pipe_diameter}" lazy_eval="false"/>
</robot>
