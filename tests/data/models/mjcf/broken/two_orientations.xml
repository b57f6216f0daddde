<mujoco model="two_orientations">
  <worldbody>
    <body name="trunk" quat="1 0 0 0" euler="0 0 90">
      <freejoint/>
      <geom size="0.1"/>
    </body>
  </worldbody>
</mujoco>
