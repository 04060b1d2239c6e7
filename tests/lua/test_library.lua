-- The Lua library's modules: plot's file output and titles, study's CSV and
-- axis values, sweeps printed with their cases, animate's options, and the
-- helpers the modules share.
local T = dofile("tests/lua/tap.lua")
local plotmod = require "railvib.plot"
local study = require "railvib.study"
local H = require "railvib.help"

local v = vehicle()
local s = v:psd{speed = 200, df = 0.05}

-- (plot to a file: tests/lua/test_plot_files.lua, gnuplot faked on the PATH)

---------------------------------------------------------------- errors name the caller's line

do
  local here = "tests/lua/test_library.lua:"
  local function line_of(f)
    local ok, msg = pcall(f)
    return not ok and type(msg) == "string" and msg:match("^([^:]*test_library%.lua:%d+): ") or msg
  end
  local l = debug.getinfo(1, "l").currentline
  T.is(line_of(function() plot(42) end), here .. (l + 1), "plot(42) names the caller's file and line")
  T.is(line_of(function() plot({x = {1, 2}, y = {1, "a"}}, {print = false}) end), here .. (l + 2),
       "an error deep in plot's input: the caller's line")
  T.is(line_of(function() plot({x = {1, 2}, y = {1, 2}}, {width = 10}) end), here .. (l + 4),
       "an error of the terminal renderer: the caller's line")
  T.is(line_of(function() plot({x = {1, 2}, y = {1, 2}}, {out = "x.jpg"}) end), here .. (l + 6),
       "an error of the file writer: the caller's line")
  T.is(line_of(function() v:animate(99) end), here .. (l + 8), "animate: the caller's line")
  T.is(line_of(function() study.row(v:sweep{speed = 100}, "rms", "middle", {ktr = 1}) end),
       here .. (l + 9), "study.row: the caller's line")
  T.is(line_of(function() study.figure({term = true}, "f", 42, {print = false}) end), here .. (l + 11),
       "study.figure: the caller's line, through the library")
  -- through pcall the line is pcall's caller's
  local ok, msg = pcall(plot, 42) l = debug.getinfo(1, "l").currentline
  T.ok(not ok and msg:find("^[^:]*test_library%.lua:" .. l .. ": plot: expected a spectrum"),
       "pcall(plot, 42): the line of the pcall", msg)
end

---------------------------------------------------------------- Ctrl-C is not caught

-- plot reads objects under pcall (a userdata may raise on an unknown key);
-- an interrupt raised meanwhile must go on up, not be taken for a missing key.
do
  local function stopped(obj, opts)
    local ok, err = pcall(plot, obj, opts or {print = false, width = 60, height = 12})
    return not ok and type(err) == "string" and err:match("^[^:]*test_library%.lua:%d+: interrupted!$"), err
  end
  local int = setmetatable({}, {__index = function(_, k) if k == "psd" then error("interrupted!") end end})
  T.ok(stopped(int), "Ctrl-C while plot reads an object: interrupted!", select(2, stopped(int)))
  local peaky = {f = {1, 2, 3}, psd = {1, 2, 1}, peaks = function() error("interrupted!", 0) end}
  T.ok(stopped(peaky), "Ctrl-C while plot asks for the peaks: interrupted!", select(2, stopped(peaky)))
  local len = {setmetatable({f = {1}, psd = {1}}, {__len = function() error("interrupted!") end})}
  T.ok(stopped(len), "Ctrl-C while plot counts the samples: interrupted!", select(2, stopped(len)))
  -- other errors of an object's __index still mean "no such key"
  local picky = setmetatable({}, {__index = function(_, k) if k == "psd" then error("no psd") end end})
  T.err(function() plot(picky) end, "plot: expected a spectrum", "an __index that raises: no such key")
end

---------------------------------------------------------------- the library's code

