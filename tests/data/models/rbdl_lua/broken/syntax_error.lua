-- A syntax error on line 3.
return {
  frames = { { name = "a" parent = "ROOT" } },
}
