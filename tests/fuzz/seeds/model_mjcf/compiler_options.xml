<!-- Compiler options that change masses, in a file MuJoCo 2.2.2 compiles: radians with a
     fixed-axes euler sequence, inertiafromgeom="true" (the geoms override the <inertial>),
     inertiagrouprange (a group-3 geom does not count), boundmass and boundinertia (a tiny sphere,
     a thin rod), settotalmass (every mass and inertia scaled), and a slide joint on the top
     body (zmpkit hangs it from a "world" link). -->
<mujoco model="compiler_options">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true" inertiafromgeom="true" inertiagrouprange="0 2" boundmass="0.05"
            boundinertia="0.0001" settotalmass="7.5"/>
  <worldbody>
    <body name="trunk" pos="0 0 0.8" euler="0.1 0.2 0.3">
      <joint name="lift" type="slide" axis="0 0 1" range="-0.1 0.1"/>
      <inertial pos="0 0 0" mass="100" diaginertia="1 1 1"/>
      <geom type="box" size="0.1 0.12 0.2" euler="0.3 -0.2 0.1"/>
      <geom type="sphere" size="0.1" pos="0 0 0.3" group="3"/>
      <body name="tiny" pos="0 0 -0.3" axisangle="1 1 0 0.5">
        <joint name="hip" axis="0 1 0" range="-1 1"/>
        <geom type="sphere" size="0.001"/>
      </body>
      <body name="rod" pos="0.2 0 0" zaxis="1 0 1">
        <joint name="tip" axis="1 0 0"/>
        <geom type="cylinder" size="0.004 0.2" pos="0 0 0.2"/>
      </body>
    </body>
  </worldbody>
</mujoco>
