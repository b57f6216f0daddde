-- Work that neither grows memory nor runs many instructions: each turn builds a ten-megabyte string in
-- C (string.rep, then a concatenation) and drops it. Found by fuzz_model_lua.
local s = "x"
for i = 1, 1e9 do
  local dropped = s .. string.rep("y", 1e7)
end
return { frames = {} }
