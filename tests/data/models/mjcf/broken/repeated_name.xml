<mujoco model="repeated_name">
  <worldbody>
    <body name="trunk">
      <freejoint/>
      <geom size="0.1"/>
      <body name="leg" pos="0 0.1 -0.2">
        <joint name="hip" axis="0 1 0"/>
        <geom size="0.05"/>
      </body>
      <body name="leg" pos="0 -0.1 -0.2">
        <joint name="hip_right" axis="0 1 0"/>
        <geom size="0.05"/>
      </body>
    </body>
  </worldbody>
</mujoco>
