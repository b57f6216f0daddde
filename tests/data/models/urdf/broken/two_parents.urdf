<?xml version="1.0"?>
<robot name="two_parents">
  <link name="a">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="b"/>
  <link name="c"/>
  <joint name="ac" type="fixed">
    <parent link="a"/>
    <child link="c"/>
  </joint>
  <joint name="ab" type="fixed">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="bc" type="fixed">
    <parent link="b"/>
    <child link="c"/>
  </joint>
</robot>
