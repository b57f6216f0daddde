<!-- Included inside a body of features.xml: a leg whose joints and geoms take their defaults
     from the body's childclass (and the foot's, nested in it); a geom that gives one size of
     two keeps the class's second. -->
<mujoco>
  <body name="l_leg" childclass="leg" pos="0 0.1 -0.1" quat="0.98 0.1 0.05 0.1">
    <joint name="l_hip_roll"/>
    <joint name="l_hip_pitch" axis="0 1 0"/>
    <geom name="l_thigh" fromto="0 0 0 0.02 0 -0.3" size="0.04"/>
    <geom name="l_knee_pad" size="0.035" pos="0 0 -0.3"/>  <!-- radius 0.035, half length 0.1 from the class -->
    <body name="l_foot" pos="0 0 -0.35" childclass="foot">
      <joint name="l_ankle" axis="0 1 0"/>
      <geom name="l_foot_box" pos="0.03 0 -0.02"/>
      <site name="l_ft" pos="0 0 -0.01" type="sphere" size="0.01"/>
      <site name="l_sole" pos="0.03 0 -0.03"/>
    </body>
  </body>
</mujoco>
