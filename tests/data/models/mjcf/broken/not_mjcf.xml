<?xml version="1.0"?>
<robot name="not_mjcf">
  <link name="a"/>
</robot>
