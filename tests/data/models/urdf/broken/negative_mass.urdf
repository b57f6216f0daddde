<?xml version="1.0"?>
<robot name="negative_mass">
  <link name="a">
    <inertial>
      <mass value="-2.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
</robot>
