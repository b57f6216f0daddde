<mujoco model="missing_mass">
  <worldbody>
    <body name="a">
      <joint type="hinge"/>
      <inertial pos="0 0 0" diaginertia="0.1 0.1 0.1"/>
    </body>
  </worldbody>
</mujoco>
