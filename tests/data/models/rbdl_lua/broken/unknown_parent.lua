-- A frame whose parent is not defined above it.
return { frames = {
  { name = "base", parent = "ROOT", joint = { {0,0,0,1,0,0} } },
  { name = "arm", parent = "bsae", joint = { {0,1,0,0,0,0} } },
} }
