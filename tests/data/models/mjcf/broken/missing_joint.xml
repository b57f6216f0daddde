<mujoco model="missing_joint">
  <worldbody>
    <body name="a">
      <joint name="hinge" type="hinge"/>
      <geom size="0.1"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="m" joint="no_such_joint"/>
  </actuator>
</mujoco>
