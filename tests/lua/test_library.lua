-- The Lua library's modules: plot's file output and titles, study's CSV and
-- axis values, sweeps printed with their cases, animate's options, and the
-- helpers the modules share.
local T = dofile("tests/lua/tap.lua")
local plotmod = require "railvib.plot"
local study = require "railvib.study"
local H = require "railvib.help"

local v = vehicle()
local s = v:psd{speed = 200, df = 0.05}

---------------------------------------------------------------- plot to a file

-- The gnuplot script a file plot writes, gnuplot faked (it need not be installed).
local function gnuplot_script(obj, opts)
  local real, script = os.execute, nil
  os.execute = function(cmd)
    if cmd:match("^command %-v gnuplot") then return true, "exit", 0 end
    local path = cmd:match("^gnuplot '([^']+)'")
    if not path then return real(cmd) end
    script = T.readfile(path)
    local f = io.open(script:match("\nset output '([^']+)'"), "wb")
    f:write("x")
    f:close()
    return true, "exit", 0
  end
  local ok, err = pcall(plotmod.plot, obj, opts)
  os.execute = real
  if not ok then return nil, err end
  return script
end

do
  local out = T.tmp .. "/lib_ylim.png"
  local g, err = gnuplot_script(s, {out = out, ylim = {2e-3, 5e-2}})
  T.ok(g and g:find("\nset yrange [0.002:0.050000000000000003]\n", 1, true),
       "a file plot keeps a log axis's ylim as given", g or err)
  T.ok(g and g:find("\nset logscale y\n", 1, true), "the axis is still logarithmic")
  g = gnuplot_script(s, {out = out})
  local lo, hi = (g or ""):match("\nset yrange %[([^:]+):([^%]]+)%]\n")
  T.ok(lo and math.log(tonumber(lo), 10) % 1 < 1e-9 and tonumber(hi) > tonumber(lo),
       "without ylim, whole decades below", g)
  g = gnuplot_script({x = {1, 2}, y = {1, 2}}, {out = out})
  T.ok(g and g:find(" lc 1 notitle", 1, true) and not g:find("title notitle", 1, true),
       "a curve without a label: notitle", g)
  g = gnuplot_script({x = {1, 2}, y = {1, 2}, label = "a"}, {out = out})
  T.ok(g and g:find(' title "a" noenhanced', 1, true), "a labelled curve: its title", g)
  os.remove(out)
end

---------------------------------------------------------------- plot titles

