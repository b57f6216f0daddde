-- An unknown joint type string.
return { frames = {
  { name = "base", parent = "ROOT", joint = { "JointTypeWobbly" } },
} }
