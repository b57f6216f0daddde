<?xml version="1.0"?>
<!-- A fixed-base arm: the root link "world" is the world frame; the fixed joint welds the base. -->
<robot name="world_fixed">
  <link name="world"/>
  <link name="base">
    <inertial>
      <mass value="3.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0 0 0.2"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="weld" type="fixed">
    <origin xyz="0.5 0 1.0" rpy="0 0 1.5707963267948966"/>
    <parent link="world"/>
    <child link="base"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.1"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="-1" upper="1" effort="10" velocity="3"/>
  </joint>
</robot>
