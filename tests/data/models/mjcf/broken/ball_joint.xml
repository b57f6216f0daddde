<mujoco model="ball_joint">
  <worldbody>
    <body name="a">
      <freejoint/>
      <geom size="0.1"/>
      <body name="b" pos="0 0 -0.3">
        <joint name="shoulder" type="ball"/>
        <geom size="0.05"/>
      </body>
    </body>
  </worldbody>
</mujoco>
