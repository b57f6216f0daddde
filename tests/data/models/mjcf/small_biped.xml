<!-- A small floating-base biped for zmpkit's MJCF loader and kinematics oracle tests: a free
     joint, rotated bodies, joints with pos offsets and refs, a body with two joints, a slide
     joint, degrees (MJCF's default angle unit), every geom kind zmpkit draws, foot force/torque
     sensors on sites, an IMU site, and box sites named as soles. -->
<mujoco model="small_biped">
  <compiler angle="degree" autolimits="true"/>
  <asset>
    <mesh name="wedge" vertex="0 0 0  0.1 0 0  0 0.1 0  0 0 0.1"/>
    <material name="green" rgba="0.1 0.8 0.2 1"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="pelvis" pos="0.1 -0.2 0.9" euler="0 0 30">
      <freejoint name="root"/>
      <inertial pos="0.01 0 0.05" quat="0.9 0.1 0.2 0.3" mass="6" diaginertia="0.06 0.05 0.04"/>
      <geom name="pelvis_box" type="box" size="0.1 0.15 0.05" pos="0 0 0.05" material="green"/>
      <geom name="pelvis_mesh" type="mesh" mesh="wedge" pos="0 0 0.2" mass="0"/>
      <site name="imu" pos="0 0 0.1" euler="180 0 0"/>
      <body name="l_hip" pos="0 0.1 -0.05" euler="5 10 15">
        <joint name="l_hip_yaw" type="hinge" axis="0 0 1" pos="0 0 0.02" range="-30 45"/>
        <joint name="l_hip_roll" type="hinge" axis="1 0 0" pos="0.01 0 0" range="-20 20" ref="5"/>
        <inertial pos="0 0 -0.02" mass="0.5" diaginertia="0.001 0.001 0.001"/>
        <body name="l_thigh" pos="0 0 -0.05">
          <joint name="l_hip_pitch" type="hinge" axis="0 1 0" pos="0 0.01 0.03" range="-90 30"/>
          <geom name="l_thigh_capsule" type="capsule" size="0.04 0.12" pos="0 0 -0.15" rgba="0.8 0.1 0.1 1"/>
          <body name="l_shin" pos="0 0 -0.3" quat="0.99 0.05 0.1 0">
            <joint name="l_knee" type="hinge" axis="0.2 1 0.1" pos="0 0 0.01" range="0 130"/>
            <geom name="l_shin_cylinder" type="cylinder" size="0.035 0.13" pos="0 0 -0.14"/>
            <body name="l_foot" pos="0 0 -0.28">
              <joint name="l_ankle" type="hinge" axis="0 1 0" pos="0.02 0 0" range="-45 45"/>
              <geom name="l_foot_box" type="box" size="0.1 0.05 0.01" pos="0.03 0 -0.04"/>
              <site name="l_ft" pos="0 0 -0.02"/>
              <site name="l_sole" type="box" size="0.1 0.05 0.001" pos="0.03 0 -0.05"/>
            </body>
          </body>
        </body>
      </body>
      <body name="r_thigh" pos="0 -0.1 -0.1" euler="-5 10 -15">
        <joint name="r_hip_pitch" type="hinge" axis="0 1 0" range="-90 30"/>
        <geom type="sphere" size="0.05" pos="0 0 -0.15"/>
        <body name="r_shin" pos="0 0 -0.3">
          <joint name="r_knee" type="hinge" axis="0 1 0" pos="0 0 0.02" range="0 130" ref="10"/>
          <geom type="capsule" fromto="0 0 0  0 0 -0.26" size="0.03"/>
          <body name="r_foot" pos="0 0 -0.28">
            <joint name="r_ankle" type="hinge" axis="1 0 0" range="-45 45"/>
            <geom name="r_foot_box" type="box" size="0.1 0.05 0.01" pos="0.03 0 -0.04"/>
            <site name="r_ft" pos="0 0 -0.02"/>
            <site name="r_sole" type="box" size="0.1 0.05 0.001" pos="0.03 0 -0.05"/>
          </body>
        </body>
      </body>
      <body name="torso" pos="0 0 0.15">
        <joint name="waist_lift" type="slide" axis="0 0.1 1" pos="0.3 0.2 0.1" range="-0.05 0.1" ref="0.02"/>
        <geom type="box" size="0.08 0.12 0.15" pos="0 0 0.15" mass="4"/>
        <body name="head" pos="0 0 0.35" euler="0 0 20">
          <joint name="neck" type="hinge" axis="0 0 1" pos="0.01 0.02 0"/>
          <geom type="sphere" size="0.08" pos="0 0 0.08"/>
        </body>
      </body>
    </body>
  </worldbody>
  <sensor>
    <force name="l_ft_force" site="l_ft"/>
    <torque name="l_ft_torque" site="l_ft"/>
    <force name="r_ft_force" site="r_ft"/>
    <torque name="r_ft_torque" site="r_ft"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accel" site="imu"/>
  </sensor>
</mujoco>
