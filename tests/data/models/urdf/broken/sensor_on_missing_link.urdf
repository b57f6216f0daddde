<?xml version="1.0"?>
<robot name="sensor_on_missing_link">
  <link name="a">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <sensor name="lfsensor" type="force_torque">
    <parent link="no_such_link"/>
    <origin xyz="0 0 -0.06"/>
  </sensor>
</robot>
