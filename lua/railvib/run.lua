--[[
railvib.run -- a study script run from Lua (the prompt, another script),
handing back what it returns.

  local results = railvib.run("scripts/lesson.lua", "--quick", "--step", "4")

The script's arguments are its ... and its global arg (arg[0] the file),
as `railvib FILE ARGS` gives them; arg is restored afterwards.  A script
that ends itself (study.finish: q at its pause, --help, a usage error,
whose message it printed) returns nothing; its errors,
Ctrl-C included, go on up with the script's own line in them.
]]

local errors = require "railvib.errors"
local core = require "railvib.core"

local M = {}

local function restore(old, res)
  rawset(_G, "arg", old)
  if res[1] then return table.unpack(res, 2, res.n) end
  if rawequal(res[2], errors.QUIT) then return end
  error(res[2], 0)
end

function M.run(file, ...)
  if type(file) ~= "string" then
    errors.raise(string.format("run: expected a script's file name, e.g. railvib.run(\"scripts/"
      .. "tour.lua\", \"--quick\"), got %s", core._describe(file)))
  end
  local chunk, msg = loadfile(file, "t")
  if not chunk then errors.raise("run: " .. msg) end
  local args = {[0] = file}
  for i = 1, select("#", ...) do
    local a = select(i, ...)
    if type(a) ~= "string" and type(a) ~= "number" then
      errors.raise(string.format("run: argument %d: expected a string or a number (as on the "
        .. "command line), got %s", i, core._describe(a)))
    end
    args[i] = tostring(a)
  end
  local old = rawget(_G, "arg")
  rawset(_G, "arg", args)
  return restore(old, table.pack(pcall(chunk, table.unpack(args, 1, #args))))
end

return M
