<?xml version="1.0"?>
<!-- A floating base written out: a massless root joined to the base by a floating joint. -->
<robot name="world_floating">
  <link name="dummy_world"/>
  <link name="torso">
    <inertial>
      <mass value="10.0"/>
      <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.2"/>
    </inertial>
  </link>
  <link name="leg">
    <inertial>
      <origin xyz="0 0 -0.3"/>
      <mass value="2.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="base_free" type="floating">
    <origin xyz="0 0 0.8"/>
    <parent link="dummy_world"/>
    <child link="torso"/>
  </joint>
  <joint name="hip" type="revolute">
    <origin xyz="0 0 -0.1"/>
    <axis xyz="0 1 0"/>
    <parent link="torso"/>
    <child link="leg"/>
    <limit lower="-1" upper="1" effort="10" velocity="3"/>
  </joint>
</robot>
