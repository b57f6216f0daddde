<!-- MuJoCo 2.2.2's twin of menagerie_like.xml (the oracle test compares zmpkit on that file with
     MuJoCo on this one): the same bodies, joints and inertials, with the 3.x-only attributes
     (integrator="implicitfast", actuatorfrcrange, dampratio, inheritrange) taken out, the
     <frame>s folded into their bodies' poses (frame pose * body pose), and the mesh geoms and
     mesh assets removed (their files are absent); nothing else differs. -->
<mujoco model="menagerie_like_twin">
  <compiler angle="radian" meshdir="assets" autolimits="true"/>
  <option cone="elliptic" impratio="100"/>
  <default>
    <default class="menagerie_like">
      <joint damping="1" armature="0.01" frictionloss="0.1"/>
      <position kp="200"/>
      <default class="visual">
        <geom type="mesh" contype="0" conaffinity="0" group="2" density="0" material="metal"/>
      </default>
      <default class="collision">
        <geom group="3" type="capsule"/>
        <default class="foot">
          <geom type="box" size="0.1 0.05 0.01"/>
        </default>
      </default>
    </default>
  </default>
  <asset>
    <material name="metal" rgba="0.7 0.7 0.75 1"/>
    <texture name="grid" type="2d" builtin="checker" width="64" height="64" rgb1="0.1 0.2 0.3" rgb2="0.2 0.3 0.4"/>
  </asset>
  <worldbody>
    <light name="spot" mode="trackcom" pos="0 0 3"/>
    <body name="pelvis" pos="0 0 0.9" childclass="menagerie_like">
      <inertial pos="0 0 0.05" quat="1 0 0 0" mass="8" diaginertia="0.08 0.07 0.05"/>
      <freejoint name="floating_base"/>
      <camera name="tracking" mode="trackcom" pos="0 -2 1" xyaxes="1 0 0 0 0.5 1"/>
      <site name="imu" pos="0 0 0.1"/>
      <geom class="collision" size="0.1" fromto="0 -0.1 0 0 0.1 0"/>
        <body name="left_thigh" pos="0 0.1 -0.07">
          <inertial pos="0 0 -0.15" mass="3" fullinertia="0.03 0.03 0.004 0.001 0 0.0005"/>
          <joint name="left_hip_pitch" axis="0 1 0" range="-1.5 1"/>
          <joint name="left_hip_roll" axis="1 0 0" range="-0.5 0.5"/>
          <geom class="collision" fromto="0 0 0 0 0 -0.3" size="0.05"/>
          <body name="left_shin" pos="0 0 -0.32">
            <inertial pos="0 0 -0.15" mass="2" diaginertia="0.02 0.02 0.003"/>
            <joint name="left_knee" axis="0 1 0" range="0 2.5"/>
            <body name="left_foot" pos="0 0 -0.32">
              <inertial pos="0.03 0 -0.03" mass="0.8" diaginertia="0.002 0.004 0.005"/>
              <joint name="left_ankle" axis="0 1 0" range="-0.8 0.8"/>
              <geom class="foot" name="left_foot_collision" pos="0.03 0 -0.05"/>
              <site name="left_foot_ft" pos="0 0 -0.04"/>
            </body>
          </body>
        </body>
        <body name="right_thigh" pos="0 -0.1 -0.07" euler="0 0 0.1">
          <inertial pos="0 0 -0.15" mass="3" fullinertia="0.03 0.03 0.004 -0.001 0 -0.0005"/>
          <joint name="right_hip_pitch" axis="0 1 0" range="-1.5 1"/>
          <joint name="right_hip_roll" axis="1 0 0" range="-0.5 0.5"/>
          <body name="right_shin" pos="0 0 -0.32">
            <inertial pos="0 0 -0.15" mass="2" diaginertia="0.02 0.02 0.003"/>
            <joint name="right_knee" axis="0 1 0" range="0 2.5"/>
            <body name="right_foot" pos="0 0 -0.32">
              <inertial pos="0.03 0 -0.03" mass="0.8" diaginertia="0.002 0.004 0.005"/>
              <joint name="right_ankle" axis="0 1 0" range="-0.8 0.8"/>
              <geom class="foot" name="right_foot_collision" pos="0.03 0 -0.05"/>
              <site name="right_foot_ft" pos="0 0 -0.04"/>
            </body>
          </body>
        </body>
    </body>
  </worldbody>
  <actuator>
    <position name="left_hip_pitch" joint="left_hip_pitch" class="menagerie_like"/>
    <position name="right_hip_pitch" joint="right_hip_pitch" class="menagerie_like"/>
    <motor name="left_knee" joint="left_knee" ctrlrange="-100 100"/>
  </actuator>
  <tendon>
    <fixed name="knee_coupling">
      <joint joint="left_knee" coef="1"/>
      <joint joint="right_knee" coef="-1"/>
    </fixed>
  </tendon>
  <contact>
    <exclude body1="pelvis" body2="left_thigh"/>
  </contact>
  <sensor>
    <force name="left_foot_force" site="left_foot_ft"/>
    <torque name="left_foot_torque" site="left_foot_ft"/>
    <force name="right_foot_force" site="right_foot_ft"/>
    <torque name="right_foot_torque" site="right_foot_ft"/>
    <gyro name="imu_gyro" site="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
  </sensor>
</mujoco>
