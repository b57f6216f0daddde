<!-- A fixed-base arm in radians: the top body has no joint (welded to the world at its pose), a
     static scenery body beside it (skipped with a warning), and feet-less: no soles. -->
<mujoco model="fixed_arm">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="table" pos="1 0 0.4">
      <geom type="box" size="0.5 0.5 0.02"/>
    </body>
    <body name="base" pos="0 0 0.5" quat="0.7071067811865476 0 0 0.7071067811865476">
      <geom type="cylinder" size="0.05 0.05" mass="2"/>
      <body name="upper" pos="0 0 0.1">
        <joint name="shoulder" axis="0 1 0" pos="0 0 -0.02" range="-1.5 1.5"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" mass="1"/>
        <body name="lower" pos="0.3 0 0" euler="0.3 0 0">
          <joint name="elbow" axis="0 0 1" range="-2 2"/>
          <joint name="forearm_slide" type="slide" axis="1 0 0" pos="0.1 0 0" range="0 0.1"/>
          <geom type="box" size="0.1 0.02 0.02" pos="0.1 0 0" mass="0.5"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
