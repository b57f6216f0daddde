<mujoco model="bad_number_in_include">
  <!-- The malformed number is in the included file: the error names that file and its line. -->
  <worldbody>
    <body name="trunk">
      <freejoint/>
      <geom size="0.1"/>
      <include file="bad_number_part.xml"/>
    </body>
  </worldbody>
</mujoco>
