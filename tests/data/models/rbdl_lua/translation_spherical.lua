-- A floating base written as RBDL's examples do: a massless frame with JointTypeTranslationXYZ,
-- then the pelvis with JointTypeSpherical (a quaternion in RBDL). Hand-written for zmpkit's RBDL
-- Lua loader tests.
return {
  gravity = {0, 0, -9.81},
  frames = {
    { name = "virtual_pelvis", parent = "ROOT", body = { mass = 0 }, joint = { "JointTypeTranslationXYZ" } },
    { name = "pelvis", parent = "virtual_pelvis", joint = { "JointTypeSpherical" },
      body = { mass = 8, com = {0, 0, 0.1}, inertia = { {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1} } } },
    { name = "thigh", parent = "pelvis", joint = { {0, 1, 0, 0, 0, 0} }, joint_frame = { r = {0, -0.1, 0} },
      body = { mass = 2, com = {0, 0, -0.2}, inertia = { {0.02, 0, 0}, {0, 0.02, 0}, {0, 0, 0.002} } } },
  },
}
