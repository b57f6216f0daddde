<mujoco model="include_cycle">
  <!-- MJCF nests bodies, so a kinematic cycle cannot be written; the nearest thing is a cycle of
       includes. -->
  <include file="include_cycle.xml"/>
</mujoco>