-- no module exits the program (the scripts do) or asks stty for the
-- terminal's size (railvib.core.termsize does); comments aside
do
  local dir = package.searchpath("railvib.study", package.path):match("^(.*)/[^/]*$")
  local list = io.popen("ls '" .. dir .. "'/*.lua '" .. dir .. "'/plot/*.lua 2>/dev/null")
  local found, n = {}, 0
  for path in list:lines() do
    n = n + 1
    local code = T.readfile(path):gsub("%-%-%[(=*)%[.-%]%1%]", ""):gsub("%-%-[^\n]*", "")
    -- the one os.exit: study.finish's when nothing catches errors.QUIT (a
    -- stock lua5.4 running a study; tests/install.t runs that)
    code = code:gsub("if errors%.quit_catchers == 0 and outermost_script%(%)%s+then%s+os%.exit%([^\n]-%)%s+end", "")
    for _, bad in ipairs{"os.exit", "stty"} do
      if code:find(bad, 1, true) then found[#found + 1] = path .. ": " .. bad end
    end
  end
  list:close()
  T.ok(n >= 7 and #found == 0, "the library never calls os.exit nor runs stty", table.concat(found, "\n"))
  local errors = require "railvib.errors"
  T.ok(errors.quit_catchers >= 1, "the program catches errors.QUIT (rvl_open counts it)")
  local ok, e = pcall(study.finish, 3)
  T.ok(not ok and rawequal(e, errors.QUIT) and e.status == 3, "study.finish raises it, with the status")
end

---------------------------------------------------------------- study.args does not exit

do
  local err, say = io.stderr, print
  local said = {}
  io.stderr = {write = function(_, ...) for _, x in ipairs{...} do said[#said + 1] = x end end}
  print = function(x) said[#said + 1] = x end
  local o1, st1 = study.args({"--bogus"}, "x", "what")
  local o2, st2 = study.args({"--help"}, "x", "what")
  local o3, st3 = study.args({"--csv"}, "x", "what")
  local o4, st4 = study.args({"--plot", T.tmp .. "/p"}, "x", "what", {plot = false})
  io.stderr, print = err, say
  T.ok(o1 == nil and st1 == 2, "an unknown argument: nil and status 2, no exit")
  T.ok(o2 == nil and st2 == 0, "--help: nil and status 0, no exit")
  T.ok(o3 == nil and st3 == 2 and o4 == nil and st4 == 2, "a missing folder, a refused --plot: status 2")
  local text = table.concat(said)
  T.ok(text:find("x: unknown argument '--bogus'\nusage: railvib scripts/x.lua [options]", 1, true),
       "the usage error and the usage on stderr", text)
  local o = study.args({"--quick", "--no-term"}, "x", "what")
  T.ok(o and o.quick and o.term == false and o.fmt == "png", "good arguments: the options")
end

---------------------------------------------------------------- plot titles

do
  local fig = plotmod.figure({f = {1, 2}, psd = {1, 2}, point = "bogie1", speed = 160})
  T.is(fig.title, "PSD of carbody acceleration, 160 km/h, above bogie 1",
       "a spectrum's point in the title comes from s.point")
  T.is(plotmod.figure(v:psd{speed = 200, at = "bogie2", df = 0.5}).title,
       "PSD of carbody acceleration, 200 km/h, above bogie 2, track good", "a spectrum at bogie2, its track")
  T.is(plotmod.figure(v:psd{speed = 200, at = 13.2, df = 0.5}).title,
       "PSD of carbody acceleration, 200 km/h, x = 13.2 m, track good", "a point given as x stays x")
  T.is(plotmod.figure(v:frf{speed = 100, at = "middle", df = 0.5}).title,
       "FRF of carbody acceleration, 100 km/h, middle of the carbody", "an FRF's title")
  T.is(plotmod.figure({s, v:psd{speed = 100, df = 0.05}}).title,
       "PSD of carbody acceleration, middle of the carbody, track good", "a family at two speeds: no speed")
  T.is(plotmod.figure({v:psd{speed = 100, df = 0.5}, v:psd{speed = 100, df = 0.5, track = "fra4"}}).title,
       "PSD of carbody acceleration, 100 km/h, middle of the carbody", "two tracks: none in the title")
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
  -- a folder named like an option is a folder (here, in the current one: removed at once)
  local dash = string.format("-rvtest-%d-%d", os.time(), math.random(1e6))
  local made = study.mkdir(dash)
  local f = made and io.open(dash .. "/f", "w")
  if f then f:close() os.remove(dash .. "/f") end
  os.remove(dash)
  T.ok(made and f, "study.mkdir makes a folder whose name starts with '-'", dash)
  local path = study.csv({csv = dir}, "x", {"a", "b,c", "n"},
                         {{1, "say \"hi\"", 0.1}, {2.5, nil, 3}, {"x"}})
  T.is(path, dir .. "/x.csv", "study.csv returns the path")
  T.is(T.csvbody(T.readfile(path)), 'a,b_c,n\n1,"say ""hi""",0.1\n2.5,,3\nx,,\n', "study.csv writes as t:csv")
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
  local ei
  for _, p in ipairs(railvib.paraminfo()) do if p.name == "EI" then ei = p end end
  T.ok(H.text("EI"):find("\nderived, settable (allowed: " .. ei.range .. ")\n", 1, true), "help 'EI' too")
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

-- plot() refuses an option it does not know (a typo of out, ylim, size
-- would otherwise draw without it, silently)
do
  local ps = vehicle():psd{speed = 200, band = {0, 20}}
  T.err(function() plot(ps, {outt = "x.png", print = false}) end,
        {"plot: unknown option 'outt'", "did you mean 'out'?", "allowed:", "ylim"},
        "plot: an unknown option is an error that suggests the near one")
  T.err(function() plot(ps, {[1] = 2, print = false}) end, {"plot: unknown option 1"},
        "plot: a positional entry in the options is an error")
  T.ok(type(plot(ps, {print = false, width = 60, height = 15, log = true, legend = false})) == "string",
       "plot: the documented options are taken")
end
