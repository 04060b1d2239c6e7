-- Thousands of random and hostile calls over the whole API: wrong types,
-- NaN, inf, huge and negative numbers, absent fields, cyclic tables, tables
-- whose metamethods raise, wrong self.  Only clean Lua errors are allowed
-- (pcall returns false and a string); the host must survive; the printer and
-- help never raise.  RAILVIB_QUICK=1 runs fewer calls (sanitizers, valgrind).
local T = dofile("tests/lua/tap.lua")
local H = require "railvib.help"
local pretty = railvib.pretty

local N = T.quick and 1500 or 8000
math.randomseed(20261212)
local R = math.random

local v = vehicle()
local s = v:psd{speed = 200, band = {0, 5}, df = 0.5}
local h = v:frf{speed = 200, band = {0, 5}, df = 0.5}
local sw = v:sweep{speed = {100, 200, 50}, ktr = {values = {1e7, 2e7}}}
local cyc = {}
cyc[1], cyc.x, cyc.values = cyc, cyc, cyc
local evil = setmetatable({}, {
  __index = function() error("evil index") end, __newindex = function() error("evil newindex") end,
  __len = function() error("evil len") end, __pairs = function() error("evil pairs") end,
  __tostring = function() error("evil tostring") end, __eq = function() error("evil eq") end,
})
local weird = setmetatable({}, {__tostring = function() return {} end, __name = 5})

local pool = table.pack(
  nil, true, false, 0, 1, -1, 0.5, 2, 1e308, -1e308, math.huge, -math.huge, 0 / 0, -(0 / 0),
  math.maxinteger, math.mininteger, 1e-300, 5e-324, 200, 100, 13.2, 3.7, 26.4, 27, 1e7, 25e3, 3e9,
  "", "middle", "bogie1", "bogie2", "centre", "good", "poor", "rms", "nmv", "none", "damped",
  "undamped", "ktr", "speed", "x", "200", "1e7", string.rep("a", 300), "\0\1\2\255", "%s%n%d",
  {}, {1}, {1, 2}, {0, 5}, {5, 0}, {0, 1e308}, {10, 200, 50}, {100, 200, 0}, {100, 200, -5},
  {values = {1e7, 2e7}}, {values = {}}, {values = {"none", "damped"}}, {values = cyc},
  {values = {0 / 0}}, {"middle", "bogie1"}, {"middle", cyc}, {A = 1e-7}, {A = -1}, {A = "x"},
  {Oc = 0}, {B = 1}, {"rms", "nmv"}, {"max"}, {"ktr"}, {"case", "ktr"},
  cyc, evil, weird, print, coroutine.create(function() end), io.stdout, v, s, h, sw,
  setmetatable({}, {__index = v}), vehicle, railvib)

local keys = {"speed", "at", "track", "band", "df", "what", "order", "case", "values", "A", "Oc",
              "Or", "bogus", "sped", 1, 2, true, 1.5}
