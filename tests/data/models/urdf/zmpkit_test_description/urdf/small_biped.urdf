<?xml version="1.0"?>
<!-- A small biped for zmpkit's URDF loader and kinematics oracle tests: every joint type the
     loader models, rotated joint frames, a general (non-unit, off-axis) joint axis, rotated
     inertial frames with products of inertia, all four geometry kinds, materials, and feet
     with collision boxes (no rsdf file: the soles come from the boxes). -->
<robot name="small_biped">
  <material name="blue">
    <color rgba="0.1 0.2 0.9 1"/>
  </material>

  <link name="pelvis">
    <inertial>
      <origin xyz="0.01 -0.02 0.05" rpy="0.1 -0.2 0.3"/>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0.001" ixz="-0.002" iyy="0.04" iyz="0.003" izz="0.03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.1"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.1"/></geometry>
    </collision>
  </link>

  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
      <material name="red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
  </link>
  <link name="l_shin">
    <inertial>
      <origin xyz="0.005 0 -0.14" rpy="0 0.05 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.0015"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
  </link>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.03 0 -0.04" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://zmpkit_test_description/meshes/foot.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.03 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.16 0.08 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.03 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.2 0.1 0.02"/></geometry>
    </collision>
  </link>

  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <link name="r_shin">
    <inertial>
      <origin xyz="0 0 -0.14"/>
      <mass value="0.9"/>
      <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.0015"/>
    </inertial>
  </link>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.03 0 -0.04"/>
      <mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
    <collision>
      <origin xyz="0.03 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.2 0.1 0.02"/></geometry>
    </collision>
  </link>

  <link name="torso_slider">
    <inertial>
      <origin xyz="0 0 0.1"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.08"/>
      <mass value="0.7"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <link name="imu_frame"/>

  <joint name="l_hip" type="revolute">
    <origin xyz="0 0.1 -0.05" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 1 0"/>
    <parent link="pelvis"/>
    <child link="l_thigh"/>
    <limit lower="-1.5" upper="1.0" effort="50" velocity="6"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="1 2 0.5"/>
    <parent link="l_thigh"/>
    <child link="l_shin"/>
    <limit lower="0" upper="2.2" effort="50" velocity="6"/>
  </joint>
  <joint name="l_ankle" type="revolute">
    <origin xyz="0 0 -0.28" rpy="-0.2 0 0.1"/>
    <axis xyz="0 1 0"/>
    <parent link="l_shin"/>
    <child link="l_foot"/>
    <limit lower="-0.8" upper="0.8" effort="30" velocity="6"/>
  </joint>
  <joint name="r_hip" type="revolute">
    <origin xyz="0 -0.1 -0.05" rpy="-0.1 0.2 -0.3"/>
    <axis xyz="-1 0 0"/>
    <parent link="pelvis"/>
    <child link="r_thigh"/>
    <limit lower="-1.0" upper="1.0" effort="50" velocity="6"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <origin xyz="0 0 -0.3"/>
    <axis xyz="0 1 0"/>
    <parent link="r_thigh"/>
    <child link="r_shin"/>
    <limit lower="0" upper="2.2" effort="50" velocity="6"/>
  </joint>
  <joint name="r_ankle" type="revolute">
    <origin xyz="0 0 -0.28" rpy="0 0.3 0"/>
    <axis xyz="0 0 1"/>
    <parent link="r_shin"/>
    <child link="r_foot"/>
    <limit lower="-0.8" upper="0.8" effort="30" velocity="6"/>
  </joint>
  <joint name="waist_lift" type="prismatic">
    <origin xyz="0 0 0.1" rpy="0 0.1 0"/>
    <axis xyz="0 0 1"/>
    <parent link="pelvis"/>
    <child link="torso_slider"/>
    <limit lower="-0.05" upper="0.1" effort="200" velocity="0.5"/>
  </joint>
  <joint name="neck" type="continuous">
    <origin xyz="0 0 0.25" rpy="0 0 1.0"/>
    <axis xyz="0 0 1"/>
    <parent link="torso_slider"/>
    <child link="head"/>
    <limit effort="5" velocity="3"/>
  </joint>
  <joint name="imu" type="fixed">
    <origin xyz="0.05 0 0.1" rpy="3.14159 0 0"/>
    <parent link="torso_slider"/>
    <child link="imu_frame"/>
  </joint>
</robot>
