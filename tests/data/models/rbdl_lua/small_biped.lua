-- A small floating biped written the way RBDL Lua models often are: locals, arithmetic, helper
-- functions and frames made in a loop. Hand-written for zmpkit's RBDL Lua loader tests
-- (tests/model/rbdl_lua_loader_test.cpp restates its numbers to check the kinematics).
--
-- pelvis: a 6-axis joint (translations x, y, z, then rotations z, y, x): the floating base.
-- per leg: hip with three rotation axes (z, x, y) split into three joints, a knee about y, an
-- ankle with two axes (y, then x), and a foot; the torso slides along z (a prismatic axis) and
-- its head turns about a tilted joint frame.

local hip_width = 0.09
local thigh = 0.30
local shin = 0.28

local function box_inertia(m, x, y, z)
  return {
    {m * (y * y + z * z) / 12, 0, 0},
    {0, m * (x * x + z * z) / 12, 0},
    {0, 0, m * (x * x + y * y) / 12},
  }
end

local function body(m, com, size)
  return { mass = m, com = com, inertia = box_inertia(m, size[1], size[2], size[3]) }
end

local rot = {
  x = {1, 0, 0, 0, 0, 0},
  y = {0, 1, 0, 0, 0, 0},
  z = {0, 0, 1, 0, 0, 0},
}

local frames = {
  {
    name = "pelvis",
    parent = "ROOT",
    body = body(6.0, {0.0, 0.0, 0.05}, {0.2, 0.25, 0.1}),
    joint = {
      {0, 0, 0, 1, 0, 0},
      {0, 0, 0, 0, 1, 0},
      {0, 0, 0, 0, 0, 1},
      rot.z, rot.y, rot.x,
    },
  },
}

for _, side in ipairs({ {name = "left", sign = 1}, {name = "right", sign = -1} }) do
  local s = side.name
  table.insert(frames, {
    name = s .. "_hip",
    parent = "pelvis",
    body = body(1.5, {0.0, 0.0, -thigh / 2}, {0.08, 0.08, thigh}),
    joint = { rot.z, rot.x, rot.y },
    joint_frame = { r = {0.0, side.sign * hip_width, -0.05} },
  })
  table.insert(frames, {
    name = s .. "_knee",
    parent = s .. "_hip",
    body = body(1.0, {0.01, 0.0, -shin / 2}, {0.07, 0.07, shin}),
    joint = { rot.y },
    joint_frame = { r = {0.0, 0.0, -thigh} },
  })
  table.insert(frames, {
    name = s .. "_ankle",
    parent = s .. "_knee",
    body = body(0.5, {0.03, 0.0, -0.03}, {0.2, 0.1, 0.04}),
    joint = { rot.y, rot.x },
    joint_frame = { r = {0.0, 0.0, -shin} },
  })
end

table.insert(frames, {
  name = "torso",
  parent = "pelvis",
  body = body(10.0, {0.0, 0.0, 0.2}, {0.25, 0.3, 0.4}),
  joint = { {0, 0, 0, 0, 0, 1} },
  joint_frame = { r = {0.0, 0.0, 0.1} },
})

-- The head's joint frame is turned 90 degrees about x: E maps the torso's coordinates into the
-- joint's, so its joint "about z" turns about the torso's -y.
local c, s = math.cos(math.pi / 2), math.sin(math.pi / 2)
table.insert(frames, {
  name = "head",
  parent = "torso",
  body = { mass = 2.0, com = {0.0, 0.05, 0.0}, inertia = box_inertia(2.0, 0.15, 0.15, 0.15) },
  joint = { rot.z },
  joint_frame = { r = {0.0, 0.0, 0.45}, E = { {1, 0, 0}, {0, c, s}, {0, -s, c} } },
  visuals = { { geometry = { box = { dimensions = {0.15, 0.15, 0.15} } } } },
})

return {
  gravity = {0, 0, -9.81},
  configuration = { axis_front = {1, 0, 0}, axis_up = {0, 0, 1}, axis_right = {0, -1, 0} },
  frames = frames,
}
