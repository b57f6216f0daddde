-- A negative mass.
return { frames = {
  { name = "base", parent = "ROOT" },
  { name = "arm", parent = "base", joint = { {0,1,0,0,0,0} },
    body = { mass = -1.5, com = {0,0,0}, inertia = {{1,0,0},{0,1,0},{0,0,1}} } },
} }
