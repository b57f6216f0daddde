<mujoco model="unknown_body">
  <worldbody>
    <body name="trunk">
      <freejoint/>
      <geom size="0.1"/>
    </body>
  </worldbody>
  <sensor>
    <subtreecom name="trunk_com" body="no_such_body"/>
  </sensor>
</mujoco>
