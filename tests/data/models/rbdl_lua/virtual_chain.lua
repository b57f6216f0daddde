-- A floating base written as six massless virtual frames, one axis each (translations y, x, z,
-- then rotations z, x, y), with the trunk on the last; and a model with a require'd helper
-- module from the same folder. Hand-written for zmpkit's RBDL Lua loader tests.
local helpers = require "rbdl_helpers"

local frames = {}
local previous = "ROOT"
for i, axis in ipairs({ helpers.ty, helpers.tx, helpers.tz, helpers.rz, helpers.rx }) do
  local name = "virtual_" .. i
  frames[#frames + 1] = { name = name, parent = previous, joint = { axis } }
  previous = name
end
frames[#frames + 1] = {
  name = "trunk",
  parent = previous,
  joint = { helpers.ry },
  body = { mass = 20.0, com = {0.0, 0.0, 0.3}, inertia = helpers.diagonal(0.5, 0.4, 0.3) },
}
frames[#frames + 1] = {
  name = "arm",
  parent = "trunk",
  joint = { "JointTypeEulerZYX" },
  joint_frame = { r = {0.0, 0.2, 0.5} },
  body = { mass = 2.0, com = {0.0, 0.0, -0.25}, inertia = helpers.diagonal(0.02, 0.02, 0.002) },
}

model = { gravity = {0, 0, -9.81}, frames = frames }
return model
