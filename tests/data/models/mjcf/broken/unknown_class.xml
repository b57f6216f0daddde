<mujoco model="unknown_class">
  <default>
    <default class="leg">
      <geom size="0.05"/>
    </default>
  </default>
  <worldbody>
    <body name="trunk">
      <freejoint/>
      <geom class="arm"/>
    </body>
  </worldbody>
</mujoco>
