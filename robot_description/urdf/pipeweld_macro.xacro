<?xml version="1.0"?>
<!--
  The pipe-welding robot with fixed plinth (Emami, Khaleghian, Mahjoob), as a xacro macro.

  Kinematics follow the paper's Eq. (3)/(4). (Its Table 1 lists a_{i-1} one row
  off from Eq. (3)/(4); Eq. (3)/(4) are the intended kinematics.)
    joint1  prismatic along world z: q1 = d1 = height of joint 2 above the floor [m]
    joint2  revolute, at the top of the carriage; its frame is turned by roll +pi/2,
            so that every link frame k = 2..6 has local x along the link, local y in
            the arm plane and local z = world -y: the joint axis normal to the arm
            plane. A positive angle turns the link's x axis toward world +z.
    joint3..joint6  revolute about local z at L_{k-1} along the previous link's x.
    electrode_tip   fixed frame at L6 along link 6's x: the electrode tip.

  The construction (section `construction`, pipeweld/geometry/construction.py): every
  joint axis is parallel to world y, and link k (2..6) lies in its own layer along the
  axes, at world y = (k - 2) * layer_offset (stacked: layer_offset = +-(thickness + gap);
  coplanar: 0). Joint k (3..6) carries the offset of link k from link k-1 in its origin;
  the parent's local z is world -y, so that is local z = -layer_offset. Joint 2's plane is
  y = 0 (link 2's mid-plane). Everything a link holds (visual, collision, inertial) is in
  its link frame, hence in its layer. Offsets along the joint axes leave the torques about
  the axes unchanged (tests/robot/test_description.py checks it against coplanar).

  Links are uniform boxes of the configured section (width w in the arm plane,
  thickness t along the joint axes) and density rho: mass rho*L*w*t, COM at
  mid-length, box inertia about the COM. Visual and collision are the same box.
  Link 6's inertial is the paper's uniform bar of length L6 (joint 6 to the electrode
  tip), but its visual and collision box ends at the back of the torch, at
  L6 - torch_stickout - torch_length: the torch body takes the rest.
  link1 is the plinth carriage (the column): a vertical box of length L1 (the
  pipe-centre height) hanging from joint 2 down to the floor, of mass rho*L1*w*t and
  the inertia of a w x t x L1 box (the paper's; it only translates, so only its mass
  acts). Its frame is on the plinth axis at joint 2 (y = 0); its visual, collision and
  COM are at the column's y (column_y), the box column_depth deep (t when behind link 2;
  all the layers when in_plane).
  Actuators (robot.actuators): the one at joint k is mounted on the link that carries it,
  at J_k: joint k's (3..6) on link k-1 at (L_{k-1}, 0, 0), joint 2's on the carriage link1
  at the top of the column, q1's on base_link (fixed: it does not load the dynamics).
  Each is a fixed child link housing_q<k> with its own <inertial> (a solid cylinder about
  the joint axis: pipeweld/parts/actuators.py; MuJoCo keeps it a body, fusestatic="false",
  the other parsers merge it into its parent) and a <transmission> whose
  <drake:rotor_inertia> and <drake:gear_ratio> give the reflected rotor inertia
  G^2 J_rotor (Drake reads them as such; pipeweld sets Pinocchio's model.armature from
  them). No actuator: none of this is written.
  base_link is the fixed foot of the plinth on the floor (0 kg, written: it never moves).
  electrode_tip holds the torch payload torch_mass [kg] as a point mass (0 kg written too).
  torch is the torch body, a massless cylinder (radius torch_radius, length torch_length)
  coaxial with link 6, from the nozzle (torch_stickout short of the tip) back; its frame
  is at the nozzle, axes as link 6's (its mass is the tip's torch_mass).

  Limits: revolute joints +-joint_limit (default 4 pi: the weld winds some joints
  past +-180 deg; `continuous` is avoided because Pinocchio makes it two
  coordinates), velocity_limit [rad/s], effort_limit [N m]; the plinth has
  [plinth_min, plinth_max] [m], plinth_velocity_limit [m/s], plinth_effort_limit [N].
