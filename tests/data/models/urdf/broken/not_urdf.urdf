<?xml version="1.0"?>
<mujoco model="not_urdf">
  <worldbody/>
</mujoco>
