<mujoco model="seed">
  <compiler angle="degree" eulerseq="zyx" meshdir="assets"/>
  <default>
    <joint axis="0 1 0" range="-45 45"/>
    <default class="leg"><geom type="capsule" size="0.03 0.1" density="900"/><site type="box" size="0.05 0.03 0.001"/></default>
  </default>
  <asset><mesh name="m" file="m.stl"/><mesh name="t" vertex="0 0 0 1 0 0 0 1 0 0 0 1"/><material name="c" rgba="1 0 0 1"/></asset>
  <worldbody>
    <geom type="plane" size="1 1 0.1"/>
    <body name="base" pos="0 0 1" xyaxes="1 0 0 0 1 0">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="1" fullinertia="0.1 0.1 0.1 0 0 0"/>
      <geom type="mesh" mesh="m" mass="0" material="c"/>
      <geom type="mesh" mesh="t" mass="0"/>
      <site name="imu" zaxis="0 0 1"/>
      <frame pos="0 0.1 0" euler="0 0 10">
        <body name="leg" childclass="leg" quat="1 0 0 0">
          <joint name="hip" type="ball"/>
          <joint name="knee" pos="0 0 -0.2" ref="5"/>
          <joint name="slide" type="slide" axis="0 0 1" range="0 0.1"/>
          <geom fromto="0 0 0 0 0 -0.3" size="0.02"/>
          <geom type="box" size="0.1 0.05 0.01" pos="0 0 -0.35" axisangle="0 0 1 5"/>
          <site name="l_sole" pos="0 0 -0.36"/>
        </body>
      </frame>
    </body>
  </worldbody>
  <actuator><motor joint="knee"/></actuator>
  <sensor><force site="l_sole"/><torque site="l_sole"/><gyro site="imu"/><subtreecom body="base"/></sensor>
</mujoco>
