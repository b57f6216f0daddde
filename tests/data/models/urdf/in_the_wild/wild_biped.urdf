<?xml version="1.0"?>
<!-- A small biped written the way generated URDFs in the wild are (iCub's, Choreonoid's export):
     feet drawn only by an STL mesh (foot_sole.stl, made by make_foot_stl.py), a massless l_sole
     frame, zero axes on fixed joints, a material defined nowhere, iDynTree force/torque sensors
     on a joint and on a link, <gazebo> and <transmission> blocks. -->
<robot name="wild_biped">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="10.0"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 0 -0.2"/>
      <mass value="3.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <origin xyz="0 0.1 0"/>
    <axis xyz="0 1 0"/>
    <parent link="pelvis"/>
    <child link="l_shank"/>
    <limit lower="-1.5" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.02 0 -0.02"/>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="foot_sole.stl" scale="0.001 0.001 0.001"/>
      </geometry>
      <material name="choreonoid_undefined_colour"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="foot_sole.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>
  <joint name="l_foot_ft_sensor" type="fixed">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 0 0"/>
    <parent link="l_shank"/>
    <child link="l_foot"/>
  </joint>
  <link name="l_sole"/>
  <joint name="l_sole_fixed_joint" type="fixed">
    <origin xyz="0.02 -0.005 -0.03" rpy="0 0 0"/>
    <axis xyz="0 0 0"/>
    <parent link="l_foot"/>
    <child link="l_sole"/>
  </joint>
  <link name="r_shank">
    <inertial>
      <origin xyz="0 0 -0.2"/>
      <mass value="3.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <origin xyz="0 -0.1 0"/>
    <axis xyz="0 1 0"/>
    <parent link="pelvis"/>
    <child link="r_shank"/>
    <limit lower="-1.5" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.02 0 -0.02"/>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="foot_sole.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </visual>
  </link>
  <joint name="r_foot_ft_sensor" type="fixed">
    <origin xyz="0 0 -0.4"/>
    <axis xyz="0 0 0"/>
    <parent link="r_shank"/>
    <child link="r_foot"/>
  </joint>
  <!-- iDynTree's force/torque sensors: on the joint (the child link's frame), and on a link. -->
  <sensor name="l_foot_ft_sensor" type="force_torque">
    <parent joint="l_foot_ft_sensor"/>
    <force_torque>
      <frame>child</frame>
      <measure_direction>child_to_parent</measure_direction>
    </force_torque>
  </sensor>
  <sensor name="r_foot_ft_sensor" type="force_torque">
    <parent link="r_foot"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
  </sensor>
  <sensor name="imu_acc" type="accelerometer">
    <parent link="pelvis"/>
    <origin xyz="0 0 0.1"/>
  </sensor>
  <gazebo reference="l_foot_ft_sensor">
    <disableFixedJointLumping>true</disableFixedJointLumping>
    <sensor name="l_foot_ft_sensor" type="force_torque">
      <force_torque>
        <frame>child</frame>
        <measure_direction>child_to_parent</measure_direction>
      </force_torque>
    </sensor>
  </gazebo>
  <gazebo>
    <plugin name="controller" filename="libsome_plugin.so"/>
  </gazebo>
  <transmission name="l_hip_pitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_hip_pitch"/>
  </transmission>
</robot>
