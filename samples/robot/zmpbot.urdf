<?xml version="1.0"?>
<!--
  zmpbot: the zmpkit sample biped, URDF twin of zmpbot.wrl (the source of truth); same numbers.

  Frames: a link frame is its joint frame (joint origin = the VRML Joint translation, no rotation);
  inertial origin = the link's CoM; inertia tensors about the CoM in the link frame.
  WAIST is the root link with no parent joint: a floating base. URDF cannot carry the default base
  pose; with q = 0 the soles are on the floor when WAIST is at z = 0.7 m.
  Joint order (document order = q order): left leg then right leg, each HIP_Y, HIP_R, HIP_P,
  KNEE_P, ANKLE_P, ANKLE_R. Link names = joint names = the VRML Joint names.
  Soles: in the sidecar zmpbot.rsdf (planar_surface LeftFoot / RightFoot), the same rectangles as
  the bottom faces of the sole boxes here.
  Force/torque sensors: URDF has no standard sensor tag; zmpbot uses the urdfdom-style top-level
  <sensor name="lfsensor" type="force_torque"> element with <parent link="..."/> and <origin .../>
  (the sensor frame in the parent link frame: d = 0.04 m above the sole, axes along the link).
  No massless sensor links are added, so the link set is the same as the VRML and MJCF twins.
-->
<robot name="zmpbot">
  <material name="zmpbot_0"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="zmpbot_1"><color rgba="0.35 0.5 0.8 1"/></material>
  <material name="zmpbot_2"><color rgba="0.25 0.25 0.3 1"/></material>
  <material name="zmpbot_3"><color rgba="0.2 0.2 0.2 1"/></material>
  <link name="WAIST">
    <inertial>
      <origin xyz="0 0 0.13333333333333333" rpy="0 0 0"/>
      <mass value="18"/>
      <inertia ixx="0.3618" ixy="0" ixz="0" iyy="0.2904" iyz="0" izz="0.1422"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.14 0.28 0.1"/></geometry>
      <material name="zmpbot_0"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><box size="0.16 0.26 0.3"/></geometry>
      <material name="zmpbot_1"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.14 0.28 0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><box size="0.16 0.26 0.3"/></geometry>
    </collision>
  </link>
  <link name="LLEG_HIP_Y">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00048666666666666666" ixy="0" ixz="0" iyy="0.00048666666666666666" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
      <material name="zmpbot_2"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_HIP_Y" type="revolute">
    <parent link="WAIST"/>
    <child link="LLEG_HIP_Y"/>
    <origin xyz="0 0.09 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="150" velocity="8"/>
  </joint>
  <link name="LLEG_HIP_R">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0008333333333333334" iyz="0" izz="0.0008333333333333334"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.06"/></geometry>
      <material name="zmpbot_2"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.06"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_HIP_R" type="revolute">
    <parent link="LLEG_HIP_Y"/>
    <child link="LLEG_HIP_R"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="0.8" effort="150" velocity="8"/>
  </joint>
  <link name="LLEG_HIP_P">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.020001041666666667" ixy="0" ixz="0" iyy="0.020001041666666667" iyz="0" izz="0.00354375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.25"/></geometry>
      <material name="zmpbot_0"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.25"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_HIP_P" type="revolute">
    <parent link="LLEG_HIP_R"/>
    <child link="LLEG_HIP_P"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.6" effort="150" velocity="8"/>
  </joint>
  <link name="LLEG_KNEE_P">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.014020833333333333" ixy="0" ixz="0" iyy="0.014020833333333333" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
      <material name="zmpbot_0"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_KNEE_P" type="revolute">
    <parent link="LLEG_HIP_P"/>
    <child link="LLEG_KNEE_P"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="150" velocity="8"/>
  </joint>
  <link name="LLEG_ANKLE_P">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.00084" ixy="0" ixz="0" iyy="0.00084" iyz="0" izz="0.00084"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
      <material name="zmpbot_2"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_ANKLE_P" type="revolute">
    <parent link="LLEG_KNEE_P"/>
    <child link="LLEG_ANKLE_P"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="0.9" effort="150" velocity="8"/>
  </joint>
  <link name="LLEG_ANKLE_R">
    <inertial>
      <origin xyz="0.02 0 -0.09" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00012333333333333334" ixy="0" ixz="0" iyy="0.00040666666666666667" iyz="0" izz="0.0005233333333333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.06"/></geometry>
      <material name="zmpbot_2"/>
    </visual>
    <visual>
      <origin xyz="0.02 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.22 0.12 0.02"/></geometry>
      <material name="zmpbot_3"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.02 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.22 0.12 0.02"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_ANKLE_R" type="revolute">
    <parent link="LLEG_ANKLE_P"/>
    <child link="LLEG_ANKLE_R"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="150" velocity="8"/>
  </joint>
  <link name="RLEG_HIP_Y">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00048666666666666666" ixy="0" ixz="0" iyy="0.00048666666666666666" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
      <material name="zmpbot_2"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_HIP_Y" type="revolute">
    <parent link="WAIST"/>
    <child link="RLEG_HIP_Y"/>
    <origin xyz="0 -0.09 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="150" velocity="8"/>
  </joint>
  <link name="RLEG_HIP_R">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0008333333333333334" iyz="0" izz="0.0008333333333333334"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.06"/></geometry>
      <material name="zmpbot_2"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.06"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_HIP_R" type="revolute">
    <parent link="RLEG_HIP_Y"/>
    <child link="RLEG_HIP_R"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.35" effort="150" velocity="8"/>
  </joint>
  <link name="RLEG_HIP_P">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.020001041666666667" ixy="0" ixz="0" iyy="0.020001041666666667" iyz="0" izz="0.00354375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.25"/></geometry>
      <material name="zmpbot_0"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.25"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_HIP_P" type="revolute">
    <parent link="RLEG_HIP_R"/>
    <child link="RLEG_HIP_P"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.6" effort="150" velocity="8"/>
  </joint>
  <link name="RLEG_KNEE_P">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.014020833333333333" ixy="0" ixz="0" iyy="0.014020833333333333" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
      <material name="zmpbot_0"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_KNEE_P" type="revolute">
    <parent link="RLEG_HIP_P"/>
    <child link="RLEG_KNEE_P"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="150" velocity="8"/>
  </joint>
  <link name="RLEG_ANKLE_P">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.00084" ixy="0" ixz="0" iyy="0.00084" iyz="0" izz="0.00084"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
      <material name="zmpbot_2"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_ANKLE_P" type="revolute">
    <parent link="RLEG_KNEE_P"/>
    <child link="RLEG_ANKLE_P"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="0.9" effort="150" velocity="8"/>
  </joint>
  <link name="RLEG_ANKLE_R">
    <inertial>
      <origin xyz="0.02 0 -0.09" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00012333333333333334" ixy="0" ixz="0" iyy="0.00040666666666666667" iyz="0" izz="0.0005233333333333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.06"/></geometry>
      <material name="zmpbot_2"/>
    </visual>
    <visual>
      <origin xyz="0.02 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.22 0.12 0.02"/></geometry>
      <material name="zmpbot_3"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.02 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.22 0.12 0.02"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_ANKLE_R" type="revolute">
    <parent link="RLEG_ANKLE_P"/>
    <child link="RLEG_ANKLE_R"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="150" velocity="8"/>
  </joint>
  <sensor name="lfsensor" type="force_torque" update_rate="1000">
    <parent link="LLEG_ANKLE_R"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
  </sensor>
  <sensor name="rfsensor" type="force_torque" update_rate="1000">
    <parent link="RLEG_ANKLE_R"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
  </sensor>
</robot>
