<?xml version="1.0"?>
<robot name="non_numeric">
  <link name="a">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="b"/>
  <joint name="j" type="revolute">
    <origin xyz="0 0.1 abc" rpy="0 0 0"/>
    <parent link="a"/>
    <child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
