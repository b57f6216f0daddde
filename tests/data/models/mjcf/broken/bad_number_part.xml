<mujoco>
  <body name="leg" pos="0 0 -0.3">
    <joint name="hip" axis="0 1 0" range="-1 1,5"/>
    <geom size="0.05"/>
  </body>
</mujoco>
