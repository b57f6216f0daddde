<?xml version="1.0"?>
<robot name="joint_cycle">
  <link name="a">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="b"/>
  <link name="c"/>
  <link name="d"/>
  <joint name="ab" type="fixed">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="cd" type="fixed">
    <parent link="c"/>
    <child link="d"/>
  </joint>
  <joint name="dc" type="fixed">
    <parent link="d"/>
    <child link="c"/>
  </joint>
</robot>
