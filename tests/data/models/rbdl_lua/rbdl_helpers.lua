-- Helpers required by virtual_chain.lua (require "rbdl_helpers" loads this file from the model's folder).
local M = {
  tx = {0, 0, 0, 1, 0, 0}, ty = {0, 0, 0, 0, 1, 0}, tz = {0, 0, 0, 0, 0, 1},
  rx = {1, 0, 0, 0, 0, 0}, ry = {0, 1, 0, 0, 0, 0}, rz = {0, 0, 1, 0, 0, 0},
}
function M.diagonal(a, b, c) return { {a, 0, 0}, {0, b, 0}, {0, 0, c} } end
return M
