-- A helical axis (turns and slides at once).
return { frames = {
  { name = "base", parent = "ROOT" },
  { name = "screw", parent = "base", joint = { {0,0,1,0,0,0.01} } },
} }
