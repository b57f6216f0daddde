<mujoco model="include_missing">
  <include file="no_such_part.xml"/>
  <worldbody>
    <body name="trunk">
      <freejoint/>
      <geom size="0.1"/>
    </body>
  </worldbody>
</mujoco>
