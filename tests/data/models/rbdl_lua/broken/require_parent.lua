-- require may load only modules beside the model.
local x = require "../x"
return x
