-- A runtime error on line 3.
local frames = nil
local n = #frames
return { frames = frames }
