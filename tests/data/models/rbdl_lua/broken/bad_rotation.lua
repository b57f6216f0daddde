-- A joint_frame E that is no rotation (a scaling).
return { frames = {
  { name = "base", parent = "ROOT" },
  { name = "arm", parent = "base", joint = { {0,1,0,0,0,0} },
    joint_frame = { E = {{2,0,0},{0,1,0},{0,0,1}} } },
} }