do
  local fig = plotmod.figure({f = {1, 2}, psd = {1, 2}, point = "bogie1", speed = 160})
  T.is(fig.title, "PSD of carbody acceleration, 160 km/h, above bogie 1",
       "a spectrum's point in the title comes from s.point")
  T.is(plotmod.figure(v:psd{speed = 200, at = "bogie2", df = 0.5}).title,
       "PSD of carbody acceleration, 200 km/h, above bogie 2", "a spectrum at bogie2")
  T.is(plotmod.figure(v:psd{speed = 200, at = 13.2, df = 0.5}).title,
       "PSD of carbody acceleration, 200 km/h, x = 13.2 m", "a point given as x stays x")
  T.is(plotmod.figure(v:frf{speed = 100, at = "middle", df = 0.5}).title,
       "FRF of carbody acceleration, 100 km/h, middle of the carbody", "an FRF's title")
  T.is(plotmod.figure({s, v:psd{speed = 100, df = 0.05}}).title,
       "PSD of carbody acceleration, middle of the carbody", "a family at two speeds: no speed")
  local t = v:sweep{speed = {100, 200, 50}, ktr = {10e6, 20e6, 10e6}, what = "rms"}
  fig = plotmod.figure(t)
  T.is(#fig.series, 2, "a sweep: one curve per combination")
  T.is(fig.series[2].label, "ktr=20 MN/m", "labelled by its parameters")
end

---------------------------------------------------------------- sweeps print their cases

do
  local text = tostring(v:sweep{speed = {100, 200, 50}, case = {"none", "damped"}})
  T.ok(not text:find("?", 1, true), "a sweep over case prints no '?'", text)
  T.ok(text:find("\nnone%s+100 ") and text:find("\ndamped%s+200 "), "it prints the case names", text)
  T.ok(railvib.pretty.format(v:sweep{speed = 100, case = {values = {"undamped"}}}):find("\nundamped ", 1, true),
       "also through pretty.format (the prompt)")
end

---------------------------------------------------------------- study.values

do
  local a = study.values{0, 0.7, 0.1}
  T.is(#a, 8, "study.values{0, 0.7, 0.1}: 8 values")
  T.is(a[8], 0.7, "the last is 0.7 exactly, as the sweep snaps it")
  local ok = true
  for _, r in ipairs{{1, 1.7, 0.1}, {2, 2.3, 0.1}, {100, 100.7, 0.1}, {10, 200, 1}, {1, 2.2, 0.3}, {5, 5, 1}, {100, 101, 0.3}} do
    local mine, sweep = study.values(r), v:sweep{speed = r, what = "rms"}.speed
    if #mine ~= #sweep then ok = false end
    for i = 1, #sweep do if mine[i] ~= sweep[i] then ok = false end end
  end
  T.ok(ok, "study.values makes exactly the sweep's axis values")
end

---------------------------------------------------------------- study.csv

do
  local dir = T.tmp .. "/lib_csv"
  T.ok(study.mkdir(dir), "study.mkdir")
  local path = study.csv({csv = dir}, "x", {"a", "b,c", "n"},
                         {{1, "say \"hi\"", 0.1}, {2.5, nil, 3}, {"x"}})
  T.is(path, dir .. "/x.csv", "study.csv returns the path")
  T.is(T.readfile(path), 'a,"b,c",n\n1,"say ""hi""",0.1\n2.5,,3\nx,,\n', "study.csv writes as t:csv")
  local p = io.popen("ls -a '" .. dir .. "'")
  local names = p:read("a")
  p:close()
  T.is(names, ".\n..\nx.csv\n", "no temporary file left")
  T.is(study.csv({}, "x", {"a"}, {}), nil, "without --csv: nothing written")
  local ok, msg = pcall(function() study.csv({csv = dir .. "/no/such"}, "y", {"a"}, {{1}}) end)
  T.ok(not ok and type(msg) == "string" and msg:find("study.csv: cannot write '" .. dir .. "/no/such/y.csv'", 1, true),
       "a missing folder: a clean error naming the file", msg)
  T.ok(not ok and msg:match("^[^:]*test_library%.lua:%d+: "), "raised at the caller's line", msg)
  os.remove(path)
  os.remove(dir)
end

---------------------------------------------------------------- study.figure

do
  local popts = {title = "t", width = 60, height = 12, print = false}
  local write, say = io.write, print
  io.write, print = function() end, function() end
  local ok, err = pcall(study.figure, {term = true}, "f", {x = {1, 2}, y = {1, 2}}, popts)
  io.write, print = write, say
  T.ok(ok, "study.figure in the terminal", err)
  local n = 0
  for _ in pairs(popts) do n = n + 1 end
  T.is(n, 4, "study.figure leaves the caller's options as they were")
end

---------------------------------------------------------------- shared helpers

T.is(study.points, plotmod.point_names, "one table of point names")
T.is(study.points.bogie1, "above bogie 1", "point names")
T.is(study.isatty, plotmod.isatty, "one terminal test")
T.is(plotmod.isatty(0), false, "stdin is no terminal here")
T.is(plotmod.shq("it's"), [['it'\''s']], "one shell quote")

---------------------------------------------------------------- animate

do
  local n, last = v:animate(5, {frames = 1, width = 80.0, height = 16.0, print = false})
  T.is(n, 1, "animate takes width = 80.0, as plot does")
  T.ok(last and last:find("mode 5: carbody bending", 1, true), "and draws the mode")
  T.err(function() v:animate(5, {frames = 1, width = 80.5, print = false}) end,
        "animate: option 'width': expected an integer in [30, 1000], got 80.5", "width = 80.5")
  T.err(function() v:animate(5, {frames = 1, height = "16", print = false}) end,
        "animate: option 'height': expected an integer in [8, 500], got 16", "height = \"16\"")
  T.is(package.loaded["railvib.animate"].shape_X, nil, "animate draws with railvib.shape")
end

---------------------------------------------------------------- parameter kinds

do
  local kinds = {}
  for _, p in ipairs(railvib.paraminfo()) do kinds[p.kind] = H.kindtext(p) end
  T.is(kinds.stored, nil, "a stored parameter has no kind text")
  T.is(kinds.settable, "derived, settable", "settable")
  T.is(kinds.derived, "derived, read-only", "read-only")
  local txt = tostring(v:params())
  T.ok(txt:find("\nmmc .* derived, read%-only ") and txt:find("\nEI .* derived, settable "),
       "v:params() prints the same words", txt)
  T.ok(H.text("EI"):find("\nderived, settable (allowed: > 0)\n", 1, true), "help 'EI' too")
  T.ok(railvib.paramdoc("markdown"):find("| derived, read-only |", 1, true), "paramdoc too")
end

-- animate's last beam point is lc itself: lc * n / n may round above lc,
-- where railvib.shape refuses it (lc = 25.6001 does)
do
  local ok, err = pcall(function()
    vehicle{lc = 25.6001}:animate(1, {frames = 1, print = false})
  end)
  T.ok(ok, "animate with lc = 25.6001 (the beam ends exactly at lc)", tostring(err))
end