-->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" xmlns:drake="http://drake.mit.edu">

  <!-- A uniform box link of length `length` along its local `axis` ('x' or '-z').
       `box_length` (default: length) is the drawn and colliding box's length; the
       inertial is always the uniform bar of `length`. `y` [m] shifts everything along
       local y and `box_depth` (default: thickness) is the box's extent along the joint
       axes: both only for the '-z' link, the column (its local y is world y). -->
  <xacro:macro name="pipeweld_box_link" params="name length axis rgba box_length:=-1 y:=0 box_depth:=-1 index:=-1">
    <xacro:property name="m" value="${density * length * width * thickness}"/>
    <xacro:property name="lb" value="${length if box_length &lt; 0 else box_length}"/>
    <xacro:property name="db" value="${thickness if box_depth &lt; 0 else box_depth}"/>
    <xacro:if value="${axis == 'x' and (index &lt; 0 or not link_profiles)}">
      <!-- box dims: x = length, y = width (arm plane), z = thickness (joint axis) -->
      <xacro:property name="com_xyz" value="${0.5 * length} 0 0"/>
      <xacro:property name="origin_xyz" value="${0.5 * lb} 0 0"/>
      <xacro:property name="size" value="${lb} ${width} ${thickness}"/>
      <xacro:property name="ixx" value="${m * (width**2 + thickness**2) / 12.0}"/>
      <xacro:property name="iyy" value="${m * (length**2 + thickness**2) / 12.0}"/>
      <xacro:property name="izz" value="${m * (length**2 + width**2) / 12.0}"/>
    </xacro:if>
    <!-- Link `index` (0 = link 2) of robot.profiles: its catalogue section, as
         pipeweld/parts/profiles.py computes it (rounded corners): depth h in the arm plane
         (local y), breadth b along the joint axis (local z), wall t (tubes); mass per metre
         rho A; izz = m L^2/12 + rho L I_strong, iyy = m L^2/12 + rho L I_weak,
         ixx = rho L (I_strong + I_weak). The box drawn and colliding is the outer h x b. -->
    <xacro:if value="${axis == 'x' and index &gt;= 0 and link_profiles}">
      <xacro:property name="_e" value="${link_sections[index]}"/>
      <xacro:property name="_rho" value="${_e[6]}"/>
      <xacro:property name="_h" value="${_e[1]}"/>
      <xacro:property name="_b" value="${_e[2]}"/>
      <xacro:property name="_t" value="${_e[3]}"/>
      <xacro:property name="_hi" value="${_h - 2.0 * _t if _e[0] == 'tube' else 0.0}"/>
      <xacro:property name="_bi" value="${_b - 2.0 * _t if _e[0] == 'tube' else 0.0}"/>
      <!-- corner radii r_o, r_i: rounded_rectangle's closed form (middle block, two end
           strips, four quarter discs with k = pi/16 - 4/(9 pi), centroid 4r/(3 pi) out) -->
      <xacro:property name="_ro" value="${_e[4]}"/>
      <xacro:property name="_ri" value="${_e[5]}"/>
      <xacro:property name="_k" value="${pi / 16.0 - 4.0 / (9.0 * pi)}"/>
      <xacro:property name="_c" value="${4.0 / (3.0 * pi)}"/>
      <xacro:property name="_ios" value="${_b * (_h - 2 * _ro)**3 / 12.0 + 2.0 * ((_b - 2 * _ro) * _ro**3 / 12.0 + (_b - 2 * _ro) * _ro * (0.5 * (_h - _ro))**2) + 4.0 * (_k * _ro**4 + 0.25 * pi * _ro**2 * (0.5 * _h - _ro + _c * _ro)**2)}"/>
      <xacro:property name="_iis" value="${_bi * (_hi - 2 * _ri)**3 / 12.0 + 2.0 * ((_bi - 2 * _ri) * _ri**3 / 12.0 + (_bi - 2 * _ri) * _ri * (0.5 * (_hi - _ri))**2) + 4.0 * (_k * _ri**4 + 0.25 * pi * _ri**2 * (0.5 * _hi - _ri + _c * _ri)**2)}"/>
      <xacro:property name="_iow" value="${_h * (_b - 2 * _ro)**3 / 12.0 + 2.0 * ((_h - 2 * _ro) * _ro**3 / 12.0 + (_h - 2 * _ro) * _ro * (0.5 * (_b - _ro))**2) + 4.0 * (_k * _ro**4 + 0.25 * pi * _ro**2 * (0.5 * _b - _ro + _c * _ro)**2)}"/>
      <xacro:property name="_iiw" value="${_hi * (_bi - 2 * _ri)**3 / 12.0 + 2.0 * ((_hi - 2 * _ri) * _ri**3 / 12.0 + (_hi - 2 * _ri) * _ri * (0.5 * (_bi - _ri))**2) + 4.0 * (_k * _ri**4 + 0.25 * pi * _ri**2 * (0.5 * _bi - _ri + _c * _ri)**2)}"/>
      <xacro:property name="_is" value="${_ios - _iis}"/>
      <xacro:property name="_iw" value="${_iow - _iiw}"/>
      <xacro:property name="m" value="${_rho * (_h * _b - (4.0 - pi) * _ro**2 - (_hi * _bi - (4.0 - pi) * _ri**2)) * length}"/>
      <xacro:property name="com_xyz" value="${0.5 * length} 0 0"/>
      <xacro:property name="origin_xyz" value="${0.5 * lb} 0 0"/>
      <xacro:property name="size" value="${lb} ${_h} ${_b}"/>
      <xacro:property name="ixx" value="${_rho * length * (_is + _iw)}"/>
      <xacro:property name="iyy" value="${m * length**2 / 12.0 + _rho * length * _iw}"/>
      <xacro:property name="izz" value="${m * length**2 / 12.0 + _rho * length * _is}"/>
    </xacro:if>
    <xacro:if value="${axis == '-z'}">
      <!-- box dims: x = width (arm plane), y = thickness (joint axis), z = length (down) -->
      <xacro:property name="com_xyz" value="0 ${y} ${-0.5 * length}"/>
      <xacro:property name="origin_xyz" value="0 ${y} ${-0.5 * lb}"/>
      <xacro:property name="size" value="${width} ${db} ${lb}"/>
      <xacro:property name="ixx" value="${m * (thickness**2 + length**2) / 12.0}"/>
      <xacro:property name="iyy" value="${m * (width**2 + length**2) / 12.0}"/>
      <xacro:property name="izz" value="${m * (width**2 + thickness**2) / 12.0}"/>
    </xacro:if>
    <link name="${name}">
      <inertial>
        <origin xyz="${com_xyz}" rpy="0 0 0"/>
        <mass value="${m}"/>
        <inertia ixx="${ixx}" ixy="0" ixz="0" iyy="${iyy}" iyz="0" izz="${izz}"/>
      </inertial>
      <visual>
        <origin xyz="${origin_xyz}" rpy="0 0 0"/>
        <geometry><box size="${size}"/></geometry>
        <material name="${name}_plexiglas"><color rgba="${rgba}"/></material>
      </visual>
      <collision>
        <origin xyz="${origin_xyz}" rpy="0 0 0"/>
        <geometry><box size="${size}"/></geometry>
      </collision>
    </link>
  </xacro:macro>

  <!-- A point mass at the link frame origin. Every link has an <inertial>, also when
       massless: PyBullet gives a link without one 1 kg (and MuJoCo would take its mass from
       its geoms), while Pinocchio and urdfdom take 0 kg. -->
  <xacro:macro name="pipeweld_point_mass" params="mass">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="${mass}"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </xacro:macro>

  <!-- The actuator of joint q (robot.actuators, when one is mounted there): a fixed child
       link `housing_q<q>` of `parent` at `xyz`, a solid cylinder of the actuator's mass whose
       axis is the joint's (`axis`, 'y' or 'z' of the parent frame), and a <transmission>
       carrying the rotor side: <drake:rotor_inertia> (rotor plus gearbox input, kg m^2) and
       <drake:gear_ratio> (motor radians per joint radian; q1: per metre), Drake's URDF
       convention (reflected inertia = rotor_inertia * gear_ratio^2), and the same ratio as
       <mechanicalReduction> (ros_control). pipeweld.robot.model reads it into model.armature. -->
  <xacro:macro name="pipeweld_actuator" params="q parent xyz axis">
    <xacro:property name="a" value="${actuators[q - 1]}"/>
    <xacro:if value="${len(a) == 6}">
      <joint name="housing_q${q}_joint" type="fixed">
        <parent link="${parent}"/>
        <child link="housing_q${q}"/>
        <origin xyz="${xyz}" rpy="0 0 0"/>
      </joint>
      <link name="housing_q${q}">
        <inertial>
          <origin xyz="0 0 0" rpy="0 0 0"/>
          <mass value="${float(a[1])}"/>
          <xacro:if value="${axis == 'z'}">
            <inertia ixx="${float(a[2])}" ixy="0" ixz="0" iyy="${float(a[2])}" iyz="0" izz="${float(a[3])}"/>
          </xacro:if>
          <xacro:if value="${axis == 'y'}">
            <inertia ixx="${float(a[2])}" ixy="0" ixz="0" iyy="${float(a[3])}" iyz="0" izz="${float(a[2])}"/>
          </xacro:if>
        </inertial>
      </link>
      <transmission name="joint${q}_transmission">
        <type>transmission_interface/SimpleTransmission</type>
        <joint name="joint${q}">
          <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
        </joint>
        <actuator name="q${q}:${a[0]}">
          <mechanicalReduction>${float(a[5])}</mechanicalReduction>
          <drake:rotor_inertia value="${float(a[4])}"/>
          <drake:gear_ratio value="${float(a[5])}"/>
        </actuator>
      </transmission>
    </xacro:if>
  </xacro:macro>

  <xacro:macro name="pipeweld_revolute" params="name parent child xyz rpy">
    <joint name="${name}" type="revolute">
      <parent link="${parent}"/>
      <child link="${child}"/>
      <origin xyz="${xyz}" rpy="${rpy}"/>
      <axis xyz="0 0 1"/>
      <limit lower="${-joint_limit}" upper="${joint_limit}"
             velocity="${velocity_limit}" effort="${effort_limit}"/>
    </joint>
  </xacro:macro>

  <!-- The arm: plinth foot, carriage and links 2..6, attached to `parent` at the floor. -->
  <xacro:macro name="pipeweld_arm" params="parent">
    <joint name="plinth_base_joint" type="fixed">
      <parent link="${parent}"/>
      <child link="base_link"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
    </joint>
    <link name="base_link">
      <!-- explicitly massless: without <inertial> PyBullet gives a link 1 kg -->
      <xacro:pipeweld_point_mass mass="0.0"/>
      <visual>
        <origin xyz="0 0 0.01" rpy="0 0 0"/>
        <geometry><box size="0.3 0.3 0.02"/></geometry>
        <material name="plinth_steel"><color rgba="0.35 0.35 0.38 1"/></material>
      </visual>
    </link>

    <xacro:pipeweld_actuator q="1" parent="base_link" xyz="0 0 0" axis="z"/>

    <joint name="joint1" type="prismatic">
      <parent link="base_link"/>
      <child link="link1"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <axis xyz="0 0 1"/>
      <limit lower="${plinth_min}" upper="${plinth_max}"
             velocity="${plinth_velocity_limit}" effort="${plinth_effort_limit}"/>
    </joint>
    <xacro:pipeweld_box_link name="link1" length="${L1}" axis="-z" rgba="0.45 0.45 0.50 1"
                             y="${column_y}" box_depth="${column_depth}"/>

    <xacro:pipeweld_actuator q="2" parent="link1" xyz="0 0 0" axis="y"/>

    <!-- Joint k carries link k's layer offset: local z = world -y, so z = -layer_offset. -->
    <xacro:pipeweld_revolute name="joint2" parent="link1" child="link2" xyz="0 0 0" rpy="${pi/2} 0 0"/>
    <xacro:pipeweld_box_link name="link2" length="${L2}" axis="x" index="0" rgba="0.95 0.55 0.10 1"/>
    <xacro:pipeweld_actuator q="3" parent="link2" xyz="${L2} 0 0" axis="z"/>
    <xacro:pipeweld_revolute name="joint3" parent="link2" child="link3" xyz="${L2} 0 ${-layer_offset if layer_offset != 0 else 0}" rpy="0 0 0"/>
    <xacro:pipeweld_box_link name="link3" length="${L3}" axis="x" index="1" rgba="0.95 0.70 0.10 1"/>
    <xacro:pipeweld_actuator q="4" parent="link3" xyz="${L3} 0 0" axis="z"/>
    <xacro:pipeweld_revolute name="joint4" parent="link3" child="link4" xyz="${L3} 0 ${-layer_offset if layer_offset != 0 else 0}" rpy="0 0 0"/>
    <xacro:pipeweld_box_link name="link4" length="${L4}" axis="x" index="2" rgba="0.95 0.55 0.10 1"/>
    <xacro:pipeweld_actuator q="5" parent="link4" xyz="${L4} 0 0" axis="z"/>
    <xacro:pipeweld_revolute name="joint5" parent="link4" child="link5" xyz="${L4} 0 ${-layer_offset if layer_offset != 0 else 0}" rpy="0 0 0"/>
    <xacro:pipeweld_box_link name="link5" length="${L5}" axis="x" index="3" rgba="0.95 0.70 0.10 1"/>
    <xacro:pipeweld_actuator q="6" parent="link5" xyz="${L5} 0 0" axis="z"/>
    <xacro:pipeweld_revolute name="joint6" parent="link5" child="link6" xyz="${L5} 0 ${-layer_offset if layer_offset != 0 else 0}" rpy="0 0 0"/>
    <!-- inertial: the paper's uniform bar of length L6; the box ends at the torch's back -->
    <xacro:pipeweld_box_link name="link6" length="${L6}" axis="x" index="4" rgba="0.95 0.55 0.10 1"
                             box_length="${link6_body_length}"/>

    <joint name="electrode_tip_joint" type="fixed">
      <parent link="link6"/>
      <child link="electrode_tip"/>
      <origin xyz="${L6} 0 0" rpy="0 0 0"/>
    </joint>
    <link name="electrode_tip">
      <!-- the torch payload, a point mass at the tip; written even when it is 0 kg -->
      <xacro:pipeweld_point_mass mass="${torch_mass}"/>
    </link>

    <!-- The torch body: frame at the nozzle, the cylinder (axis local z) turned onto
         link 6's x and reaching back over torch_length. -->
    <joint name="torch_joint" type="fixed">
      <parent link="link6"/>
      <child link="torch"/>
      <origin xyz="${L6 - torch_stickout} 0 0" rpy="0 0 0"/>
    </joint>
    <link name="torch">
      <!-- massless: the torch's mass is robot.torch_mass at electrode_tip -->
      <xacro:pipeweld_point_mass mass="0.0"/>
      <visual>
        <origin xyz="${-0.5 * torch_length} 0 0" rpy="0 ${pi/2} 0"/>
        <geometry><cylinder radius="${torch_radius}" length="${torch_length}"/></geometry>
        <material name="torch_copper"><color rgba="0.72 0.45 0.20 1"/></material>
      </visual>
      <collision>
        <origin xyz="${-0.5 * torch_length} 0 0" rpy="0 ${pi/2} 0"/>
        <geometry><cylinder radius="${torch_radius}" length="${torch_length}"/></geometry>
      </collision>
    </link>
  </xacro:macro>
</robot>
