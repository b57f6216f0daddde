<!-- What zmpkit's MJCF reader must get right, in a file MuJoCo 2.2.2 compiles (the oracle test
     compares the two): nested default classes and childclass, <include> (an asset file and a
     leg included inside a body), degrees with a mixed euler sequence (lower case: moving axes,
     upper case: fixed axes), every orientation form (quat, axisangle, euler, xyaxes, zaxis),
     inertia from every primitive geom (sphere, capsule, cylinder, ellipsoid, box; fromto; mass or
     density, from a class or the geom), an explicit <inertial> beside geoms, a ball joint, a body
     with three joints (hinge, hinge with pos, slide with ref), force/torque sensors on a site
     and a box site named as the sole. -->
<mujoco model="features">
  <compiler angle="degree" eulerseq="zXy" autolimits="true"/>
  <default>
    <joint axis="0 1 0" range="-60 60"/>
    <geom density="800" rgba="0.3 0.3 0.8 1"/>
    <default class="leg">
      <joint axis="1 0 0" pos="0 0 0.01"/>
      <geom type="capsule" size="0.03 0.1"/>
      <default class="foot">
        <geom type="box" size="0.08 0.04 0.01" density="1200"/>
        <site type="box" size="0.08 0.04 0.001"/>
      </default>
    </default>
    <default class="heavy">
      <geom mass="2"/>
    </default>
  </default>
  <include file="features_assets.xml"/>
  <worldbody>
    <geom name="floor" type="plane" size="3 3 0.1"/>
    <body name="base" pos="0 0 1" axisangle="0 0 1 30">
      <freejoint name="root"/>
      <geom name="base_box" type="box" size="0.1 0.15 0.05" euler="10 20 30" material="steel"/>
      <geom name="base_sphere" type="sphere" size="0.05" pos="0 0 0.1" class="heavy"/>
      <geom name="base_ellipsoid" type="ellipsoid" size="0.04 0.06 0.08" pos="0.05 0 0" xyaxes="0 1 0 -1 0 0.2"/>
      <geom name="base_bar" type="cylinder" fromto="-0.1 0 0.05 0.1 0.02 0.08" size="0.02"/>
      <geom name="base_wedge" type="mesh" mesh="tetra" pos="0 0 0.2" mass="0"/>
      <site name="imu" pos="0 0 0.05" zaxis="0 0.3 1"/>
      <body name="arm" pos="0.1 0.2 0.1" euler="0 45 10">
        <joint name="shoulder" type="ball" pos="0 0 0.02" range="0 90"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.03"/>
        <body name="forearm" pos="0 0 -0.3" xyaxes="1 0 0 0 0.9 0.1">
          <joint name="elbow" range="0 120" ref="15"/>
          <joint name="forearm_twist" axis="0 0 1" range="-90 90" pos="0.01 0 0"/>
          <joint name="forearm_extend" type="slide" axis="0 0 -1" range="0 0.05" ref="0.01"/>
          <geom type="cylinder" size="0.025 0.12" pos="0 0 -0.12" class="heavy"/>
          <body name="hand" pos="0 0 -0.26" quat="0.9 0 0.3 0.1">
            <joint name="wrist" axis="1 0 0"/>
            <inertial pos="0 0 -0.03" quat="1 0.2 0 0" mass="0.4" diaginertia="0.0004 0.0003 0.0002"/>
            <geom type="box" size="0.03 0.01 0.04" pos="0 0 -0.03"/>
          </body>
        </body>
      </body>
      <include file="features_leg.xml"/>
    </body>
  </worldbody>
  <sensor>
    <force name="l_ft_force" site="l_ft"/>
    <torque name="l_ft_torque" site="l_ft"/>
    <gyro name="imu_gyro" site="imu"/>
  </sensor>
</mujoco>
