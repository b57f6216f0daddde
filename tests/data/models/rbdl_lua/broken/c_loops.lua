-- C loops that allocate nothing: string.rep of an empty string, table.move of nils.
local s = string.rep("", math.maxinteger)
local t = table.move({}, 1, math.maxinteger - 1, 2)
return { frames = {} }
