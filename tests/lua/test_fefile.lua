-- Carbody files (src/lua/rvl_fefile.h): vehicle{carbody = "body.csv"} is
-- the inline form exactly; the shipped template is the paper's beam; a
-- vehicle file holds the modes exact and may name a carbody file; every
-- hostile file is refused naming the file, the line, the column and mode.
local T = dofile("tests/lua/tap.lua")
local vehicle, L = railvib.vehicle, railvib.limits
local dir = T.tmp .. "/railvib_fefile"
os.execute("rm -rf '" .. dir .. "' && mkdir -p '" .. dir .. "/sub'")

local function write(name, text) return T.writefile(dir .. "/" .. name, text) end

-- the beam's first mode sampled as test_fecarbody.lua does it
local ref = vehicle()
local x, X = {}, {}
for i = 0, 63 do x[i + 1] = 26.4 * i / 63; X[i + 1] = railvib.shape(ref, x[i + 1]) end
local mode = {f = ref.fc, zeta = ref.zeta_c, mass = ref.mmc, shape = {x = x, X = X}}
local inline = vehicle{carbody = {modes = {mode}}}

-- the shipped template: what man/update-carbody writes, the beam's numbers
T.ok(vehicle.beam_bending:match("vehicles/beam_bending%.csv$"), "vehicle.beam_bending names the file")
do
  local prog = (os.getenv("RAILVIB_BUILD") or "build") .. "/railvib"
  local out = dir .. "/generated.csv"
  T.ok(os.execute("man/update-carbody '" .. prog .. "' '" .. out .. "'"), "man/update-carbody runs")
  T.is(T.readfile(out), T.readfile(vehicle.beam_bending),
       "the shipped file is what man/update-carbody writes (run make docs)")
end
local v = vehicle{carbody = vehicle.beam_bending}
T.is(tostring(v), tostring(inline), "the file form is the inline form exactly")
T.is(tostring(vehicle{carbody = vehicle.beam_bending, kss = 7e5}), tostring(inline:copy{kss = 7e5}),
     "with other parameters beside it")
