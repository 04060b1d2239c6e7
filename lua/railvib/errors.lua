--[[
railvib.errors -- how the Lua-side library (plot, animate, study, help) raises
errors and guards its own pcalls.

  errors.raise(msg)        error(msg) at the first caller outside the library:
                           "script.lua:12: plot: ...", as the binding's errors
                           name the line that called them, however deep in the
                           library the check sits
  errors.INTERRUPTED       the Ctrl-C error's words ("interrupted!", the binding's)
  errors.interrupt(err)    is err the Ctrl-C error?
  errors.try(f, ...)       pcall(f, ...), but Ctrl-C is not caught: an
                           interrupt goes on up, as "interrupted!" at the
                           first caller outside the library
  errors.relay(f, ...)     f(...), whose errors that name a line of the library
                           (a binding function called from a Lua wrapper) are
                           said again from the first caller outside it
  errors.relay_edit(edit, f, ...)  the same, edit(msg) rewriting such a message
  errors.source            the library's source prefix ("@/x/lua/railvib/"):
                           the program's tracebacks leave its frames out
  errors.QUIT              the error a script raises to end itself (q at a
                           study's pause): the program ends with its .status
                           (0 when nil), the REPL goes on, railvib.run returns
]]

local E = {}

local getinfo = debug.getinfo
-- The binding spells it, once (RVL_INTERRUPTED).
local INTERRUPTED = require("railvib.core")._interrupted_message
E.INTERRUPTED = INTERRUPTED

-- The library's folder, as Lua names the sources in it ("@/x/lua/railvib/").
local here = getinfo(1, "S").source:match("^(@.*[/\\])[^/\\]*$")
-- The program leaves the frames of these sources (and the C functions they
-- call) out of a traceback: an error from the library shows the user's code.
E.source = here

local function in_library(info)
  return info.what == "C" or (here ~= nil and info.source:sub(1, #here) == here)
end

function E.raise(msg)
  -- level 1 is this function; find the first Lua caller that is not ours
  local level = 2
  while true do
    local info = getinfo(level, "S")
    if info == nil then error(msg, 0) end      -- called from C only: no position
    if not in_library(info) then error(msg, level) end
    level = level + 1
  end
end

-- The host's SIGINT hook and the binding raise "interrupted!" (with the
-- position of the Lua code it stopped, if any).
function E.interrupt(err)
  return type(err) == "string" and err:sub(-#INTERRUPTED) == INTERRUPTED
end

-- The binding's errors name the line that called it: behind a wrapper of
-- the library's, that line is ours, so it is taken off and the message
-- raised again from the user's line.  Other errors go on as they are.
local short = here and here:sub(2)
local function held(f, ...)       -- not a tail call: a C f's errors name this line
  local r = table.pack(f(...))
  return table.unpack(r, 1, r.n)
end
-- edit (may be nil) rewrites such a message before it is raised again.
function E.relay_edit(edit, f, ...)
  local r = table.pack(E.try(held, f, ...))
  if r[1] then return table.unpack(r, 2, r.n) end
  local msg = r[2]
  if type(msg) == "string" and short and msg:sub(1, #short) == short then
    msg = msg:gsub("^[^\n]-:%d+: ", "", 1)
    E.raise(edit and edit(msg) or msg)
  end
  error(msg, 0)
end
function E.relay(f, ...) return E.relay_edit(nil, f, ...) end

-- A stock lua5.4 knows nothing of it: there it prints as these words.
E.QUIT = setmetatable({}, {__name = "railvib.quit",
                           __tostring = function() return "the script ended itself (q)" end})
-- Whether the program below catches QUIT (rvl_open sets it to 1): under a
-- stock lua5.4 nothing does, and study.finish then ends a script lua5.4
-- was started on by itself.
E.quit_catchers = 0

function E.try(f, ...)
  local res = table.pack(pcall(f, ...))
  if not res[1] and E.interrupt(res[2]) then E.raise(INTERRUPTED) end
  return table.unpack(res, 1, res.n)
end

return E
