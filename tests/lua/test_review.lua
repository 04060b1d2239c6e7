-- Fixes from the second review: error positions, CSV paths, frequency
-- bounds, the sweep's combination cap, help for methods, wording, the
-- completion lists, the params header, and which mode a peak belongs to.
local T = dofile("tests/lua/tap.lua")
local H = require "railvib.help"

local v = vehicle()
local s = v:psd{speed = 200, df = 0.05}
local h = v:frf{speed = 200, band = {0, 10}, df = 0.5}
local t = v:sweep{speed = {100, 200, 50}}

-- Run src as a chunk named "user" (v, s, h, t visible); its error message.
local function fails(src)
  local env = setmetatable({v = v, s = s, h = h, t = t}, {__index = _G})
  local f = assert(load(src, "=user", "t", env))
  local ok, msg = pcall(f)
  if ok then return "(no error)" end
  return tostring(msg)
end

-- msg starts with "user:LINE: " then text (plain)
local function at(msg, line, text, name)
  local head = "user:" .. line .. ": " .. text
  return T.ok(msg:sub(1, #head) == head, name, "message: " .. msg .. "\nwant it to start: " .. head)
end

---------------------------------------------------------------- 1. file:line: everywhere

at(fails("local x = 1\nv:rms{spead = 3}\n"), 2, "rms: unknown option 'spead' (did you mean 'speed'?)",
   "an unknown option says where")
at(fails("v.foo = 1\n"), 1, "vehicle: unknown parameter 'foo'", "v.foo = 1 says where")
at(fails("local w = vehicle{ktrr = 1}\n"), 1, "vehicle: unknown parameter 'ktrr' (did you mean 'ktr'?)",
   "vehicle{ktrr} says where")
at(fails("local w = vehicle{mmc = 1}\n"), 1, "vehicle: parameter 'mmc' (modal mass of the bending mode) "
   .. "is derived and read-only", "vehicle{mmc} says where")
at(fails("\nlocal x = v.foo\n"), 2, "vehicle: no parameter or method 'foo'", "reading v.foo says where")
at(fails("local r = v:sweep{speed = 100, ktr = -1}\n"), 1,
   "sweep: the combination ktr = -1 is not valid: parameter 'ktr'", "a bad sweep combination says where")
at(fails("local r = v:copy{kmc = 1}\n"), 1, "copy: parameter 'kmc'", "copy{kmc} says where")
at(fails("local r = v:sweep{speed = 100, mmc = {values = {1, 2}}}\n"), 1, "sweep: parameter 'mmc'",
   "sweeping a read-only parameter says where")
at(fails("local r = s:peaks{mni = 1}\n"), 1, "peaks: unknown option 'mni'", "peaks{mni} says where")

---------------------------------------------------------------- 2. Lua-side csv at the user's line

local missing = "/nonexistent-dir/x.csv"
at(fails("t:csv('" .. missing .. "')\n"), 1, "csv: cannot write '" .. missing .. "'", "t:csv says where")
at(fails("local m = v:modes()\nm:csv('" .. missing .. "')\n"), 2, "csv: cannot write", "m:csv says where")
at(fails("local p = s:peaks()\n\np:csv('" .. missing .. "')\n"), 3, "csv: cannot write", "p:csv says where")
at(fails("v:params():csv('" .. missing .. "')\n"), 1, "csv: cannot write", "params csv says where")
at(fails("s:csv('" .. missing .. "')\n"), 1, "csv: cannot write", "s:csv says where")
T.ok(not fails("t:csv('" .. missing .. "')\n"):find("init.lua", 1, true), "no init.lua in a csv message")
at(fails("t:csv(5)\n"), 1, "csv: expected a file name, e.g. t:csv(\"out.csv\"), got 5", "t:csv(5) says where")

---------------------------------------------------------------- 3. frequencies bounded, results finite

for _, case in ipairs{
  {"s:at", function(f) return s:at(f) end, "at"},
  {"h:at", function(f) return h:at(f) end, "at"},
  {"ha", railvib.ha, "ha"}, {"hb", railvib.hb, "hb"}, {"hab", railvib.hab, "hab"},
  {"track_psd", function(f) return railvib.track_psd(f, {speed = 200}) end, "track_psd"},
} do
  local name, fn, prefix = case[1], case[2], case[3]
  for _, f in ipairs{1e300, 1e7, math.huge} do
    T.err(function() return fn(f) end, prefix .. ": expected a frequency in Hz, a finite number >= 0 and <= 1000000, got ",
          name .. "(" .. f .. ") is refused")
  end
  local ok, x = pcall(fn, 1e6)
  T.ok(ok and x == x and math.abs(x) < math.huge, name .. "(1e6) is finite", tostring(x))
end
T.ok(vehicle():psd{speed = 200, band = {0, 1}, df = 0.5}:at(1e6) >= 0, "s:at(1e6), the bound itself")

---------------------------------------------------------------- 4. NUL in a path

do
  local base = T.tmp .. "/nul"
  local path = base .. "\0tail.csv"
  T.err(function() s:csv(path) end, "csv: expected a file name without NUL bytes (\\0), got \"",
        "s:csv refuses a NUL")
  T.err(function() h:csv(path) end, "csv: expected a file name without NUL bytes", "h:csv refuses a NUL")
  T.err(function() t:csv(path) end, "csv: expected a file name without NUL bytes", "t:csv refuses a NUL")
  T.err(function() v:modes():csv(path) end, "csv: expected a file name without NUL bytes", "m:csv refuses a NUL")
  T.is(T.readfile(base), nil, "nothing written at the truncated path")
  local leftovers = io.popen("ls '" .. T.tmp .. "' 2>/dev/null"):read("a")
  T.ok(not leftovers:find("nul", 1, true), "no temporary left", leftovers)
end

---------------------------------------------------------------- 5. the combination cap

T.err(function() return v:sweep{speed = 100, ktr = {values = {1e6, 2e6}}, ctr = {0, 999, 1},
                                 kss = {1e5, 1.99e5, 1e3}} end,
      {"sweep: 200000 combinations of the swept parameters asked for (kss 100 x ktr 2 x ctr 1000); ",
       "at most 100000"}, "too many combinations, though few results")
T.err(function() return v:sweep{speed = 100, ktr = {1, 100000, 1}, ctr = {1, 100000, 1},
                                 kss = {1, 100000, 1}, kps = {1, 100000, 1}} end,
      {"sweep: 1e+20 combinations", "at most 100000"}, "a product past size_t is caught")
do
  local ok, r = pcall(v.sweep, v, {speed = 100, ktr = {values = {1e7, 2e7}}, what = "rms"})
  T.ok(ok and #r.combos == 2, "a small sweep still runs", tostring(r))
end

---------------------------------------------------------------- 6. help

for _, case in ipairs{
  {s.peaks, "peaks", "help(s.peaks)"}, {s.csv, "csv", "help(s.csv)"}, {h.csv, "csv", "help(h.csv)"},
  {h.at, "frf", "help(h.at)"}, {s.at, "spectrum", "help(s.at)"}, {s.rms, "spectrum", "help(s.rms)"},
  {t.csv, "csv", "help(t.csv)"}, {v:modes().csv, "csv", "help(m.csv)"},
  {railvib.shape, "shape", "help(railvib.shape)"},
} do
  local text = H.text(case[1])
  T.ok(text ~= nil and text == H.text(case[2]), case[3], tostring(text))
end
for _, name in ipairs{"shape", "csv", "order"} do
  local text = H.text(name)
  T.ok(text and text:find("Example:", 1, true), "help '" .. name .. "' has an example")
  T.ok(H.text():find("\n  " .. name .. " ", 1, true), "help() lists " .. name)
end
T.ok(H.text("EI"):find("vehicle{EI = 3.158e+09}", 1, true), "help EI: the reference value",
     H.text("EI"))
T.ok(H.text("zeta_c"):find("vehicle{zeta_c = 0.015}", 1, true), "help zeta_c: the reference value",
     H.text("zeta_c"))
T.ok(not H.text("EI"):find("= 1}", 1, true), "no meaningless EI = 1")
T.ok(H.text("peaks"):find("15 %", 1, true) and H.text("peaks"):find("min", 1, true),
     "help peaks: the mode rule and min")

---------------------------------------------------------------- 7. wording

T.err(function() v.params() end, "params: expected a vehicle as self (call it as v:params(), with a colon)",
      "v.params() shows v:params()")
T.err(function() v.modes() end, "modes: expected a vehicle as self (call it as v:modes(), with a colon)",
      "v.modes() shows v:modes()")
T.err(function() v.rms() end, "call it as v:rms{...}", "v.rms() still shows the table")
do
  local ok, msg = pcall(function() vehicle{Jc = 1e-300}:modes() end)
  T.ok(not ok and msg:find("modes: ", 1, true) and not msg:find("modes: modes:", 1, true),
       "no doubled prefix from a core message", msg)
end
T.err(function() t.csv(5) end, "csv: expected a sweep result as self (call it as t:csv(...), with a colon), got 5",
      "t.csv(5) describes the value")
T.err(function() t.csv("x") end, 'got "x"', "t.csv('x') quotes the string")
T.err(function() t:csv({}) end, "csv: expected a file name, e.g. t:csv(\"out.csv\"), got a table",
      "t:csv({}) describes the value")

---------------------------------------------------------------- 8. completion lists

do
  local set = {}
  for _, n in ipairs(railvib.settable) do set[n] = true end
  for _, p in ipairs(railvib.paraminfo()) do
    T.is(set[p.name] == true, p.kind ~= "derived", "railvib.settable and " .. p.name)
  end
  for _, m in ipairs{"vehicle", "copy", "set"} do
    local names = table.concat(railvib.options[m], " ")
    T.ok(not (" " .. names .. " "):find(" kmc ", 1, true) and names:find("ktr", 1, true) and
         names:find("case", 1, true) and names:find("EI", 1, true), "options." .. m .. ": settable only", names)
  end
  T.ok(not table.concat(railvib.options.sweep, " "):find("kmc", 1, true), "options.sweep: no kmc")
  local function names(obj, sep)
    local list = debug.getmetatable(obj).__complete(obj, sep)
    local r = {}
    for _, n in ipairs(list) do r[n] = true end
    return r
  end
  local colon, dot = names(s, ":"), names(s, ".")
  T.ok(colon.peaks and colon.csv and colon.at and not colon.psd and not colon.f and not colon.speed,
       "s:<TAB> offers the methods only")
  T.ok(dot.f and dot.psd and dot.speed and dot.label and dot.peaks, "s.<TAB> offers the fields (and methods, as v.)")
  local hcolon, hdot = names(h, ":"), names(h, ".")
  T.ok(hcolon.at and hcolon.csv and not hcolon.mag, "h:<TAB> offers the methods only")
  T.ok(hdot.mag and hdot.phase and hdot.speed, "h.<TAB> offers the fields")
end

---------------------------------------------------------------- 9. the params header

do
  local text = tostring(v:params())
  local head = text:match("\n([^\n]*)\n%-")
  T.ok(head and head:find("unit%s+kind%s+meaning"), "params: the settable column has a header", text)
end

---------------------------------------------------------------- 10. peaks: mode only when close

do
  local pk = s:peaks()
  local far, named = 0, 0
  local modes = v:modes()
  for _, p in ipairs(pk) do
    local near = false
    for _, m in ipairs(modes) do
      if math.abs(p.f - m.f) <= math.max(0.15 * m.f, 0.5) then near = true end
    end
    if p.mode then named = named + 1 end
    if not near then
      far = far + 1
      T.ok(p.mode == nil and p.mode_f == nil, string.format("peak at %.2f Hz: no mode", p.f))
    else
      T.ok(p.mode ~= nil and math.abs(p.f - p.mode_f) <= math.max(0.15 * p.mode_f, 0.5),
           string.format("peak at %.2f Hz: a close mode", p.f))
    end
  end
  T.ok(far >= 5 and named >= 3, "wheelbase lobes unnamed, the modes named", far .. " " .. named)
  local top = 0
  for _, p in ipairs(pk) do top = math.max(top, p.psd) end
  local some = s:peaks{min = 1e-2}
  local want = 0
  for _, p in ipairs(pk) do if p.psd >= 1e-2 * top then want = want + 1 end end
  T.ok(#some == want and #some < #pk and #some > 0, "peaks{min = 1e-2}", #some .. " of " .. #pk)
  T.is(getmetatable(some) and getmetatable(some).__name, "railvib.peaks", "peaks{min} are typed")
  T.is(#s:peaks{min = 0}, #pk, "min = 0 keeps all")
  T.is(#s:peaks{}, #pk, "peaks{} keeps all")
  T.err(function() s:peaks{min = 2} end, "peaks: option 'min': expected a number in [0, 1]", "min = 2")
  T.err(function() s:peaks{min = 0 / 0} end, "peaks: option 'min': expected a number in [0, 1]", "min = nan")
  local txt = tostring(pk)
  T.ok(txt:find("mode f (Hz)", 1, true), "peaks still print as a table")
end
