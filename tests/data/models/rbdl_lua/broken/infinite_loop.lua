-- An endless loop: the sandbox stops it after its instruction limit.
local n = 0
while true do n = n + 1 end
