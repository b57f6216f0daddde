<mujoco model="missing_site">
  <worldbody>
    <body name="a">
      <joint type="hinge"/>
      <geom size="0.1"/>
      <site name="ft"/>
    </body>
  </worldbody>
  <sensor>
    <force name="ft_force" site="ft"/>
    <torque name="ft_torque" site="no_such_site"/>
  </sensor>
</mujoco>
