<?xml version="1.0"?>
<!-- Inertia that breaks the triangle inequality (0.1 + 0.1 < 0.5): MuJoCo refuses it, zmpkit
     loads it with a warning. -->
<robot name="triangle_inertia">
  <link name="base">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0.4 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.5"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.2" rpy="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
</robot>
