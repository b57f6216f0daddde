<mujoco model="mesh_inertia">
  <!-- The body has no <inertial>: its mass must come from its geoms, and one is a mesh whose
       file is absent (zmpkit computes no mesh inertia in any case). -->
  <asset>
    <mesh file="no_such_mesh.stl"/>
  </asset>
  <worldbody>
    <body name="trunk">
      <freejoint/>
      <geom type="mesh" mesh="no_such_mesh"/>
    </body>
  </worldbody>
</mujoco>
