<mujoco model="non_numeric">
  <worldbody>
    <body name="a" pos="0 zero 0">
      <joint type="hinge"/>
      <geom size="0.1"/>
    </body>
  </worldbody>
</mujoco>
