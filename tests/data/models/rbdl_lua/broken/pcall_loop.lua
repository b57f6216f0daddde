-- A loop that catches every error with pcall, inside an endless loop.
while true do
  pcall(function() while true do end end)
end
