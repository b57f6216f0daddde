<!-- Included by features.xml: assets, as a file of their own. -->
<mujoco>
  <asset>
    <material name="steel" rgba="0.6 0.6 0.65 1"/>
    <mesh name="tetra" vertex="0 0 0  0.1 0 0  0 0.1 0  0 0 0.1"/>
  </asset>
</mujoco>
