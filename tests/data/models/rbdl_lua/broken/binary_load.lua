-- A binary chunk through load() (refused: text only).
local f, problem = load("\27Lua\x54\0")
assert(f, problem)
return { frames = {} }
