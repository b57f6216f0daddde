-- Returns nothing (RBDL reads what the file returns).
local model = { frames = { { name = "a", parent = "ROOT" } } }
