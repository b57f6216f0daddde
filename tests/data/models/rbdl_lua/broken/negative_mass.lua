-- A negative mass, on a frame with a child (the child is not reported too).
return { frames = {
  { name = "base", parent = "ROOT" },
  { name = "arm", parent = "base", joint = { {0,1,0,0,0,0} },
    body = { mass = -1.5, com = {0,0,0}, inertia = {{1,0,0},{0,1,0},{0,0,1}} } },
  { name = "hand", parent = "arm", joint = { {1,0,0,0,0,0} } },
} }
