-- A memory bomb: ever longer strings kept in a table.
local t = {}
local s = "x"
for i = 1, 1e9 do
  s = s .. string.rep("y", 1e6)
  t[i] = s
end
