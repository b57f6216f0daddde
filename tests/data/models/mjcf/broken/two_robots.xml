<mujoco model="two_robots">
  <worldbody>
    <body name="first">
      <freejoint/>
      <geom size="0.1"/>
    </body>
    <body name="second" pos="1 0 0">
      <freejoint/>
      <geom size="0.1"/>
    </body>
  </worldbody>
</mujoco>
