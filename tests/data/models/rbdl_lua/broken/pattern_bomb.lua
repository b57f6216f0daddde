-- A pattern whose backtracking would take ages on a long subject.
local s = string.rep("a", 100000)
return { frames = {}, found = s:find(string.rep("a*", 20) .. "b") }
