-- dofile and loadfile are not in the sandbox.
local m = dofile("/etc/passwd")
return m
