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

  Links are uniform boxes of the configured section (width w in the arm plane,
  thickness t along the joint axes) and density rho: mass rho*L*w*t, COM at
  mid-length, box inertia about the COM. Visual and collision are the same box.
  link1 is the plinth carriage: a vertical box of the same section, of length L1
  (the pipe-centre height), hanging from joint 2 down to the floor; mass rho*L1*w*t.
  base_link is the fixed foot of the plinth on the floor (0 kg, written: it never moves).
  electrode_tip holds the torch payload torch_mass [kg] as a point mass (0 kg written too).

  Limits: revolute joints +-joint_limit (default 4 pi: the weld winds some joints
  past +-180 deg; `continuous` is avoided because Pinocchio makes it two
  coordinates), velocity_limit [rad/s], effort_limit [N m]; the plinth has
  [plinth_min, plinth_max] [m], plinth_velocity_limit [m/s], plinth_effort_limit [N].
-->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">

  <!-- A uniform box link of length `length` along its local `axis` ('x' or '-z'). -->
  <xacro:macro name="pipeweld_box_link" params="name length axis rgba">
    <xacro:property name="m" value="${density * length * width * thickness}"/>
    <xacro:if value="${axis == 'x'}">
      <!-- box dims: x = length, y = width (arm plane), z = thickness (joint axis) -->
      <xacro:property name="origin_xyz" value="${0.5 * length} 0 0"/>
      <xacro:property name="size" value="${length} ${width} ${thickness}"/>
      <xacro:property name="ixx" value="${m * (width**2 + thickness**2) / 12.0}"/>
      <xacro:property name="iyy" value="${m * (length**2 + thickness**2) / 12.0}"/>
      <xacro:property name="izz" value="${m * (length**2 + width**2) / 12.0}"/>
    </xacro:if>
    <xacro:if value="${axis == '-z'}">
      <!-- box dims: x = width (arm plane), y = thickness (joint axis), z = length (down) -->
      <xacro:property name="origin_xyz" value="0 0 ${-0.5 * length}"/>
      <xacro:property name="size" value="${width} ${thickness} ${length}"/>
      <xacro:property name="ixx" value="${m * (thickness**2 + length**2) / 12.0}"/>
      <xacro:property name="iyy" value="${m * (width**2 + length**2) / 12.0}"/>
      <xacro:property name="izz" value="${m * (width**2 + thickness**2) / 12.0}"/>
    </xacro:if>
    <link name="${name}">
      <inertial>
        <origin xyz="${origin_xyz}" rpy="0 0 0"/>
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

    <joint name="joint1" type="prismatic">
      <parent link="base_link"/>
      <child link="link1"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <axis xyz="0 0 1"/>
      <limit lower="${plinth_min}" upper="${plinth_max}"
             velocity="${plinth_velocity_limit}" effort="${plinth_effort_limit}"/>
    </joint>
    <xacro:pipeweld_box_link name="link1" length="${L1}" axis="-z" rgba="0.45 0.45 0.50 1"/>

    <xacro:pipeweld_revolute name="joint2" parent="link1" child="link2" xyz="0 0 0" rpy="${pi/2} 0 0"/>
    <xacro:pipeweld_box_link name="link2" length="${L2}" axis="x" rgba="0.95 0.55 0.10 1"/>
    <xacro:pipeweld_revolute name="joint3" parent="link2" child="link3" xyz="${L2} 0 0" rpy="0 0 0"/>
    <xacro:pipeweld_box_link name="link3" length="${L3}" axis="x" rgba="0.95 0.70 0.10 1"/>
    <xacro:pipeweld_revolute name="joint4" parent="link3" child="link4" xyz="${L3} 0 0" rpy="0 0 0"/>
    <xacro:pipeweld_box_link name="link4" length="${L4}" axis="x" rgba="0.95 0.55 0.10 1"/>
    <xacro:pipeweld_revolute name="joint5" parent="link4" child="link5" xyz="${L4} 0 0" rpy="0 0 0"/>
    <xacro:pipeweld_box_link name="link5" length="${L5}" axis="x" rgba="0.95 0.70 0.10 1"/>
    <xacro:pipeweld_revolute name="joint6" parent="link5" child="link6" xyz="${L5} 0 0" rpy="0 0 0"/>
    <xacro:pipeweld_box_link name="link6" length="${L6}" axis="x" rgba="0.95 0.55 0.10 1"/>

    <joint name="electrode_tip_joint" type="fixed">
      <parent link="link6"/>
      <child link="electrode_tip"/>
      <origin xyz="${L6} 0 0" rpy="0 0 0"/>
    </joint>
    <link name="electrode_tip">
      <!-- the torch payload, a point mass at the tip; written even when it is 0 kg -->
      <xacro:pipeweld_point_mass mass="${torch_mass}"/>
    </link>
  </xacro:macro>
</robot>
