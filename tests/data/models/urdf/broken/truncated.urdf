<?xml version="1.0"?>
<robot name="truncated">
  <link name="a">
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </visual>
  </link>
  <link name="b">
    <inertial>
      <mass value="1.0"/>