for _, n in ipairs(railvib.paramnames) do keys[#keys + 1] = n end

local function pick()
  return pool[R(pool.n)]
end

local function randtable(depth)
  local t = {}
  for _ = 1, R(0, 4) do
    local k = keys[R(#keys)]
    local x
    if depth < 2 and R() < 0.2 then x = randtable(depth + 1) else x = pick() end
    t[k] = x
  end
  if R() < 0.1 then t[R(3)] = pick() end
  if R() < 0.05 then setmetatable(t, getmetatable(evil)) end
  return t
end

local function value()
  if R() < 0.6 then return pick() end
  return randtable(0)
end

-- options that are often nearly valid, so the calls get past the first check
local function options(small)
  local o = randtable(0)
  if getmetatable(o) then return o end
  if R() < 0.7 then o.speed = ({200, 100, 160, 50, 0, -1, 0 / 0, "x", 1e9})[R(9)] end
  if small then
    if o.band == nil then o.band = {0, 5} end
    if o.df == nil then o.df = 0.5 end
  end
  return o
end

local function sweepopts()
  local o = {speed = ({{100, 200, 50}, 150, {values = {100, 200}}, {1, 2}, {0, 100, 50}, "x"})[R(6)]}
  for _ = 1, R(0, 2) do o[keys[R(#keys)]] = pick() end
  if R() < 0.3 then o.ktr = {values = {1e7, 2e7}} end
  if R() < 0.2 then o.case = {values = {"none", "damped"}} end
  if R() < 0.2 then o.at = {"middle", pick()} end
  return o
end

local paths = {T.tmp .. "/fuzz.csv", "/nonexistent-dir/x.csv", "", T.tmp, false, 5, cyc}

local bad, calls, errors = {}, 0, 0
local function try(what, f, ...)
  calls = calls + 1
  local ok, err = pcall(f, ...)
  if not ok then
    errors = errors + 1
    if type(err) ~= "string" or err:find("(null)", 1, true) or #err > 4000 then
      bad[#bad + 1] = what .. ": " .. tostring(err)
    end
  end
  return ok, err
end

-- never raises
local function mustnot(what, f, ...)
  calls = calls + 1
  local ok, err = pcall(f, ...)
  if not ok then bad[#bad + 1] = what .. " raised: " .. tostring(err) end
end

local methods = {"rms", "nmv", "psd", "frf", "sweep", "modes", "params", "copy", "set"}
local smethods = {"at", "peaks", "csv", "rms", "nmv"}
local libfns = {"ha", "hb", "hab", "track_psd", "comfort", "shape", "paramdoc", "vehicle",
                "paraminfo"}

local w = vehicle()
for i = 1, N do
  if i % 100 == 0 then w = vehicle() end
  local k = R(14)
  if k == 1 then
    try("vehicle(x)", vehicle, value())
  elseif k == 2 then
    try("w[k] = x", function() w[keys[R(#keys)]] = pick() end)
  elseif k == 3 then
    try("w[k]", function() return w[pick()] end)
    try("w[name]", function() return w[keys[R(#keys)]] end)
  elseif k <= 6 then
    local m = methods[R(#methods)]
    local self = R() < 0.85 and w or pick()
    local opts = m == "sweep" and sweepopts() or options(m == "psd" or m == "frf")
    if R() < 0.1 then opts = pick() end
    try("w:" .. m, railvib.vehicle_methods[m], self, opts)
  elseif k == 7 then
    local m = smethods[R(#smethods)]
    local obj = R() < 0.5 and s or h
    local f = obj[m]
    if f then
      local arg
      if m == "csv" then arg = paths[R(#paths)]            -- never a name in the work tree
      elseif R() < 0.5 then arg = R() * 60 else arg = pick() end
      try("s:" .. m, f, R() < 0.85 and obj or pick(), arg)
    end
  elseif k == 8 then
    mustnot("s[k]", function() return s[pick()], h[pick()], #s, #h end)
    try("s[k] = x", function() s[keys[R(#keys)]] = pick() end)
  elseif k == 9 then
    local fn = libfns[R(#libfns)]
    if fn == "vehicle" then try("railvib.vehicle", railvib.vehicle, randtable(0))
    else try("railvib." .. fn, railvib[fn], value(), R() < 0.5 and {speed = 200} or value()) end
  elseif k == 10 then
    mustnot("pretty.format", pretty.format, value(), R() < 0.5 and randtable(0) or nil)
  elseif k == 11 then
    mustnot("help text", H.text, value())
  elseif k == 12 then
    mustnot("tostring", function() return tostring(w), tostring(s), tostring(h), tostring(sw) end)
    try("sw:csv", sw.csv, R() < 0.8 and sw or pick(), paths[R(#paths)])
  elseif k == 13 then
    try("copy", w.copy, w, randtable(0))
    try("set", w.set, w, randtable(0))
  else
    -- a fresh vehicle from random settings, then one response on it
    local ok, x = try("vehicle{}", vehicle, randtable(0))
    if ok then try("x:rms", x.rms, x, options(true)) end
  end
end
collectgarbage()
collectgarbage()

T.ok(#bad == 0, string.format("fuzz: %d calls (%d raised), only clean errors", calls, errors),
     table.concat(bad, "\n", 1, math.min(#bad, 20)))
T.ok(errors > calls / 4 and errors < calls, "fuzz: the calls mix errors and successes")
T.ok(v:rms{speed = 200} == vehicle():rms{speed = 200}, "the program still computes after the fuzz")
