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
  <xacro:arg name="profiles" default=""/>  <!-- catalogue profiles of links 2..6, comma-separated; [] = none (the solid width x thickness); empty: from the YAML -->
  <xacro:arg name="profile_sections" default=""/>  <!-- each profiled link's section "kind h b t r_o r_i density" [m, kg/m^3], ;-separated in link order (pipeweld passes the values its catalogue holds); empty: from ../config/profiles.yaml -->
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
  <xacro:arg name="construction_kind" default=""/>  <!-- stacked or coplanar links; empty: from the YAML, else stacked -->
  <xacro:arg name="construction_gap" default=""/>  <!-- axial gap between neighbouring link layers [m]; empty: from the YAML, else 0.006 -->
  <xacro:arg name="construction_side" default=""/>  <!-- +y or -y: where each next link is mounted; empty: from the YAML, else +y -->
  <xacro:arg name="construction_column" default=""/>  <!-- auto, behind or in_plane; empty: from the YAML (or planner.plinth_obstacle), else auto -->
  <xacro:arg name="torch_length" default=""/>  <!-- torch body length along link 6 [m]; empty: from the YAML, else 0.25 -->
  <xacro:arg name="torch_radius" default=""/>  <!-- torch body radius [m]; empty: from the YAML, else 0.015 -->
  <xacro:arg name="torch_stickout" default=""/>  <!-- nozzle to electrode tip [m]; empty: from the YAML, else 0.015 -->
  <xacro:arg name="actuator_q1" default=""/>  <!-- q1's actuator: "name mass transverse_inertia axial_inertia rotor_inertia joint_ratio" (SI), or none (no actuator at q1); empty: from the YAML (which must name none); pipeweld passes it -->
  <xacro:arg name="actuator_q2" default=""/>  <!-- q2's actuator, as actuator_q1 -->
  <xacro:arg name="actuator_q3" default=""/>  <!-- q3's actuator, as actuator_q1 -->
  <xacro:arg name="actuator_q4" default=""/>  <!-- q4's actuator, as actuator_q1 -->
  <xacro:arg name="actuator_q5" default=""/>  <!-- q5's actuator, as actuator_q1 -->
  <xacro:arg name="actuator_q6" default=""/>  <!-- q6's actuator, as actuator_q1 -->
  <xacro:property name="_cwd" value="$(optenv PWD .)" lazy_eval="false"/>
  <xacro:property name="_config_arg" value="${xacro.arg('config')}" lazy_eval="false"/>
  <xacro:property name="config_path" lazy_eval="false"
    value="${_config_arg if _config_arg.startswith('/') else (_cwd + '/' + _config_arg if _config_arg else '../config/paper.yaml')}"/>
  <!-- cfg and what is read from it are lazy (xacro's default): loaded only when an arg is
       left empty, as pipeweld's render (which passes every arg) never does. -->
  <xacro:property name="cfg" value="${xacro.load_yaml(config_path)}"/>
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
  <!-- The construction and torch sections; a YAML without them gets pipeweld's defaults
       (pipeweld/config.py), and the legacy key planner.plinth_obstacle maps to
       construction.column (true: in_plane, false: behind), as pipeweld's loader does. -->
  <xacro:property name="_construction" value="${cfg.get('construction') or dict()}"/>
  <xacro:property name="_torch" value="${cfg.get('torch') or dict()}"/>
  <xacro:property name="_planner" value="${cfg.get('planner') or dict()}"/>
  <xacro:property name="construction_kind" lazy_eval="false"
    value="${xacro.arg('construction_kind') if xacro.arg('construction_kind') != '' else str(_construction.get('kind', 'stacked'))}"/>
  <xacro:property name="construction_gap" lazy_eval="false"
    value="${float(xacro.arg('construction_gap')) if xacro.arg('construction_gap') != '' else float(_construction.get('gap', 0.006))}"/>
  <xacro:property name="construction_side" lazy_eval="false"
    value="${xacro.arg('construction_side') if xacro.arg('construction_side') != '' else str(_construction.get('side', '+y'))}"/>
  <xacro:property name="_legacy_column"
    value="${('in_plane' if _planner['plinth_obstacle'] else 'behind') if 'plinth_obstacle' in _planner else 'auto'}"/>
  <xacro:property name="construction_column" lazy_eval="false"
    value="${xacro.arg('construction_column') if xacro.arg('construction_column') != '' else str(_construction.get('column', _legacy_column))}"/>
  <xacro:property name="torch_length" lazy_eval="false"
    value="${float(xacro.arg('torch_length')) if xacro.arg('torch_length') != '' else float(_torch.get('length', 0.25))}"/>
  <xacro:property name="torch_radius" lazy_eval="false"
    value="${float(xacro.arg('torch_radius')) if xacro.arg('torch_radius') != '' else float(_torch.get('radius', 0.015))}"/>
  <xacro:property name="torch_stickout" lazy_eval="false"
    value="${float(xacro.arg('torch_stickout')) if xacro.arg('torch_stickout') != '' else float(_torch.get('stickout', 0.015))}"/>
  <!-- The actuators (robot.actuators): their mass properties come from pipeweld's catalogue
       (pipeweld/parts/actuators.py) through the args actuator_q1..q6, which pipeweld's render
       always passes ("none" where no actuator is mounted, so the YAML is not read). A YAML that names actuators without those args is refused: the
       catalogue's lookup (series, sizes, ratios, the housing estimate) is not repeated here. -->
  <xacro:property name="_yaml_actuators" value="${cfg.get('robot', dict()).get('actuators') or list()}"/>
  <xacro:property name="actuators" lazy_eval="false"
    value="${[((list() if xacro.arg('actuator_q%d' % k) == 'none' else xacro.arg('actuator_q%d' % k).split()) if xacro.arg('actuator_q%d' % k) != '' else (xacro.fatal('robot.actuators names %s for q%d: render with pipeweld (pipeweld urdf), which passes its mass properties as actuator_q%d' % (_yaml_actuators[k - 1], k, k)) if len(_yaml_actuators) == 6 and _yaml_actuators[k - 1] else list())) for k in [1, 2, 3, 4, 5, 6]]}"/>
  <!-- Link profiles (robot.profiles): names of ../config/profiles.yaml, the catalogue that
       pipeweld/parts/profiles.py reads too; [] or absent = the paper's solid links. -->
  <xacro:property name="_profiles_arg" value="${xacro.arg('profiles')}" lazy_eval="false"/>
  <xacro:property name="link_profiles" lazy_eval="false"
    value="${([] if _profiles_arg == '[]' else _profiles_arg.split(',')) if _profiles_arg != '' else list(cfg['robot'].get('profiles') or [])}"/>
  <!-- Lazy: the catalogue is parsed only when a link has a profile and no profile_sections
       are given. link_sections[k]: [kind, h, b, t, r_o, r_i, density] of link k + 2 [m, kg/m^3]. -->
  <xacro:property name="profile_catalogue" value="${xacro.load_yaml('../config/profiles.yaml')}"/>
  <xacro:property name="profile_entries"
    value="${dict([(e['name'], e) for e in profile_catalogue['profiles']])}"/>
  <xacro:property name="_sections_arg" value="${xacro.arg('profile_sections')}" lazy_eval="false"/>
  <xacro:property name="link_sections"
    value="${[[w[0]] + [float(v) for v in w[1:]] for w in [s.split() for s in _sections_arg.split(';')]] if _sections_arg != '' else [[profile_entries[n]['kind'], float(profile_entries[n]['depth_mm']) * 1e-3, float(profile_entries[n]['breadth_mm']) * 1e-3, float(profile_entries[n].get('wall_mm', 0.0)) * 1e-3, float(profile_entries[n].get('outer_radius_mm', 0.0)) * 1e-3, float(profile_entries[n].get('inner_radius_mm', 0.0)) * 1e-3, float(profile_catalogue['materials'][profile_entries[n]['material']]['density'])] for n in link_profiles]}"/>
  <!-- Derived values -->
  <!-- The construction (pipeweld/geometry/construction.py, arm_layout): link k (2..6) lies
       in layer k - 2, at world y = layer_sign * (k - 2) * layer_pitch; the column behind
       link 2 (one pitch, at least thickness + gap, the other way) or, in_plane, spanning
       the layers of links 2..6; the seam in the plane of link 6. -->
  <xacro:property name="layer_sign" value="${1.0 if construction_side == '+y' else -1.0}" lazy_eval="false"/>
  <xacro:property name="layer_pitch" lazy_eval="false"
    value="${thickness + construction_gap if construction_kind == 'stacked' else 0.0}"/>
  <xacro:property name="layer_offset" value="${layer_sign * layer_pitch}" lazy_eval="false"/>  <!-- world y of link k+1 from link k [m] -->
  <xacro:property name="seam_y" value="${layer_sign * 4 * layer_pitch}" lazy_eval="false"/>
  <xacro:property name="column_in_plane" lazy_eval="false"
    value="${construction_kind == 'coplanar' if construction_column == 'auto' else construction_column == 'in_plane'}"/>
  <xacro:property name="column_y" lazy_eval="false"
    value="${0.5 * (min(0.0, seam_y) + max(0.0, seam_y)) if column_in_plane else -layer_sign * max(layer_pitch, thickness + construction_gap)}"/>
  <xacro:property name="column_depth" lazy_eval="false"
    value="${2.0 * (0.5 * (max(0.0, seam_y) - min(0.0, seam_y)) + 0.5 * thickness) if column_in_plane else thickness}"/>
  <!-- Link 6's bar ends at the back of the torch: tip - stickout - torch length. -->
  <xacro:property name="link6_body_length" value="${L6 - (torch_stickout + torch_length)}" lazy_eval="false"/>
  <xacro:property name="pipe_radius" value="${0.5 * pipe_diameter}" lazy_eval="false"/>
</robot>
