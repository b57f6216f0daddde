<!--
  zmpbot: the zmpkit sample biped, MJCF twin of zmpbot.wrl (the source of truth); same numbers.
  For MuJoCo 2.2.2. Body names = joint names = the VRML Joint names; body pos = the VRML Joint
  translation (joints at the body origin); <inertial> = the VRML Segment (CoM, mass, full tensor).
  WAIST has a free joint and starts at z = 0.7 m: legs straight, soles on the floor.
  Joint order (document order = q order): left leg then right leg, each HIP_Y, HIP_R, HIP_P,
  KNEE_P, ANKLE_P, ANKLE_R. Only the sole boxes (the lowest box of each ankle-roll body) collide,
  with the floor plane. Sites lfsensor / rfsensor are the F/T sensor frames (d above the sole);
  the force/torque sensors on them are named lfsensor_force, lfsensor_torque, ... Position
  actuators, named like their joints, drive all 12 joints (ctrl = target angle in rad).
-->
<mujoco model="zmpbot">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="0.001" gravity="0 0 -9.80665"/>
  <default>
    <joint damping="2" armature="0.01"/>
    <geom contype="0" conaffinity="0" group="1"/>
    <position kp="600" ctrllimited="true"/>
  </default>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" rgba="0.8 0.8 0.8 1" contype="1" conaffinity="1" group="0"/>
    <body name="WAIST" pos="0 0 0.7">
      <inertial pos="0 0 0.13333333333333333" mass="18" fullinertia="0.3618 0.2904 0.1422 0 0 0"/>
      <freejoint name="WAIST"/>
      <geom type="box" size="0.07 0.14 0.05" pos="0 0 0" rgba="0.75 0.75 0.78 1"/>
      <geom type="box" size="0.08 0.13 0.15" pos="0 0 0.2" rgba="0.35 0.5 0.8 1"/>
      <body name="LLEG_HIP_Y" pos="0 0.09 -0.05">
        <inertial pos="0 0 -0.025" mass="0.8" fullinertia="0.00048666666666666666 0.00048666666666666666 0.00064 0 0 0"/>
        <joint name="LLEG_HIP_Y" type="hinge" axis="0 0 1" limited="true" range="-0.8 0.8"/>
        <geom type="cylinder" size="0.04 0.025" pos="0 0 -0.025" rgba="0.25 0.25 0.3 1"/>
        <body name="LLEG_HIP_R" pos="0 0 -0.05">
          <inertial pos="0 0 0" mass="1" fullinertia="0.0006 0.0008333333333333334 0.0008333333333333334 0 0 0"/>
          <joint name="LLEG_HIP_R" type="hinge" axis="1 0 0" limited="true" range="-0.35 0.8"/>
          <geom type="box" size="0.04 0.03 0.03" pos="0 0 0" rgba="0.25 0.25 0.3 1"/>
          <body name="LLEG_HIP_P" pos="0 0 0">
            <inertial pos="0 0 -0.125" mass="3.5" fullinertia="0.020001041666666667 0.020001041666666667 0.00354375 0 0 0"/>
            <joint name="LLEG_HIP_P" type="hinge" axis="0 1 0" limited="true" range="-1.8 0.6"/>
            <geom type="cylinder" size="0.045 0.125" pos="0 0 -0.125" rgba="0.75 0.75 0.78 1"/>
            <body name="LLEG_KNEE_P" pos="0 0 -0.25">
              <inertial pos="0 0 -0.125" mass="2.5" fullinertia="0.014020833333333333 0.014020833333333333 0.002 0 0 0"/>
              <joint name="LLEG_KNEE_P" type="hinge" axis="0 1 0" limited="true" range="0 2.4"/>
              <geom type="cylinder" size="0.04 0.125" pos="0 0 -0.125" rgba="0.75 0.75 0.78 1"/>
              <body name="LLEG_ANKLE_P" pos="0 0 -0.25">
                <inertial pos="0 0 0" mass="1.4" fullinertia="0.00084 0.00084 0.00084 0 0 0"/>
                <joint name="LLEG_ANKLE_P" type="hinge" axis="0 1 0" limited="true" range="-1.2 0.9"/>
                <geom type="box" size="0.03 0.03 0.03" pos="0 0 0" rgba="0.25 0.25 0.3 1"/>
                <body name="LLEG_ANKLE_R" pos="0 0 0">
                  <inertial pos="0.02 0 -0.09" mass="0.1" fullinertia="0.00012333333333333334 0.00040666666666666667 0.0005233333333333333 0 0 0"/>
                  <joint name="LLEG_ANKLE_R" type="hinge" axis="1 0 0" limited="true" range="-0.5 0.5"/>
                  <geom type="box" size="0.04 0.04 0.03" pos="0 0 -0.05" rgba="0.25 0.25 0.3 1"/>
                  <geom name="LLEG_ANKLE_R_sole" type="box" size="0.11 0.06 0.01" pos="0.02 0 -0.09" rgba="0.2 0.2 0.2 1" contype="1" conaffinity="1" group="0" friction="1 0.005 0.0001"/>
                  <site name="lfsensor" pos="0 0 -0.06" size="0.01" type="sphere" rgba="1 0.3 0.3 1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="RLEG_HIP_Y" pos="0 -0.09 -0.05">
        <inertial pos="0 0 -0.025" mass="0.8" fullinertia="0.00048666666666666666 0.00048666666666666666 0.00064 0 0 0"/>
        <joint name="RLEG_HIP_Y" type="hinge" axis="0 0 1" limited="true" range="-0.8 0.8"/>
        <geom type="cylinder" size="0.04 0.025" pos="0 0 -0.025" rgba="0.25 0.25 0.3 1"/>
        <body name="RLEG_HIP_R" pos="0 0 -0.05">
          <inertial pos="0 0 0" mass="1" fullinertia="0.0006 0.0008333333333333334 0.0008333333333333334 0 0 0"/>
          <joint name="RLEG_HIP_R" type="hinge" axis="1 0 0" limited="true" range="-0.8 0.35"/>
          <geom type="box" size="0.04 0.03 0.03" pos="0 0 0" rgba="0.25 0.25 0.3 1"/>
          <body name="RLEG_HIP_P" pos="0 0 0">
            <inertial pos="0 0 -0.125" mass="3.5" fullinertia="0.020001041666666667 0.020001041666666667 0.00354375 0 0 0"/>
            <joint name="RLEG_HIP_P" type="hinge" axis="0 1 0" limited="true" range="-1.8 0.6"/>
            <geom type="cylinder" size="0.045 0.125" pos="0 0 -0.125" rgba="0.75 0.75 0.78 1"/>
            <body name="RLEG_KNEE_P" pos="0 0 -0.25">
              <inertial pos="0 0 -0.125" mass="2.5" fullinertia="0.014020833333333333 0.014020833333333333 0.002 0 0 0"/>
              <joint name="RLEG_KNEE_P" type="hinge" axis="0 1 0" limited="true" range="0 2.4"/>
              <geom type="cylinder" size="0.04 0.125" pos="0 0 -0.125" rgba="0.75 0.75 0.78 1"/>
              <body name="RLEG_ANKLE_P" pos="0 0 -0.25">
                <inertial pos="0 0 0" mass="1.4" fullinertia="0.00084 0.00084 0.00084 0 0 0"/>
                <joint name="RLEG_ANKLE_P" type="hinge" axis="0 1 0" limited="true" range="-1.2 0.9"/>
                <geom type="box" size="0.03 0.03 0.03" pos="0 0 0" rgba="0.25 0.25 0.3 1"/>
                <body name="RLEG_ANKLE_R" pos="0 0 0">
                  <inertial pos="0.02 0 -0.09" mass="0.1" fullinertia="0.00012333333333333334 0.00040666666666666667 0.0005233333333333333 0 0 0"/>
                  <joint name="RLEG_ANKLE_R" type="hinge" axis="1 0 0" limited="true" range="-0.5 0.5"/>
                  <geom type="box" size="0.04 0.04 0.03" pos="0 0 -0.05" rgba="0.25 0.25 0.3 1"/>
                  <geom name="RLEG_ANKLE_R_sole" type="box" size="0.11 0.06 0.01" pos="0.02 0 -0.09" rgba="0.2 0.2 0.2 1" contype="1" conaffinity="1" group="0" friction="1 0.005 0.0001"/>
                  <site name="rfsensor" pos="0 0 -0.06" size="0.01" type="sphere" rgba="1 0.3 0.3 1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="LLEG_HIP_Y" joint="LLEG_HIP_Y" ctrlrange="-0.8 0.8"/>
    <position name="LLEG_HIP_R" joint="LLEG_HIP_R" ctrlrange="-0.35 0.8"/>
    <position name="LLEG_HIP_P" joint="LLEG_HIP_P" ctrlrange="-1.8 0.6"/>
    <position name="LLEG_KNEE_P" joint="LLEG_KNEE_P" ctrlrange="0 2.4"/>
    <position name="LLEG_ANKLE_P" joint="LLEG_ANKLE_P" ctrlrange="-1.2 0.9"/>
    <position name="LLEG_ANKLE_R" joint="LLEG_ANKLE_R" ctrlrange="-0.5 0.5"/>
    <position name="RLEG_HIP_Y" joint="RLEG_HIP_Y" ctrlrange="-0.8 0.8"/>
    <position name="RLEG_HIP_R" joint="RLEG_HIP_R" ctrlrange="-0.8 0.35"/>
    <position name="RLEG_HIP_P" joint="RLEG_HIP_P" ctrlrange="-1.8 0.6"/>
    <position name="RLEG_KNEE_P" joint="RLEG_KNEE_P" ctrlrange="0 2.4"/>
    <position name="RLEG_ANKLE_P" joint="RLEG_ANKLE_P" ctrlrange="-1.2 0.9"/>
    <position name="RLEG_ANKLE_R" joint="RLEG_ANKLE_R" ctrlrange="-0.5 0.5"/>
  </actuator>
  <sensor>
    <force name="lfsensor_force" site="lfsensor"/>
    <torque name="lfsensor_torque" site="lfsensor"/>
    <force name="rfsensor_force" site="rfsensor"/>
    <torque name="rfsensor_torque" site="rfsensor"/>
  </sensor>
</mujoco>
