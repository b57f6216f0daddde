-- A fixed-base arm: its first frame on ROOT has no joint (welded to the world at its
-- joint_frame), named joint types, a flat 6-vector joint as old RBDL models write it, and a
-- spherical wrist. Hand-written for zmpkit's RBDL Lua loader tests.
return {
  gravity = {0, 0, -9.81},
  frames = {
    { name = "base", parent = "ROOT", joint_frame = { r = {0.1, 0.2, 0.3} },
      body = { mass = 3.0, com = {0, 0, 0.05}, inertia = { {0.01, 0, 0}, {0, 0.01, 0}, {0, 0, 0.01} } } },
    { name = "shoulder", parent = "base", joint = { "JointTypeRevoluteY" }, joint_frame = { r = {0, 0, 0.1} },
      body = { mass = 1.0, com = {0, 0, 0.15}, inertia = { {0.002, 0, 0}, {0, 0.002, 0}, {0, 0, 0.0005} } } },
    { name = "elbow", parent = "shoulder", joint = {0, 1, 0, 0, 0, 0}, joint_frame = { r = {0, 0, 0.3} },
      body = { mass = 0.8, com = {0, 0, 0.12}, inertia = { {0.001, 0, 0}, {0, 0.001, 0}, {0, 0, 0.0003} } } },
    { name = "wrist", parent = "elbow", joint = { "JointTypeSpherical" }, joint_frame = { r = {0, 0, 0.25} },
      body = { mass = 0.3, com = {0, 0, 0.04}, inertia = { {0.0002, 0, 0}, {0, 0.0002, 0}, {0, 0, 0.0001} } } },
  },
}
