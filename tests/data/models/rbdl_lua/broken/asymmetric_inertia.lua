-- An inertia that is not symmetric.
return { frames = {
  { name = "base", parent = "ROOT" },
  { name = "arm", parent = "base", joint = { {0,1,0,0,0,0} },
    body = { mass = 1, com = {0,0,0}, inertia = {{1,0.2,0},{0,1,0},{0,0,1}} } },
} }
