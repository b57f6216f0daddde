<!-- The top body moves on a hinge (no free joint): zmpkit adds a massless "world" root. The feet
     have plain box geoms and no sole sites: the soles come from the lowest boxes. -->
<mujoco model="hinge_top">
  <compiler autolimits="true"/>
  <worldbody>
    <body name="swing" pos="0 0 1">
      <joint name="pivot" axis="1 0 0" pos="0 0 0.1"/>
      <inertial pos="0 0 -0.1" mass="3" diaginertia="0.03 0.03 0.01"/>
      <body name="left_foot" pos="0 0.1 -0.5">
        <geom type="box" size="0.1 0.05 0.02" pos="0.02 0 -0.02" mass="0.5"/>
        <geom type="box" size="0.05 0.05 0.02" pos="0 0 0.05" mass="0.1"/>
      </body>
      <body name="right_foot" pos="0 -0.1 -0.5">
        <joint name="right_ankle" axis="0 1 0" range="-0.5 0.5"/>
        <geom type="box" size="0.1 0.05 0.02" pos="0.02 0 -0.02" mass="0.5"/>
      </body>
    </body>
  </worldbody>
</mujoco>
