--[[
railvib.vehfile -- vehicles as files: v:save(path) writes a commented Lua
file of the vehicle's case and stored parameters (each with its meaning,
symbol and unit from the core's one parameter table) that
vehicle.load(path) reads back exactly.

  M.install(rv)   makes rv.vehicle callable with fields (vehicle(),
                  vehicle{...} as before; vehicle.load(path);
                  vehicle.reference, the paper's vehicle's file;
                  vehicle.beam_bending, its beam's mode as a carbody file) and adds
                  v:save to the vehicle methods
  M.text(v)       the file's text
  M.limits        {bytes, memory, steps, seconds}: a file's limits
  M.limits_text() the same in words

A file is Lua text of assignments `name = value`; it runs as data
(core._vehfile_run, src/lua/rvl_vehfile.c): in a Lua state of its own with
only math to read (its own: its random stream is not the program's), no
string methods, and its size, memory, steps and time bounded (M.limits,
which help "vehiclefile" states); every name it sets must be a settable
parameter, case or carbody (a finite-element carbody's modes, or a carbody
file's name, found beside the file).  Errors name the file, the line and
the parameter.
]]

local core = require "railvib.core"
local errors = require "railvib.errors"

local fmt, concat = string.format, table.concat
local raise = errors.raise

local M = {}

-- The limits of a vehicle file (the C side's, rvl_vehfile.h): bytes, the
-- memory of its state, Lua steps and seconds.
M.limits = {bytes = core.limits.vehfile_bytes, memory = core.limits.vehfile_memory,
            steps = core.limits.vehfile_steps, seconds = core.limits.vehfile_seconds}

-- The limits in words, as help "vehiclefile" and railvib(1) give them.
function M.limits_text()
  local L = M.limits
  return fmt("%d MiB of text, %d MiB of memory, %d Lua steps, %g s", L.bytes >> 20, L.memory >> 20,
             L.steps, L.seconds)
end

-- The shortest decimal that reads back as x, with a '.' in any numeric
-- locale and -0 as -0.0: the binding's one exact writer (core._exact), as
-- print(v) and the CSVs write numbers.
local exact = core._exact
M.exact = exact

local function quotecases()
  local out = {}
  for i, c in ipairs(core.enums.case) do out[i] = fmt("%q", c) end
  return concat(out, ", ")
end

-- A list of numbers, exact, NUMS a line after the first's indent.
local NUMS = 6
local function numlist(xs, indent)
  local out = {}
  for i, x in ipairs(xs) do
    out[#out + 1] = exact(x) .. (i < #xs and "," or "")
    if i % NUMS == 0 and i < #xs then out[#out + 1] = "\n" .. indent end
  end
  return "{" .. concat(out, " "):gsub(" \n", "\n") .. "}"
end

-- carbody = {modes = {...}}: a finite-element carbody's modes, exact.
local function carbody_text(c)
  local out = {"carbody = {modes = {   -- flexible modes from a finite-element model (help \"carbody\")"}
  for _, m in ipairs(c.modes) do
    out[#out + 1] = fmt("  {f = %s, zeta = %s, mass = %s, shape = {", exact(m.f), exact(m.zeta),
                        exact(m.mass))
    out[#out + 1] = "    x = " .. numlist(m.shape.x, "        ") .. ","
    out[#out + 1] = "    X = " .. numlist(m.shape.X, "        ") .. "}},"
  end
  out[#out + 1] = "}}"
  return concat(out, "\n")
end

function M.text(v)
  local p = core.vehicle_methods.params(v)      -- a vehicle, or its own error
  local function line(code, comment) return fmt("%-24s-- %s", code .. " ", comment) end
  local out = {
    fmt("-- railvib %s vehicle file: vehicle.load(path) reads it back exactly.", core.version),
    "-- Lua assignments, SI units; each parameter's meaning, symbol and unit after it",
    "-- (help \"params\", railvib(1) PARAMETERS).",
    "",
    line(fmt("case = %q", p.case), "traction-rod case: " .. quotecases()),
  }
  for _, r in ipairs(p) do
    if not r.derived and type(r.value) == "table" then    -- bogies that differ: one each
      for b, x in ipairs(r.value) do
        out[#out + 1] = line(r.name .. b .. " = " .. exact(x),
                             fmt("%s, %s bogie (%s%d, %s)", r.meaning, b == 1 and "front" or "rear",
                                 r.symbol, b, r.unit))
      end
    elseif not r.derived then
      out[#out + 1] = line(r.name .. " = " .. exact(r.value),
                           fmt("%s (%s, %s)", r.meaning, r.symbol, r.unit))
    end
  end
  local info = {}
  for _, r in ipairs(core.paraminfo_all()) do info[r.name] = r end
  for i, e in ipairs(p.equipment) do                 -- each item by its four rows
    for _, f in ipairs{"x", "m", "k", "c"} do
      local r = info[fmt("eq%d_%s", i, f)]
      out[#out + 1] = line(r.name .. " = " .. exact(e[f]), fmt("%s (%s, %s)", r.meaning, r.symbol, r.unit))
    end
  end
  if p.carbody then out[#out + 1] = carbody_text(p.carbody) end
  return concat(out, "\n") .. "\n"
end

local function save(v, path)
  if getmetatable(v) ~= "railvib.vehicle" then
    raise(fmt("save: expected a vehicle as self (call it as v:save(path), with a colon), got %s",
              core._describe(v)))
  end
  if type(path) ~= "string" then
    raise(fmt("save: expected a file name, e.g. v:save(\"my.vehicle.lua\"), got %s",
              core._describe(path)))
  end
  local text = M.text(v)
  local ok, msg = pcall(core._writefile, "save", path, text)
  if not ok then raise((tostring(msg):gsub("^[^\n]-railvib/[%w_]+%.lua:%d+: ", ""))) end
  return v
end

-- The names a file may set, for the message of one it may not.
local function settable()
  local out = {}
  for i, n in ipairs(core.settable) do out[i] = n end
  out[#out + 1] = "case"
  out[#out + 1] = "carbody"
  return out
end

local function where(path, line)
  return line and fmt("'%s' line %d", path, line) or fmt("'%s'", path)
end

-- Run the chunk as data (core._vehfile_run: a state of its own, math alone
-- to read, no string methods, its memory, steps and time bounded, every
-- name it sets checked there before any value is copied out, the copy
-- bounded too); the settings and each one's line, each name set once.
local function run(chunk, path)
  local allowed = {}
  for _, n in ipairs(settable()) do allowed[n] = true end
  local done, ok, sets, line = pcall(core._vehfile_run, chunk, "@" .. path, allowed)
  if not done and errors.interrupt(ok) then raise(errors.INTERRUPTED) end   -- at the caller's line
  if not done then error(ok, 0) end
  if not ok and type(sets) == "table" then   -- a name that may not be set
    local k = sets.name
    local near = k and core._nearmiss(k, settable()) or nil
    raise(fmt("vehicle.load: %s: unknown parameter %s%s; settable: %s", where(path, line),
      k and "'" .. core._printable(k, 40) .. "'" or sets.got,
      near and fmt(" (did you mean '%s'?)", near) or "", concat(settable(), " ")))
  end
  if not ok then   -- a Lua error's message names the file; a limit's needs it
    local named = sets:sub(1, #path + 1) == core._printable(path, #path) .. ":"
    raise(fmt("vehicle.load: %s%s", (line or not named) and where(path, line) .. ": " or "", sets))
  end
  local vals, lines = {}, {}
  for _, a in ipairs(sets) do
    local k = a.name
    if lines[k] then
      raise(fmt("vehicle.load: %s: '%s' is set twice (first on line %d)", where(path, a.line), k, lines[k]))
    end
    vals[k], lines[k] = a.value, a.line
  end
  return vals, lines
end

-- Whether x may be the value of k in a file, and what k takes: case a
-- case's name; carbody its modes (checked by core.vehicle: their shape,
-- keys and numbers) or a carbody file's name; the rest finite numbers.
local function valid(k, x)
  if k == "case" then return type(x) == "string", "a case: " .. quotecases() end
  if k == "carbody" then
    return type(x) == "table" or type(x) == "string",
           "{modes = {...}} or a carbody file's name (help \"carbody\")"
  end
  return type(x) == "number" and x == x and x ~= math.huge and x ~= -math.huge, "a finite number"
end

local function load_(path)
  if type(path) ~= "string" then
    raise(fmt("vehicle.load: expected a file name, e.g. vehicle.load(\"my.vehicle.lua\"), got %s",
              core._describe(path)))
  end
  local odd = core._notregular(path)           -- a FIFO would keep the load waiting
  if odd then raise(fmt("vehicle.load: cannot read '%s': %s", core._printable(path, 200), odd)) end
  local fh, why = io.open(path, "rb")
  if not fh then raise(fmt("vehicle.load: cannot read '%s': %s", path, why)) end
  local text = fh:read(M.limits.bytes + 1)
  fh:close()
  if text and #text > M.limits.bytes then
    raise(fmt("vehicle.load: '%s' is larger than %d bytes: not a vehicle file", path, M.limits.bytes))
  end
  local vals, lines = run(text or "", path)
  for k, x in pairs(vals) do
    local okval, want = valid(k, x)
    if not okval then
      raise(fmt("vehicle.load: %s: parameter '%s': expected %s, got %s", where(path, lines[k]), k,
                want, core._describe(x)))
    end
  end
  if type(vals.carbody) == "string" then   -- beside the file or below it, nowhere else
    local c = vals.carbody
    if c:find("^/") or ("/" .. c .. "/"):find("/%.%./") then
      raise(fmt("vehicle.load: %s: parameter 'carbody': a vehicle file names a carbody file "
                .. "beside it or in a folder below it (no '/' first, no '..'), got '%s'",
                where(path, lines.carbody), core._printable(c, 200)))
    end
    vals.carbody = (path:match("^(.*/)") or "") .. c
  end
  local ok, v = pcall(core.vehicle, vals)
  if not ok then
    local msg = tostring(v):gsub("^.-vehicle: ", "")
    local name = msg:match("^parameter '([%w_]+)'") or msg:match("^([%w_]+) = ") or
                 msg:match("^(carbody)[%.: ]")
    raise(fmt("vehicle.load: %s: %s", where(path, name and lines[name]), msg))
  end
  return v
end

-- A file shipped in lua/railvib/vehicles/: reference.lua, the paper's
-- vehicle; beam_bending.csv, its beam's first bending mode as a carbody
-- file (man/update-carbody writes it).
local function shipped(name)
  local here = debug.getinfo(1, "S").source:match("^@(.*[/\\])[^/\\]*$") or "./"
  return here .. "vehicles/" .. name
end

function M.install(rv)
  local fields = {load = load_, reference = shipped("reference.lua"),
                  beam_bending = shipped("beam_bending.csv")}
  rv.vehicle = setmetatable(fields, {
    __call = core._vehicle_call,      -- vehicle(...) is core.vehicle(...), its errors at the caller
    __name = "railvib.vehicle_constructor",
  })
  core.vehicle_methods.save = save
  M.load = load_
end

return M
