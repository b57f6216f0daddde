<mujoco model="truncated">
  <worldbody>
    <body name="a">
      <joint type="hinge"/>
      <geom size="0.1"/>