T.is(#v.carbody.modes, 1, "v.carbody: the modes, not the path")
T.close(v:modes()[5].f, ref:modes()[5].f, 1e-6, "the bending mode's frequency, to 1e-6")
T.close(v:nmv{speed = 200, at = "middle"}, ref:nmv{speed = 200, at = "middle"}, 1e-6,
        "NMV at 200 km/h in the middle, to 1e-6")
do
  local s, r = v:psd{speed = 200, at = "middle"}, ref:psd{speed = 200, at = "middle"}
  local k = 1
  for i = 2, #s.f do if r.psd[i] > r.psd[k] then k = i end end
  T.close(s.psd[k], r.psd[k], 1e-6, "the PSD at its peak (" .. string.format("%.3g", s.f[k]) .. " Hz), to 1e-6")
end
do   -- set, copy and the field read it the same
  local w = vehicle()
  w:set{carbody = vehicle.beam_bending}
  T.is(tostring(w), tostring(inline), "v:set{carbody = path}")
  T.is(tostring(vehicle():copy{carbody = vehicle.beam_bending}), tostring(inline), "v:copy{carbody = path}")
  w = vehicle()
  w.carbody = vehicle.beam_bending
  T.is(tostring(w), tostring(inline), "v.carbody = path")
end

-- the layout's freedoms: comments, blanks, spaces, "\r\n", a byte order mark, no last newline
local function csv(rows) return table.concat(rows, "\n") .. "\n" end
local two = {"# two modes", "f, 8, 22.5", "zeta, 0.02, 0.015", "", "mass, 17000, 35000",
             "x, bending, second", "0, 1, 1", "8.8, 0, -1", "17.6, 0, -1", "26.4, 1, 1"}
local twoinline = vehicle{carbody = {modes = {
  {f = 8, zeta = 0.02, mass = 17000, shape = {x = {0, 8.8, 17.6, 26.4}, X = {1, 0, 0, 1}}},
  {f = 22.5, zeta = 0.015, mass = 35000, shape = {x = {0, 8.8, 17.6, 26.4}, X = {1, -1, -1, 1}}}}}}
T.is(tostring(vehicle{carbody = write("two.csv", csv(two))}), tostring(twoinline), "two modes, as inline")
T.is(tostring(vehicle{carbody = write("crlf.csv", "\239\187\191" .. table.concat(two, "\r\n"))}),
     tostring(twoinline), "a byte order mark, \\r\\n and no last newline")
do
  local short = {"f,8", "zeta,0.02", "mass,17000", "x,b", "0,1", "5,0", "12,-1", "20,1"}
  T.is(#vehicle{lc = 20, carbody = write("short.csv", csv(short))}.carbody.modes[1].shape.x, 4,
       "checked against the lc set beside it")
end

-- hostile files: each refused, naming the file, the line, the column and what is allowed
local function rows(edit)
  local r = {"f,8", "zeta,0.02", "mass,17000", "x,bending", "0,1", "8.8,0", "17.6,0", "26.4,1"}
  edit(r)
  return csv(r)
end
local function refused(name, text, pieces, what)
  local path = write(name, text)
  if type(pieces) == "string" then pieces = {pieces} end
  table.insert(pieces, 1, "vehicle: carbody file '" .. path .. "'")
  T.err(function() vehicle{carbody = path} end, pieces, what)
end
T.err(function() vehicle{carbody = dir .. "/none.csv"} end,
      {"carbody file '" .. dir .. "/none.csv': cannot read it: No such file"}, "a missing file")
T.err(function() vehicle{carbody = dir} end, "it is a directory, not a file", "a directory")
refused("empty.csv", "", "it is empty (blank lines and comments only): expected the rows f, zeta, mass, x", "an empty file")
refused("comments.csv", "# only\n\n  # this\n", "it is empty", "comments only")
refused("label.csv", rows(function(r) r[1] = "freq,8" end),
        {"line 1, column 1: expected the row 'f' (the rows are f, zeta, mass, x, then the samples", 'got "freq"'},
        "a wrong label")
refused("order.csv", rows(function(r) r[2], r[3] = r[3], r[2] end),
        {"line 2, column 1: expected the row 'zeta'", 'got "mass"'}, "the rows out of order")
refused("nox.csv", rows(function(r) for i = 8, 4, -1 do r[i] = nil end end),
        "it ends after line 3 without its row 'x'", "no x row")
refused("ragged.csv", rows(function(r) r[6] = "8.8,0,1" end),
        "line 6: expected 2 cells separated by ',' as the row f on line 1 (x, then one a mode), got 3", "a ragged row")
refused("raggedlab.csv", rows(function(r) r[3] = "mass" end), "line 3: expected 2 cells", "a ragged label row")
refused("nomode.csv", rows(function(r) r[1] = "f" end), "line 1: expected 'f' and each mode's frequency", "no mode")
refused("modes.csv", rows(function(r) r[1] = "f,1,2,3,4,5" end),
        "line 1: 5 modes (the cells after 'f'), past the limit of " .. L.fe_modes .. " modes", "too many modes")
refused("samples.csv", rows(function(r)
          for i = 5, 8 do r[i] = nil end
          for i = 0, L.fe_samples do r[#r + 1] = (26.4 * i / L.fe_samples) .. ",1" end
        end), "line " .. (4 + L.fe_samples + 1) .. ": more than " .. L.fe_samples .. " samples", "too many samples")
refused("few.csv", rows(function(r) r[8] = nil end),
        "line 4, column 2 (mode 1): modes[1].shape: expected 4 to 64 samples, got 3", "too few samples")
refused("ascending.csv", rows(function(r) r[7] = "8,0" end),
        "line 7, column 1: modes[1].shape.x[3]: expected finite positions strictly ascending, got 8",
        "x not ascending")
refused("start.csv", rows(function(r) r[5] = "0.5,1" end),
        "line 5, column 1: modes[1].shape.x[1]: expected 0 (the front end), got 0.5", "x not from 0")
refused("end.csv", rows(function(r) r[8] = "26,1" end),
        "line 8, column 1: modes[1].shape.x[4]: expected lc = 26.4 m (the rear end), got 26", "x not to lc")
refused("zeta.csv", rows(function(r) r[2] = "zeta,12" end),
        "line 2, column 2 (mode 1): modes[1].zeta: expected 0 <= zeta <= 10, got 12", "zeta out of range")
refused("zero.csv", rows(function(r) for i = 5, 8 do r[i] = r[i]:gsub(",.*", ",0") end end),
        "line 4, column 2 (mode 1): modes[1].shape.X: expected a shape that is not 0 everywhere", "a zero shape")
for _, c in ipairs{{"nan", "NaN text"}, {"inf", "inf"}, {"0x1p3", "hexadecimal"}, {"1.5abc", "trailing junk"},
                   {"", "an empty cell"}, {"1,5", "a decimal comma (a ragged row)"}, {"--1", "two signs"},
                   {"1e", "an exponent without digits"}, {"1e999", "beyond a double"}} do
  local want = c[1] == "1,5" and "line 6: expected 2 cells" or
               c[1] == "1e999" and "line 6, column 2 (mode 1): expected the mode's shape X at x, a decimal number such as 0.25 or -1.5e-3 within a double's range" or
               {"line 6, column 2 (mode 1): expected the mode's shape X at x, a decimal number such as 0.25 or -1.5e-3 (no hexadecimal, nan or inf",
                'got "' .. c[1] .. '"'}
  refused("num.csv", rows(function(r) r[6] = "8.8," .. c[1] end), want, "a number: " .. c[2])
end
refused("fnum.csv", rows(function(r) r[1] = "f,8Hz" end),
        {"line 1, column 2 (mode 1): expected a frequency in Hz, a decimal number", 'got "8Hz"'}, "a unit after f")
refused("binary.csv", "f,8\nzeta,0\0\1\2\nmass", "line 2: it holds the byte 0 (a control byte): a carbody file is text",
        "a binary file")
refused("mac.csv", "f,8\rzeta,0.02\rmass,1", "line 1: it holds the byte 13 (a control byte, a carriage return inside a line)",
        "lines ended by \\r alone")
refused("long.csv", "# " .. ("x"):rep(L.fefile_line) .. "\n" .. rows(function() end),
        "line 1: it is longer than " .. L.fefile_line .. " bytes, past the limit of a line (railvib.limits.fefile_line)",
        "a line past the limit")
refused("big.csv", ("#" .. ("x"):rep(99) .. "\n"):rep(L.fefile_bytes // 100 + 1),
        "it is " .. (L.fefile_bytes // 100 + 1) * 101 .. " bytes, past the limit of " .. L.fefile_bytes,
        "a file past the limit")
T.err(function() vehicle{carbody = "a\0b.csv"} end, "expected a carbody file's name without NUL bytes", "a NUL in the name")
T.err(function() vehicle{carbody = "/dev/zero"} end, "it is not a regular file (a device, a pipe or a socket)",
      "a device: refused, never read")
if os.execute("command -v mkfifo >/dev/null 2>&1 && mkfifo '" .. dir .. "/fifo'") then
  T.err(function() vehicle{carbody = dir .. "/fifo"} end, "it is not a regular file",
        "a pipe without a writer: refused at once, not waited for")
else
  T.skip("no mkfifo")
end
T.is(L.fefile_bytes, 1 << 20, "railvib.limits.fefile_bytes")
T.is(L.fefile_line, 4096, "railvib.limits.fefile_line")
T.ok(require("railvib.help").text("carbody"):find("refused past " .. (L.fefile_bytes >> 20) .. " MiB, a line past "
     .. L.fefile_line .. " bytes", 1, true), "help carbody states the limits from railvib.limits")
T.ok((T.readfile("man/railvib.1") or ""):gsub("\n", " "):find("a file past " .. (L.fefile_bytes >> 20)
     .. " MiB, a line past " .. L.fefile_line .. " bytes .RB ( railvib.limits.fefile_bytes \", \" fefile_line ), "
     .. "a control byte, a device or pipe, a wrong label, a ragged row, more than " .. L.fe_modes .. " modes or " .. L.fe_samples
     .. " samples", 1, true), "and railvib(1) the same")
do   -- a bad file changes nothing
  local w = vehicle()
  T.err(function() w.carbody = dir .. "/end.csv" end, "line 8, column 1", "v.carbody = a bad file")
  T.is(tostring(w), tostring(vehicle()), "and the vehicle is as it was")
end

-- vehicle files: the modes written exact and read back; a carbody file beside one
do
  local path = dir .. "/fe.vehicle.lua"
  local w = twoinline:copy{kss = 7e5, carbody = {modes = {
    {f = 8.123456789012345, zeta = 0.1 / 3, mass = 17000.5, shape = {x = x, X = X}}}}}
  w:save(path)
  local text = T.readfile(path)
  T.ok(text:find("\ncarbody = {modes = {", 1, true), "v:save writes carbody = {modes = {...}}", text)
  T.ok(text:find("zeta = 0.03333333333333333, mass = 17000.5,", 1, true), "exact numbers")
  T.is(tostring(vehicle.load(path)), tostring(w), "vehicle.load reads the same vehicle back")
  twoinline:save(path)
  T.is(tostring(vehicle.load(path)), tostring(twoinline), "two modes too")
end
do
  write("sub/body.csv", csv(two))
  local path = write("sub/car.vehicle.lua", 'kss = 7e5\ncarbody = "body.csv"\n')
  T.is(tostring(vehicle.load(path)), tostring(twoinline:copy{kss = 7e5}),
       "carbody = \"body.csv\" in a vehicle file: beside the file")
  path = write("sub/below.vehicle.lua", 'carbody = "sub/../two.csv"\n')
  T.err(function() vehicle.load(path) end, "no '..'", "a path out of the file's folder: refused")
  path = write("nested.vehicle.lua", 'carbody = "sub/two.csv"\n')
  write("sub/two.csv", csv(two))
  T.is(tostring(vehicle.load(path)), tostring(twoinline), "a folder below the file's")
  path = write("sub/bad.vehicle.lua", 'kss = 7e5\ncarbody = "missing.csv"\n')
  T.err(function() vehicle.load(path) end,
        {"vehicle.load: '" .. path .. "' line 2: carbody file '" .. dir .. "/sub/missing.csv': cannot read it"},
        "a missing carbody file: both files named")
end
local function loaderr(name, text, pieces, what)
  local path = write(name, text)
  if type(pieces) == "string" then pieces = {pieces} end
  table.insert(pieces, 1, "vehicle.load: '" .. path .. "' line ")
  T.err(function() vehicle.load(path) end, pieces, what)
end
local good = "{f = 8, zeta = 0.02, mass = 17000, shape = {x = {0, 8.8, 17.6, 26.4}, X = {1, 0, 0, 1}}}"
loaderr("n.vehicle.lua", "kss = 7e5\ncarbody = 5\n",
        {"2: parameter 'carbody': expected {modes = {...}} or a carbody file's name", "got 5"}, "carbody = 5")
loaderr("k.vehicle.lua", "carbody = {modes = {" .. good .. "}, extra = 1}\n",
        "1: carbody: unknown field \"extra\"; allowed: modes", "an unknown key")
loaderr("s.vehicle.lua", "carbody = {modes = {{f = '8', zeta = 0.02, mass = 17000, shape = {x = {0, 1, 2, 3}, X = {1, 0, 0, 1}}}}}\n",
        {"1: carbody.modes[1].f: expected a frequency in Hz, got \"8\""}, "a string for a number")
loaderr("f.vehicle.lua", "carbody = {modes = {" .. good .. "}, fn = function() end}\n",
        "1: a function, not data", "a function in it")
loaderr("big.vehicle.lua", "local t = {} for i = 1, 60000 do t[i] = 0 end\n"
        .. "carbody = {modes = {{f = 8, zeta = 0, mass = 1, shape = {x = t, X = t}}}}\n",
        "2: its values take more than 4 MiB copied out: not a vehicle file", "a carbody too big to copy out: the sandbox's bound")
loaderr("lc.vehicle.lua", "lc = 20\ncarbody = {modes = {" .. good .. "}}\n",
        "2: carbody: modes[1].shape.x[4]: expected lc = 20 m (the rear end), got 26.4", "samples past lc")

-- review fixes: lc and the carbody changed together; the path a vehicle file
-- may name; a folder or a FIFO as a vehicle file; -0 and odd doubles exact;
-- messages that tell a number past a limit from the limit
do
  local for20 = "carbody = {modes = {{f = 8, zeta = 0.02, mass = 17000, shape = {x = {0, 5, 15, 20}, X = {1, 0, 0, 1}}}}}"
  local w = vehicle{carbody = {modes = {mode}}}
  local m20 = load("return " .. for20:gsub("^carbody = ", ""))()
  local ok, got = pcall(w.set, w, {lc = 20, ac = 7, carbody = m20})
  T.ok(ok and w.lc == 20 and w.carbody.modes[1].shape.x[4] == 20, "v:set{lc =, carbody =} together", got)
  ok, got = pcall(vehicle{carbody = {modes = {mode}}}.copy, vehicle{carbody = {modes = {mode}}},
                  {lc = 20, ac = 7, carbody = {}})
  T.ok(ok and got.lc == 20 and got.carbody == nil, "v:copy{lc =, carbody = {}}: the beam again", got)
  loaderr("abs.vehicle.lua", "carbody = '/etc/passwd'\n",
          "1: parameter 'carbody': a vehicle file names a carbody file beside it or in a folder below it",
          "an absolute carbody path from a vehicle file")
  loaderr("up.vehicle.lua", "carbody = 'sub/../../x.csv'\n", "no '..'", "'..' in it")
  T.err(function() vehicle.load(dir) end, {"vehicle.load: cannot read '", "it is a directory, not a file"},
        "vehicle.load of a folder")
  if os.execute("command -v mkfifo >/dev/null 2>&1 && mkfifo '" .. dir .. "/vfifo'") then
    T.err(function() vehicle.load(dir .. "/vfifo") end, "it is not a regular file", "vehicle.load of a FIFO")
  else
    T.skip("no mkfifo")
  end
  local z = {}
  for i = 1, #X do z[i] = X[i] end
  z[2], z[3] = -0.0, 1 / 3
  local odd = vehicle{hc = -0.0, kss = 2^-1074 * 3 + 7e5, carbody = {modes = {{f = mode.f, zeta = mode.zeta,
    mass = mode.mass, shape = {x = x, X = z}}}}}
  local path = dir .. "/odd.vehicle.lua"
  odd:save(path)
  local back = vehicle.load(path)
  T.is(tostring(back), tostring(odd), "-0 and 1/3 in a saved vehicle read back exactly")
  T.ok(1 / back.carbody.modes[1].shape.X[2] < 0, "X = -0 keeps its sign")
  local again = load("return " .. tostring(vehicle{hc = -0.0}), "=text", "t", {vehicle = vehicle})()
  T.ok(1 / again.hc < 0, "print(v)'s text builds hc = -0 again (the one exact writer, core._exact)")
  refused("near.csv", "f,8\nzeta,0.02\nmass,17000\nx,b\n0,1\n8.8,0\n17.6,0\n26.40001,1\n",
          "expected lc = 26.4 m (the rear end), got 26.40001", "a number past a limit prints as itself")
end

-- under a decimal-comma numeric locale (os.setlocale) a carbody file and a
-- saved vehicle still read and write '.': a locale built for the test
do
  local loc = dir .. "/loc"
  if os.execute("command -v localedef >/dev/null 2>&1 && mkdir -p '" .. loc .. "' && localedef -i de_DE "
                .. "-f UTF-8 '" .. loc .. "/de_DE.UTF-8' >/dev/null 2>&1") then
    local f = write("l.csv", "f,8.5\nzeta,0.02\nmass,17000.5\nx,b\n0,1.5\n8.8,0.25\n17.6,-0.75\n26.4,1\n")
    local code = "assert(os.setlocale('de_DE.UTF-8', 'numeric')); local v = vehicle{hc = 1.25, carbody = '"
      .. f .. "'}; local m = v.carbody.modes[1]; v:save('" .. dir .. "/l.vehicle.lua'); "
      .. "print(m.f == 8.5, m.mass == 17000.5, m.shape.X[2] == 0.25, vehicle.load('" .. dir
      .. "/l.vehicle.lua').hc == 1.25)"
    local prog = (os.getenv("RAILVIB_BUILD") or "build") .. "/railvib"
    local out = io.popen("LOCPATH='" .. loc .. "' RAILVIB_LUADIR='" .. (os.getenv("RAILVIB_LUADIR") or "lua")
                         .. "' '" .. prog .. "' -e \"" .. code .. "\" 2>&1"):read("a")
    T.is(out, "true\ttrue\ttrue\ttrue\n", "a decimal-comma locale: the file's numbers and v:save's exact")
  else
    T.skip("no localedef or de_DE source to build a decimal-comma locale")
  end
end
os.execute("rm -rf '" .. dir .. "'")
